// The narrow interface between primitive setup (triangles, lines, points) and the
// shared per-pixel stage. Setup turns window-space vertices into a RasterPrim:
// integer edge functions that decide coverage plus one plane equation per
// interpolant. The per-pixel stage (raster/shade.hpp) walks the bounding box,
// tests coverage, evaluates the planes exactly as llvmpipe does and hands the
// fragment to the fragment stage.
//
// Coordinate space: llvmpipe rasterises in a Y-down "gallium" window space
// (row 0 at the top of the framebuffer); every coordinate here is in that space.
// GL row = framebufferHeight - 1 - gallium row.
#pragma once

#include <array>
#include <cstdint>

namespace fgl::raster {

// Interpolated vertex outputs, in a fixed layout. Colours are "perspective"
// attributes; everything is carried as float in the order below.
enum Varying : int {
  kColor0 = 0,      // primary colour rgba (4)
  kColor1 = 4,      // secondary colour rgb + pad (4), used with separate specular
  kTex0 = 8,        // texture coordinate strq (4)
  kFog = 12,        // fog coordinate (only set up while fog is on)
  kSmooth = 13,     // smooth lines/points: the draw module's coverage varying (4), raster/smooth_prims.hpp
  kVaryingCount = 17
};

// Smooth lines and points: which coverage the pixel stage computes from kSmooth.
enum class SmoothKind : uint8_t { kNone, kLine, kPoint };

// A vertex as primitive setup receives it: post-viewport window coordinates in
// gallium space (unsnapped floats) and the varyings already chosen for the
// primitive's facing (two-sided lighting is resolved before setup).
struct SetupVertex {
  float x = 0, y = 0, z = 0;
  float invW = 1;  // 1 / w_clip, as the viewport stage left it
  std::array<float, kVaryingCount> v{};
};

// Edge function in pixel units: covered iff c + stepX*px + stepY*py > 0 for
// integer pixel coordinates (px, py) in gallium space. 64-bit so that the largest
// viewport (fixed point with 8 subpixel bits) cannot overflow.
struct EdgeFn {
  int64_t c = 0, stepX = 0, stepY = 0;
  int64_t at(int px, int py) const { return c + stepX * px + stepY * py; }
};

// a(px, py) = fma(dady, py, fma(dadx, px, a0)) — llvmpipe's per-pixel form, with
// (px, py) the integer pixel coordinates as floats.
struct Plane {
  float a0 = 0, dadx = 0, dady = 0;
};

struct RasterPrim {
  int numEdges = 0;                 // 0 (points: the bbox is the coverage), 3 or 4
  std::array<EdgeFn, 4> edges{};
  int xmin = 0, ymin = 0, xmax = -1, ymax = -1;  // inclusive pixel bbox, gallium space
  bool frontFacing = true;
  Plane z, w;                       // w plane interpolates 1/w_clip
  float zOffset = 0.0f;             // polygon offset, added to the interpolated z
  // Perspective varyings (bit set in perspectiveMask) hold planes of v*invW; the
  // pixel stage multiplies the interpolated value by 1/w_interp. Flat varyings are
  // planes with dadx = dady = 0 and a0 = the provoking vertex's value.
  std::array<Plane, kVaryingCount> planes{};
  uint32_t perspectiveMask = 0;
  int numVaryings = kVaryingCount;  // varyings the pixel stage needs to evaluate
  // Polygon stipple (filled polygons only): 32 rows in this y-down pixel space,
  // bit 31 - (x % 32) of row (y % 32) keeps the fragment. Null: no stipple.
  const uint32_t* stipple = nullptr;
  SmoothKind smooth = SmoothKind::kNone;  // smooth line/point quads (raster/smooth_prims.hpp)
};

}  // namespace fgl::raster
