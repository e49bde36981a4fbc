// Primitive assembly: turns a run of processed vertices of one GL primitive
// type into triangles, lines and points, in the reference's vertex order, and
// sends them down one of its two paths:
//  * direct: no vertex of the chunk needs clipping and no draw-module stage is
//    needed: primitives go straight to setup;
//  * pipeline: clipping, the float-determinant cull, unfilled polygon modes and
//    line stipple, then setup.
// The path changes results (GL_QUADS diagonal), so it is chosen as the
// reference chooses it: per chunk of vertices.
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
  PrimitiveAssembler(const DerivedState& d, Framebuffer& fb, raster::LineStipple& stipple)
      : d_(d), fb_(fb), stipple_(stipple) {
    clipper_.configure(d.viewport, d.userPlanes, d.userPlaneMask, d.flatShade);
  }

  // Draws `count` vertices of primitive `mode`. `indexed` marks glDrawElements.
  void draw(GLenum mode, const ProcessedVertex* v, int count, bool indexed);

 private:
  void drawChunk(GLenum mode, const ProcessedVertex* v, int count, bool indexed);
  void triangleDirect(const ProcessedVertex& a, const ProcessedVertex& b, const ProcessedVertex& c);
  void trianglePipeline(const ProcessedVertex& a, const ProcessedVertex& b, const ProcessedVertex& c,
                        bool e0, bool e1, bool e2);
  void rasterTriangle(const ProcessedVertex& a, const ProcessedVertex& b, const ProcessedVertex& c);
  void unfilledTriangle(const ProcessedVertex* v[3], const bool edges[3]);
  void line(const ProcessedVertex& a, const ProcessedVertex& b, bool resetStipple);
  void rasterLine(const ProcessedVertex& a, const ProcessedVertex& b, bool resetStipple);
  void point(const ProcessedVertex& a);

  const DerivedState& d_;
  Framebuffer& fb_;
  raster::LineStipple& stipple_;
  Clipper clipper_;
  bool pipeline_ = false;
  std::vector<raster::LineSegment> segments_;
};

}  // namespace fgl
