// Selection and feedback (glRenderMode GL_SELECT / GL_FEEDBACK), as the
// reference (Mesa 22.3.6, software selection on llvmpipe) implements them:
//  * the state of both modes, the hit records and feedback tokens written the
//    way src/mesa/main/feedback.c writes them (overflow counted, never written);
//  * the stage that receives the post-clip primitives instead of rasterisation.
//    The reference runs these draws through a private draw module
//    (st_draw_feedback.c) whose pipeline always runs: clip → cull → two-side →
//    offset → flat shade (only with an unfilled mode) → unfilled → the
//    select/feedback stage (st_cb_feedback.c). No line stipple, wide-line or
//    point stage is installed there, so lines stay lines and points points.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>

#include "clip/clipper.hpp"
#include "core/derived_state.hpp"
#include "vertex/vertex_types.hpp"

namespace fgl::select {

inline constexpr int kMaxNameStackDepth = 64;  // the reference's MAX_NAME_STACK_DEPTH

struct SelectFeedbackState {
  GLenum renderMode = GL_RENDER;

  // GL_SELECT
  GLuint* selectBuffer = nullptr;
  uint32_t selectSize = 0;
  uint32_t selectCount = 0;  // values of all records, also those past the end
  uint32_t hits = 0;
  std::array<GLuint, kMaxNameStackDepth> names{};
  int nameDepth = 0;
  bool hitFlag = false;
  float hitMinZ = 1.0f, hitMaxZ = 0.0f;

  // GL_FEEDBACK
  GLfloat* feedbackBuffer = nullptr;
  uint32_t feedbackSize = 0;
  uint32_t feedbackCount = 0;  // values of all tokens, also those past the end
  GLenum feedbackType = GL_2D;
  // The reference's feedback stage is created once per context and keeps this
  // flag until a line consumes it (across draws and render-mode changes).
  bool lineResetPending = false;

  void token(float value);
  // One vertex in the layout of the buffer's type (GL_2D ... GL_4D_COLOR_TEXTURE).
  void vertex(const float window[4], const float color[4], const float texCoord[4]);
  void hit(float windowZ);
  // Writes the pending hit record (if any primitive hit since the last one).
  void writeHitRecord();
  void resetNameStack();
};

// The selection/feedback pipeline for one draw: primitives of processed
// vertices in, hits or tokens out. `framebufferHeight` turns the reference's
// Y-down window coordinates back into GL's.
class SelectFeedbackPipeline {
 public:
  SelectFeedbackPipeline(const DerivedState& d, int framebufferHeight, SelectFeedbackState& state);
  void draw(GLenum mode, const ProcessedVertex* v, int count);

 private:
  struct Edges {
    bool e0, e1, e2;  // v0->v1, v1->v2, v2->v0
    bool reset;       // the draw module's DRAW_PIPE_RESET_STIPPLE
  };
  void triangle(const ProcessedVertex& a, const ProcessedVertex& b, const ProcessedVertex& c, Edges e);
  void postClipTriangle(const ClipTriangle& t);
  void line(const ProcessedVertex& a, const ProcessedVertex& b);
  void point(const ProcessedVertex& a);
  // The last stage: a hit per vertex, or the token and its vertices.
  void emitTriangle(const ProcessedVertex& a, const ProcessedVertex& b, const ProcessedVertex& c);
  void emitLine(const ProcessedVertex& a, const ProcessedVertex& b);
  void emitPoint(const ProcessedVertex& a);
  void emitVertex(const ProcessedVertex& v);

  const DerivedState& d_;
  const float height_;
  SelectFeedbackState& s_;
  const bool select_;
  GLenum polygonModeFront_, polygonModeBack_;
  Clipper clipper_;
  bool needDeterminant_ = false;
  bool flatStage_ = false;  // the flat-shade stage (only in the pipeline with an unfilled mode)
  bool offsetDecided_ = false;
  float offsetFactor_ = 0, offsetUnits_ = 0;
};

}  // namespace fgl::select
