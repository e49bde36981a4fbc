#include "raster/line_setup.hpp"

#include <algorithm>
#include <cmath>

namespace fgl::raster {
namespace {

constexpr int kSubpixelOrder = 8;  // 1/256 pixel fixed point, as llvmpipe
constexpr int kSubpixelOne = 1 << kSubpixelOrder;
constexpr float kPixelCenter = 0.5f;
// Window coordinates of real vertices stay within +-65536 pixels (the viewport
// bounds); beyond 2^20 only the clipper's float rounding at ~1e30 coordinates
// goes, and 1/256 fixed point would soon overflow an int.
constexpr float kMaxSetupCoordinate = 1048576.0f;

// Mesa's util_iround on x86-64: round half away from zero through a float add
// (not the round-to-nearest-even conversion triangle setup uses).
int roundHalfAway(float f) {
  return f >= 0.0f ? static_cast<int>(f + 0.5f) : static_cast<int>(f - 0.5f);
}

int snapToSubpixel(float a) { return roundHalfAway(static_cast<float>(kSubpixelOne) * a); }

bool notNegative(float f) { return f >= 0.0f; }

float fraction(float f) { return f - std::floor(f); }

// Offset of a coordinate from the centre of the pixel containing it, in [-0.5, 0.5).
float offsetFromPixelCenter(float f) { return (f - std::floor(f)) - 0.5f; }

// The shift that moves a coordinate from `centerOffset` (relative to its pixel
// centre) to the pixel edge at `edge` = -0.5 (left/top) or +0.5 (right/bottom).
// Evaluated in double and rounded once, as the reference does.
float shiftToPixelEdge(float centerOffset, double edge) {
  return static_cast<float>(-static_cast<double>(centerOffset) + edge);
}

// Parallelogram corners in 1/256 fixed point (pixel centres on integer multiples of
// 256), in the winding order the edge functions expect.
struct Corners {
  int x[4];
  int y[4];
};

// The endpoint moves applied before snapping (see the diamond-exit rule below).
struct EndShifts {
  float ax = 0, ay = 0;  // for the first input vertex
  float bx = 0, by = 0;  // for the second input vertex
};

// Diamond-exit rule for a line whose major axis is x: a pixel is drawn when the
// segment exits its diamond, so the start pixel when the start lies inside its
// diamond or the line crosses out of it, the end pixel only when the line crosses
// the end pixel's diamond before stopping. The plain parallelogram between the
// endpoints decides the endpoint pixels by the fill rule instead; where the two
// disagree, the endpoint is moved along the line to a pixel edge before snapping.
// The tests below are the reference's, including its sign conventions for ties.
Corners xMajorCorners(const SetupVertex& a, const SetupVertex& b, float dx, float dy,
                      int halfWidth) {
  const float slope = dy / dx;
  const float ax = offsetFromPixelCenter(a.x), ay = offsetFromPixelCenter(a.y);
  const float bx = offsetFromPixelCenter(b.x);
  float by = offsetFromPixelCenter(b.y);
  if (by == -0.5f && dy < 0) by = 0.5f;

  bool wantStart;
  if (std::fabs(ax) + std::fabs(ay) < 0.5f) {
    wantStart = true;
  } else if (notNegative(ax) == notNegative(-dx)) {
    wantStart = false;
  } else if (notNegative(-ay) != notNegative(dy)) {
    wantStart = true;
  } else {
    const float crossing = fraction(a.y) + ax * slope;
    wantStart = crossing < 1.0f && crossing > 0.0f;
  }

  bool wantEnd;
  if (std::fabs(bx) + std::fabs(by) < 0.5f) {
    wantEnd = false;
  } else if (notNegative(bx) != notNegative(-dx)) {
    wantEnd = false;
  } else if (notNegative(-by) == notNegative(dy)) {
    wantEnd = true;
  } else {
    const float crossing = fraction(b.y) + bx * slope;
    wantEnd = crossing < 1.0f && crossing > 0.0f;
  }

  const bool startCovered = notNegative(-ax) != notNegative(dx);
  const bool endCovered = notNegative(bx) == notNegative(-dx) || bx == 0;

  // Left pixel edge for a line drawn rightwards (dx < 0), right edge otherwise.
  const double towards = dx < 0 ? -0.5 : 0.5;
  EndShifts s;
  if (startCovered != wantStart) {
    s.ax = shiftToPixelEdge(ax, towards);
    s.ay = s.ax * slope;
  }
  if (endCovered != wantEnd) {
    s.bx = shiftToPixelEdge(bx, towards);
    s.by = s.bx * slope;
  }

  // The parallelogram always starts at the right-hand endpoint.
  const bool aIsRight = !(dx < 0);
  const SetupVertex& p = aIsRight ? a : b;
  const SetupVertex& q = aIsRight ? b : a;
  const float psx = aIsRight ? s.ax : s.bx, psy = aIsRight ? s.ay : s.by;
  const float qsx = aIsRight ? s.bx : s.ax, qsy = aIsRight ? s.by : s.ay;

  const int px = snapToSubpixel((p.x + psx) - kPixelCenter);
  const int qx = snapToSubpixel((q.x + qsx) - kPixelCenter);
  const int py = snapToSubpixel((p.y + psy) - kPixelCenter);
  const int qy = snapToSubpixel((q.y + qsy) - kPixelCenter);
  return Corners{{px, qx, qx, px}, {py - halfWidth, qy - halfWidth, qy + halfWidth, py + halfWidth}};
}

// Same rule with y as the major axis. Not a mirror image of the x-major case: the
// reference uses its own sign tests here (including the >= 0 end crossing test).
Corners yMajorCorners(const SetupVertex& a, const SetupVertex& b, float dx, float dy,
                      int halfWidth) {
  const float slope = dx / dy;
  const float ax = offsetFromPixelCenter(a.x), ay = offsetFromPixelCenter(a.y);
  float bx = offsetFromPixelCenter(b.x);
  const float by = offsetFromPixelCenter(b.y);
  if (bx == -0.5f && dx < 0) bx = 0.5f;

  bool wantStart;
  if (std::fabs(ax) + std::fabs(ay) < 0.5f) {
    wantStart = true;
  } else if (notNegative(-ay) == notNegative(dy)) {
    wantStart = false;
  } else if (notNegative(ax) != notNegative(-dx)) {
    wantStart = true;
  } else {
    const float crossing = fraction(a.x) + ay * slope;
    wantStart = crossing < 1.0f && crossing > 0.0f;
  }

  bool wantEnd;
  if (std::fabs(bx) + std::fabs(by) < 0.5f) {
    wantEnd = false;
  } else if (notNegative(-by) != notNegative(dy)) {
    wantEnd = false;
  } else if (notNegative(bx) == notNegative(-dx)) {
    wantEnd = true;
  } else {
    const float crossing = fraction(b.x) + by * slope;
    wantEnd = crossing < 1.0f && crossing >= 0.0f;
  }

  const bool startCovered = notNegative(ay) == notNegative(dy);
  const bool endCovered = notNegative(-by) == notNegative(dy) || by == 0;

  // Bottom pixel edge (gallium y+) for a line drawn upwards (dy > 0), top otherwise.
  const double towards = dy > 0 ? 0.5 : -0.5;
  EndShifts s;
  if (startCovered != wantStart) {
    s.ay = shiftToPixelEdge(ay, towards);
    s.ax = s.ay * slope;
  }
  if (endCovered != wantEnd) {
    s.by = shiftToPixelEdge(by, towards);
    s.bx = s.by * slope;
  }

  // The parallelogram always starts at the upper endpoint (smaller gallium y).
  const bool aIsTop = !(dy > 0);
  const SetupVertex& p = aIsTop ? a : b;
  const SetupVertex& q = aIsTop ? b : a;
  const float psx = aIsTop ? s.ax : s.bx, psy = aIsTop ? s.ay : s.by;
  const float qsx = aIsTop ? s.bx : s.ax, qsy = aIsTop ? s.by : s.ay;

  const int px = snapToSubpixel((p.x + psx) - kPixelCenter);
  const int qx = snapToSubpixel((q.x + qsx) - kPixelCenter);
  const int py = snapToSubpixel((p.y + psy) - kPixelCenter);
  const int qy = snapToSubpixel((q.y + qsy) - kPixelCenter);
  return Corners{{px - halfWidth, qx - halfWidth, qx + halfWidth, px + halfWidth}, {py, qy, qy, py}};
}

// Edge i runs from corner i to corner i+1; same construction and tie-breaking bias
// as triangle edges (pixel centres on left and bottom edges are inside).
void buildEdges(const Corners& k, RasterPrim& out) {
  out.numEdges = 4;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    const int64_t dcdy = static_cast<int64_t>(k.x[i]) - k.x[j];
    const int64_t dcdx = static_cast<int64_t>(k.y[i]) - k.y[j];
    int64_t c = dcdx * k.x[i] - dcdy * k.y[i];
    if (dcdx < 0 || (dcdx == 0 && dcdy < 0)) ++c;
    out.edges[static_cast<size_t>(i)] = EdgeFn{c, -dcdx * kSubpixelOne, dcdy * kSubpixelOne};
  }
}

// Inclusive pixel bounding box. The +1 on y matches the bottom-left fill convention.
void buildBoundingBox(const Corners& k, RasterPrim& out) {
  const auto [minX, maxX] = std::minmax({k.x[0], k.x[1], k.x[2], k.x[3]});
  const auto [minY, maxY] = std::minmax({k.y[0], k.y[1], k.y[2], k.y[3]});
  constexpr int round = kSubpixelOne - 1;
  out.xmin = (minX + round) >> kSubpixelOrder;
  out.xmax = ((maxX + round) >> kSubpixelOrder) - 1;
  out.ymin = (minY + round + 1) >> kSubpixelOrder;
  out.ymax = ((maxY + round + 1) >> kSubpixelOrder) - 1;
}

// Plane for a value that is va at `a` and vb at `b`, varying only along the major
// axis. gradX/gradY are the reference's pre-scaled deltas, oneOverLen2 = 1/|ab|^2.
Plane majorAxisPlane(float va, float vb, const SetupVertex& a, float gradX, float gradY,
                     float oneOverLen2) {
  const float delta = va - vb;
  Plane p;
  p.dadx = delta * gradX * oneOverLen2;
  p.dady = delta * gradY * oneOverLen2;
  p.a0 = va - (p.dadx * (a.x - kPixelCenter) + p.dady * (a.y - kPixelCenter));
  return p;
}

SetupVertex lerpVertex(const SetupVertex& a, const SetupVertex& b, float t) {
  auto lerp = [t](float p, float q) { return p + t * (q - p); };
  SetupVertex r;
  r.x = lerp(a.x, b.x);
  r.y = lerp(a.y, b.y);
  r.z = lerp(a.z, b.z);
  r.invW = lerp(a.invW, b.invW);
  for (size_t i = 0; i < r.v.size(); ++i) r.v[i] = lerp(a.v[i], b.v[i]);
  return r;
}

}  // namespace

bool isFlatVarying(const LineState& state, int index) {
  return (state.flatShade && index < kTex0) || ((state.flatMask >> index) & 1u) != 0;
}

bool setupLine(const SetupVertex& v0, const SetupVertex& v1, const LineState& state,
               RasterPrim& out) {
  const float dx = v0.x - v1.x;
  const float dy = v0.y - v1.y;
  const float lengthSquared = dx * dx + dy * dy;
  if (lengthSquared == 0) return false;
  // Non-finite endpoints (NaN/Inf positions that pass the clip test) draw
  // nothing, as in the reference; so do endpoints beyond kMaxSetupCoordinate,
  // which only the clipper's float rounding at ~1e30 coordinates produces (the
  // reference's snap turns them into INT_MIN). Keeps the snapping defined.
  for (const float c : {v0.x, v0.y, v1.x, v1.y})
    if (!(std::fabs(c) < kMaxSetupCoordinate)) return false;

  // GL clamps to the implementation range [1, 255]; the width is then a whole number
  // of pixels.
  // A NaN width (glLineWidth accepts it) draws 1 pixel wide, as the reference does.
  const float width = std::isnan(state.width) ? 1.0f : std::clamp(state.width, 1.0f, 255.0f);
  const int halfWidth = roundHalfAway(width) * kSubpixelOne / 2;

  const bool xMajor = std::fabs(dx) >= std::fabs(dy);
  const Corners corners = xMajor ? xMajorCorners(v0, v1, dx, dy, halfWidth)
                                 : yMajorCorners(v0, v1, dx, dy, halfWidth);
  buildBoundingBox(corners, out);
  if (out.xmin > out.xmax || out.ymin > out.ymax) return false;
  buildEdges(corners, out);

  // Attribute gradient: (a0 - a1) * d_major * (1 + minor_slope^2) / |d|^2 along the
  // major axis, zero along the minor axis.
  float gradX = 0, gradY = 0;
  if (xMajor) {
    const float slope = dy / dx;
    gradX = dx * (1 + slope * slope);
  } else {
    const float slope = dx / dy;
    gradY = dy * (1 + slope * slope);
  }
  const float oneOverLen2 = 1.0f / lengthSquared;

  out.frontFacing = true;
  out.zOffset = 0.0f;
  out.z = majorAxisPlane(v0.z, v1.z, v0, gradX, gradY, oneOverLen2);
  out.w = majorAxisPlane(v0.invW, v1.invW, v0, gradX, gradY, oneOverLen2);
  out.numVaryings = state.numVaryings;
  out.perspectiveMask = 0;
  const SetupVertex& provoking = state.provokingFirst ? v0 : v1;
  for (int i = 0; i < state.numVaryings; ++i) {
    const auto idx = static_cast<size_t>(i);
    Plane& plane = out.planes[idx];
    if (isFlatVarying(state, i)) {
      plane = Plane{provoking.v[idx], 0.0f, 0.0f};
    } else if ((state.perspectiveMask >> i) & 1u) {
      plane = majorAxisPlane(v0.v[idx] * v0.invW, v1.v[idx] * v1.invW, v0, gradX, gradY,
                             oneOverLen2);
      out.perspectiveMask |= 1u << i;
    } else {
      plane = majorAxisPlane(v0.v[idx], v1.v[idx], v0, gradX, gradY, oneOverLen2);
    }
  }
  return true;
}

void stippleLine(const SetupVertex& v0, const SetupVertex& v1, const LineState& state,
                 bool resetCounter, LineStipple& stipple,
                 std::vector<LineSegment>& segments) {
  segments.clear();
  if (resetCounter) stipple.counter = 0;
  // Endpoints setupLine rejects give no segments (and no 2^31-pixel stipple walk).
  for (const float c : {v0.x, v0.y, v1.x, v1.y})
    if (!(std::fabs(c) < kMaxSetupCoordinate)) return;

  // Flat varyings first get the provoking vertex's value on both ends, so the split
  // points interpolate a constant.
  SetupVertex a = v0, b = v1;
  for (int i = 0; i < kVaryingCount; ++i) {
    if (!isFlatVarying(state, i)) continue;
    const auto idx = static_cast<size_t>(i);
    if (state.provokingFirst) {
      b.v[idx] = a.v[idx];
    } else {
      a.v[idx] = b.v[idx];
    }
  }

  // Length in pixels along the major axis; one stipple bit per pixel.
  const float adx = a.x > b.x ? a.x - b.x : b.x - a.x;
  const float ady = a.y > b.y ? a.y - b.y : b.y - a.y;
  const float length = std::max(adx, ady);
  const int pixels = std::isfinite(length) ? static_cast<int>(std::ceil(length)) : 0;

  const unsigned factor = static_cast<unsigned>(std::clamp(stipple.factor, 1, 256));
  auto bitIsSet = [&](int i) {
    const unsigned bit = ((stipple.counter + static_cast<unsigned>(i)) / factor) & 0xfu;
    return ((stipple.pattern >> bit) & 1u) != 0;
  };
  // Interpolation parameters are pixel indices divided by the length.
  auto emit = [&](float t0, float t1) {
    LineSegment seg{a, b};
    if (t0 > 0.0f) seg.v0 = lerpVertex(a, b, t0);
    if (t1 < 1.0f) seg.v1 = lerpVertex(a, b, t1);
    segments.push_back(seg);
  };

  bool on = false;
  float runStart = 0;
  for (int i = 0; i < pixels; ++i) {
    const bool bit = bitIsSet(i);
    if (bit == on) continue;
    if (on) {
      emit(runStart / length, static_cast<float>(i) / length);
    } else {
      runStart = static_cast<float>(i);
    }
    on = bit;
  }
  if (on && runStart < length) emit(runStart / length, 1.0f);
  stipple.counter += static_cast<unsigned>(pixels);
}

}  // namespace fgl::raster
