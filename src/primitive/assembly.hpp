// Primitive assembly: turns a run of processed vertices of one GL primitive
// type into triangles, lines and points, in the reference's vertex order, and
// sends them down one of its two paths:
//  * direct: nothing in the chunk needs clipping and no draw-module stage is
//    needed: primitives go straight to setup (llvmpipe's own quad split,
//    two-sided colours and polygon offset);
//  * pipeline: the draw module's stages in its order — clip, cull (float
//    determinant), two-side, offset, flat shade, unfilled, stipple — then setup.
// The path changes results (GL_QUADS diagonal, which determinant picks the
// back colour), so it is chosen as the reference chooses it: per chunk.
#pragma once

#include <GL/gl.h>

#include <vector>

#include "clip/clipper.hpp"
#include "core/derived_state.hpp"
#include "framebuffer/framebuffer.hpp"
#include "raster/line_setup.hpp"

namespace fgl {

class PrimitiveAssembler {
 public:
  // constantColors: the primary/secondary colours are the same for every
  // vertex (unlit, no glColor inside this batch); the reference's fragment
  // shader then reads the current colour directly, uninterpolated.
  PrimitiveAssembler(const DerivedState& d, Framebuffer& fb, raster::LineStipple& stipple, bool constantColors);

  // Draws `count` vertices of primitive `mode`. `indexed` marks glDrawElements.
  void draw(GLenum mode, const ProcessedVertex* v, int count, bool indexed);

 private:
  struct Edges {
    bool e0, e1, e2;   // decomposition edge flags: v0->v1, v1->v2, v2->v0
    bool reset;        // restart the stipple pattern (first triangle of a primitive)
  };
  void drawChunk(GLenum mode, const ProcessedVertex* v, int count, bool indexed);
  void triangle(const ProcessedVertex& a, const ProcessedVertex& b, const ProcessedVertex& c, Edges edges);
  void pipelineTriangle(const ClipTriangle& t);
  void setupAndShade(const ProcessedVertex& a, const ProcessedVertex& b, const ProcessedVertex& c, bool llvmpipeTwoSide,
                     bool llvmpipeOffset);
  void line(const ProcessedVertex& a, const ProcessedVertex& b, bool resetStipple);
  void rasterLine(const ProcessedVertex& a, const ProcessedVertex& b, bool resetStipple);
  void point(const ProcessedVertex& a);

  const DerivedState& d_;
  Framebuffer& fb_;
  raster::LineStipple& stipple_;
  Clipper clipper_;
  bool pipeline_ = false;
  uint32_t colorFlatMask_ = 0;   // colour varyings set up as constants
  bool constantInterp_ = false;  // llvmpipe's uses_constant_interp (flat colours are read)
  raster::LineState line_;
  // The draw module's offset stage decides its offset from the first
  // triangle's fill mode and keeps it until the pipeline is flushed.
  bool offsetDecided_ = false;
  float offsetFactor_ = 0, offsetUnits_ = 0;
  std::vector<raster::LineSegment> segments_;
};

}  // namespace fgl
