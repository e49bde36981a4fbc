// Triangle setup as llvmpipe does it (research/mesa-reference.md §5): snap to
// 8 subpixel bits, integer area and facing, culling, reorder to positive area
// keeping the provoking vertex in slot 2, edge functions with the bottom-left
// fill rule, and plane equations from the unsnapped floats.
#pragma once

#include "raster/raster_prim.hpp"

namespace fgl::raster {

inline constexpr int kSubpixelBits = 8;
inline constexpr int kSubpixelOne = 1 << kSubpixelBits;

struct TriangleState {
  bool cullFront = false, cullBack = false;
  bool frontIsCCW = true;
  uint32_t flatMask = 0;  // varyings that take the provoking vertex's value (flat colours, constant inputs)
  int numVaryings = kVaryingCount;
  uint32_t perspectiveMask = 0;  // varyings interpolated perspective-correctly (colours, texcoords)
  bool offsetEnabled = false;
  float offsetFactor = 0, offsetUnits = 0;
};

// Snapped fixed-point coordinate: RNE((v - 0.5) * 256) in 32 bits, as cvtps2dq
// gives it (out-of-range and NaN become INT32_MIN).
int32_t snapToFixed(float v);

// Sets up the triangle (v0, v1, v2), provoking vertex v2. backVaryings, if given,
// holds the three vertices' back-face varyings (two-sided lighting); the
// fixed-point facing picks them. Returns false if nothing can be drawn (zero
// area, culled, non-finite).
bool setupTriangle(const SetupVertex& v0, const SetupVertex& v1, const SetupVertex& v2, const TriangleState& state,
                   RasterPrim& out, const SetupVertex* backVaryings = nullptr);

// Plane of one attribute given its values at the (reordered) vertices, in
// llvmpipe's operation order. Exposed for line/point setup and tests.
struct PlaneSetup {
  float x0c, y0c;                  // first vertex relative to its pixel centre
  float dx20o, dy20o, dx01o, dy01o;  // edge deltas scaled by 1/area
  void init(const SetupVertex& v0, const SetupVertex& v1, const SetupVertex& v2);
  Plane plane(float a0, float a1, float a2) const;
};

}  // namespace fgl::raster
