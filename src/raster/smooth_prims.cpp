#include "raster/smooth_prims.hpp"

#include <cmath>

namespace fgl::raster {
namespace {

// Mesa's CLAMP(x, lo, hi): x > lo ? (x > hi ? hi : x) : lo, so NaN gives lo.
float mesaClamp(float x, float lo, float hi) { return x > lo ? (x > hi ? hi : x) : lo; }

// llvmpipe's AA line and point size ranges (PIPE_CAPF_*_AA: 1 .. 255); the GL
// point size range GL_POINT_SIZE_MIN/MAX defaults to 0 .. 255.
constexpr float kMaxSmoothLineWidth = 255.0f;
constexpr float kMaxSmoothPointSize = 255.0f;

// As line_setup.cpp: beyond this only the clipper's rounding at ~1e30 goes, and
// the stipple walk would take 2^31 steps.
constexpr float kMaxSetupCoordinate = 1048576.0f;

void setCoverage(SetupVertex& v, float c0, float c1, float c2, float c3) {
  v.v[kSmooth + 0] = c0;
  v.v[kSmooth + 1] = c1;
  v.v[kSmooth + 2] = c2;
  v.v[kSmooth + 3] = c3;
}

// Flat varyings of both ends take the provoking vertex's value.
void resolveFlat(SetupVertex& a, SetupVertex& b, const LineState& state) {
  for (int i = 0; i < kVaryingCount; ++i) {
    if (!isFlatVarying(state, i)) continue;
    const auto idx = static_cast<size_t>(i);
    if (state.provokingFirst)
      b.v[idx] = a.v[idx];
    else
      a.v[idx] = b.v[idx];
  }
}

// The draw module's screen-space split of a stippled line: every output, the
// position included, as p + t * (q - p).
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

void smoothLineTriangles(const SetupVertex& a0, const SetupVertex& b0, const LineState& state, float glWidth,
                         SmoothTriangles& out) {
  SetupVertex a = a0, b = b0;
  resolveFlat(a, b, state);
  // The state tracker clamps smooth widths to [1, 255]; the AA stage widens
  // the quad by half a pixel on each side (a half width of 1 up to width 1).
  const float width = mesaClamp(glWidth, 1.0f, kMaxSmoothLineWidth);
  const float halfWidth = width <= 1.0f ? 1.0f : 0.5f * width + 0.5f;

  // Direction through libm's atan2f/cosf/sinf, as the draw module computes it.
  const float dx = b.x - a.x;
  const float dy = b.y - a.y;
  const float angle = ::atan2f(dy, dx);
  const float c = ::cosf(angle), s = ::sinf(angle);
  float halfLength = 0.5f * ::sqrtf(dx * dx + dy * dy);
  // Segments shorter than a pixel fade with their length (coverage 0 at length
  // 0); longer ones reach full coverage half a pixel inside each end.
  halfLength = halfLength < 0.5f ? 2.0f * halfLength : halfLength + 0.5f;
  const float tw = halfWidth;
  const float tl = 0.5f;  // the quad extends half a pixel beyond each endpoint

  // Corners: q0/q1 around a, q2/q3 around b; q0 and q2 on one side (+w), q1 and
  // q3 on the other. Written in the draw module's operation order.
  SetupVertex q[4] = {a, a, b, b};
  q[0].x += (-tl * c - tw * s);
  q[0].y += (-tl * s + tw * c);
  q[1].x += (-tl * c - -tw * s);
  q[1].y += (-tl * s + -tw * c);
  q[2].x += (tl * c - tw * s);
  q[2].y += (tl * s + tw * c);
  q[3].x += (tl * c - -tw * s);
  q[3].y += (tl * s + -tw * c);
  // (distance across, half width, distance along, half length): the shader's
  // coverage is sat(y - |x|) * sat(w - |z|).
  setCoverage(q[0], -halfWidth, halfWidth, -halfLength, halfLength);
  setCoverage(q[1], halfWidth, halfWidth, -halfLength, halfLength);
  setCoverage(q[2], -halfWidth, halfWidth, halfLength, halfLength);
  setCoverage(q[3], halfWidth, halfWidth, halfLength, halfLength);

  out.tri[0] = {q[2], q[1], q[0]};
  out.tri[1] = {q[3], q[1], q[2]};
}

void smoothPointTriangles(const SetupVertex& p, float glSize, SmoothTriangles& out) {
  // The state tracker clamps to GL_POINT_SIZE_MIN/MAX (0 .. 255 by default);
  // the AA stage draws sizes up to 2 with radius 1.
  const float size = mesaClamp(glSize, 0.0f, kMaxSmoothPointSize);
  const float radius = size <= 2.0f ? 1.0f : 0.5f * size;
  // k: the squared distance (in units of the radius) where the fade starts,
  // (1 - 1/r)^2 expanded as the draw module writes it.
  float k = 1.0f / radius;
  k = 1.0f - 2.0f * k + k * k;

  SetupVertex q[4] = {p, p, p, p};
  q[0].x -= radius;
  q[0].y -= radius;
  q[1].x += radius;
  q[1].y -= radius;
  q[2].x += radius;
  q[2].y += radius;
  q[3].x -= radius;
  q[3].y += radius;
  // (x, y) in [-1, 1] across the quad, k, and the constant 1.
  setCoverage(q[0], -1.0f, -1.0f, k, 1.0f);
  setCoverage(q[1], 1.0f, -1.0f, k, 1.0f);
  setCoverage(q[2], 1.0f, 1.0f, k, 1.0f);
  setCoverage(q[3], -1.0f, 1.0f, k, 1.0f);

  out.tri[0] = {q[0], q[1], q[2]};
  out.tri[1] = {q[0], q[2], q[3]};
}

void stippleSmoothLine(const SetupVertex& v0, const SetupVertex& v1, const LineState& state, bool resetCounter,
                       LineStipple& stipple, std::vector<LineSegment>& segments) {
  segments.clear();
  if (resetCounter) stipple.counter = 0;
  for (const float c : {v0.x, v0.y, v1.x, v1.y})
    if (!(std::fabs(c) < kMaxSetupCoordinate)) return;

  // The flat-shade stage runs before the stippler.
  SetupVertex a = v0, b = v1;
  resolveFlat(a, b, state);

  const float dx = b.x - a.x;
  const float dy = b.y - a.y;
  const float length = ::sqrtf(dx * dx + dy * dy);
  const int pixels = std::isfinite(length) ? static_cast<int>(::ceilf(length)) : 0;

  const unsigned factor = static_cast<unsigned>(stipple.factor < 1 ? 1 : stipple.factor > 256 ? 256 : stipple.factor);
  auto bitIsSet = [&](int i) {
    const unsigned bit = ((stipple.counter + static_cast<unsigned>(i)) / factor) & 0xfu;
    return ((stipple.pattern >> bit) & 1u) != 0;
  };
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
