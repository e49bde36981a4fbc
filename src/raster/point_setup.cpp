#include "raster/point_setup.hpp"

#include <algorithm>
#include <cmath>

namespace fgl::raster {
namespace {

constexpr int kSubpixelOrder = 8;
constexpr int kSubpixelOne = 1 << kSubpixelOrder;
constexpr float kMaxPointSize = 255.0f;
// Real vertices stay within +-65536 pixels (the viewport bounds); beyond 2^20
// only the clipper's rounding at ~1e30 coordinates goes.
constexpr float kMaxSetupCoordinate = 1048576.0f;

// Mesa's util_iround on x86-64: round half away from zero through a float add.
int roundHalfAway(float f) {
  return f >= 0.0f ? static_cast<int>(f + 0.5f) : static_cast<int>(f - 0.5f);
}

int snapToSubpixel(float a) { return roundHalfAway(static_cast<float>(kSubpixelOne) * a); }

}  // namespace

bool setupPoint(const SetupVertex& v, const PointState& state, RasterPrim& out) {
  // Non-finite positions draw nothing (as in the reference); so do positions
  // beyond kMaxSetupCoordinate, which would overflow the fixed-point snapping.
  if (!(std::fabs(v.x) < kMaxSetupCoordinate) || !(std::fabs(v.y) < kMaxSetupCoordinate)) return false;
  // A NaN size (glPointSize accepts it) draws 1 pixel, as the reference does.
  const float size = std::isnan(state.size) ? 1.0f : state.size > kMaxPointSize ? kMaxPointSize : state.size;

  // Legacy points snap the position itself (no half-pixel offset). The y snap is
  // biased by one subpixel so a position exactly on a pixel row boundary belongs to
  // the row above it in gallium space (the +y side in GL), like the fill convention.
  const int fx = snapToSubpixel(v.x);
  const int fy = snapToSubpixel(v.y) - 1;

  // Whole-pixel width: sizes round to the nearest integer, halves round down.
  const int fixedWidth =
      std::max(kSubpixelOne, (snapToSubpixel(size) + kSubpixelOne / 2 - 1) & ~(kSubpixelOne - 1));
  const int width = fixedWidth >> kSubpixelOrder;

  if (width & 1) {
    out.xmin = (fx >> kSubpixelOrder) - (width - 1) / 2;
    out.ymin = (fy >> kSubpixelOrder) - (width - 1) / 2;
  } else {
    // Even sizes are centred on the pixel corner nearest the position.
    out.xmin = ((fx + kSubpixelOne / 2) >> kSubpixelOrder) - width / 2;
    out.ymin = ((fy + kSubpixelOne / 2) >> kSubpixelOrder) - width / 2;
  }
  out.xmax = out.xmin + width - 1;
  out.ymax = out.ymin + width - 1;
  out.numEdges = 0;

  out.frontFacing = true;
  out.zOffset = 0.0f;
  out.z = Plane{v.z, 0.0f, 0.0f};
  out.w = Plane{v.invW, 0.0f, 0.0f};
  out.numVaryings = state.numVaryings;
  out.perspectiveMask = 0;
  for (int i = 0; i < state.numVaryings; ++i) {
    const auto idx = static_cast<size_t>(i);
    if ((state.perspectiveMask >> i) & 1u) {
      out.planes[idx] = Plane{v.v[idx] * v.invW, 0.0f, 0.0f};
      out.perspectiveMask |= 1u << i;
    } else {
      out.planes[idx] = Plane{v.v[idx], 0.0f, 0.0f};
    }
  }
  return out.xmin <= out.xmax && out.ymin <= out.ymax;
}

}  // namespace fgl::raster
