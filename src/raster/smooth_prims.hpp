// Antialiased lines and points (GL_LINE_SMOOTH, GL_POINT_SMOOTH) as the
// reference draws them. llvmpipe has no AA rasteriser of its own: the draw
// module's AA-line and AA-point stages (Mesa 22.3.6 draw_pipe_aaline.c,
// draw_pipe_aapoint.c) turn each line or point into a quad of two triangles
// carrying one extra 4-component varying (kSmooth, perspective-interpolated),
// and lower the fragment shader (nir_draw_helpers.c) so that it computes a
// coverage from that varying and multiplies the final alpha by it. The
// triangles then go through llvmpipe's ordinary triangle setup with a
// rasterizer state that has no culling, offset, stipple or two-sided colours.
// The per-pixel half lives in shade_kernels.inc (smooth coverage).
//
// GL_POLYGON_SMOOTH and the three smooth hints change nothing in the
// reference (llvmpipe and the draw module never read poly_smooth; the hints
// are only stored), so fixedgl ignores them too.
#pragma once

#include <array>
#include <vector>

#include "raster/line_setup.hpp"
#include "raster/raster_prim.hpp"

namespace fgl::raster {

// The two triangles of one smooth line or point, in the order and vertex order
// the draw module emits them (the last vertex of each is its provoking vertex).
struct SmoothTriangles {
  std::array<std::array<SetupVertex, 3>, 2> tri;
};

// The line from a to b (window space, already clipped and, with stipple,
// already one "on" segment). Flat varyings of both ends take the provoking
// vertex's value first, as the draw module's flat-shade stage runs before the
// AA stage. `glWidth` is the GL line width as set (clamped here as the state
// tracker clamps it for smooth lines).
void smoothLineTriangles(const SetupVertex& a, const SetupVertex& b, const LineState& state, float glWidth,
                         SmoothTriangles& out);

// The point p (window space, centre inside the view volume). `glSize` is the GL
// point size as set.
void smoothPointTriangles(const SetupVertex& p, float glSize, SmoothTriangles& out);

// Line stipple for smooth lines: the draw module's stipple stage measures
// "rectangular" lines (line_rectangular = GL_LINE_SMOOTH) by their Euclidean
// length instead of the major-axis length stippleLine uses; everything else
// (counter, pattern walk, split points) is the same.
void stippleSmoothLine(const SetupVertex& v0, const SetupVertex& v1, const LineState& state, bool resetCounter,
                       LineStipple& stipple, std::vector<LineSegment>& segments);

}  // namespace fgl::raster
