#include "clip/clipper.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace fgl {
namespace {

// The draw module's fixed frustum planes, as (a, b, c, d) with distance a*x + b*y + c*z + d*w.
constexpr float kFrustum[kFrustumPlanes][4] = {
    {-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {0, 0, -1, 1},
};

inline float dot4(const float* a, const float* b) { return ((a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]) + a[3] * b[3]; }

inline float lerp(float t, float out, float in) { return out + t * (in - out); }

}  // namespace

uint32_t computeClipMask(const float clip[4], const std::array<std::array<float, 4>, kMaxUserPlanes>& userPlanes,
                         uint32_t userPlaneMask) {
  const float x = clip[0], y = clip[1], z = clip[2], w = clip[3];
  uint32_t mask = 0;
  // NaN compares false everywhere, as the JIT's ordered comparisons do.
  if (x > w) mask |= 1u << 0;
  if (0.0f > x + w) mask |= 1u << 1;
  if (y > w) mask |= 1u << 2;
  if (0.0f > y + w) mask |= 1u << 3;
  if (0.0f > z + w) mask |= 1u << 4;
  if (z > w) mask |= 1u << 5;
  for (uint32_t m = userPlaneMask; m != 0; m &= m - 1) {
    const int i = __builtin_ctz(m);
    const auto& p = userPlanes[static_cast<size_t>(i)];
    // JIT: first product rounded, then a chain of fused multiply-adds.
    float sum = p[0] * x;
    sum = std::fma(p[1], y, sum);
    sum = std::fma(p[2], z, sum);
    sum = std::fma(p[3], w, sum);
    if (0.0f > sum) mask |= 1u << (kFrustumPlanes + i);
  }
  return mask;
}

float Clipper::planeDistance(const ProcessedVertex& v, int plane) const {
  if (plane < kFrustumPlanes) return dot4(v.clip, kFrustum[plane]);
  return dot4(v.clip, userPlanes_[static_cast<size_t>(plane - kFrustumPlanes)].data());
}

bool Clipper::clipLine(const ProcessedVertex& a, const ProcessedVertex& b, ProcessedVertex& outA,
                       ProcessedVertex& outB) const {
  const uint32_t all = a.clipMask | b.clipMask;
  if (all == 0) {
    outA = a;
    outB = b;
    return true;
  }
  if (a.clipMask & b.clipMask) return false;
  // Parametric clipping: t0 trims from a, t1 from b, over the set planes in order.
  float t0 = 0.0f, t1 = 0.0f;
  for (uint32_t m = all; m != 0; m &= m - 1) {
    const int plane = __builtin_ctz(m);
    const float dp0 = planeDistance(a, plane);
    const float dp1 = planeDistance(b, plane);
    if (!std::isfinite(dp0) || !std::isfinite(dp1)) return false;
    if (dp1 < 0.0f) t1 = std::max(t1, dp1 / (dp1 - dp0));
    if (dp0 < 0.0f) t0 = std::max(t0, dp0 / (dp0 - dp1));
    if (t0 + t1 >= 1.0f) return false;
  }
  // The provoking vertex is b: a trimmed end takes b's flat values.
  if (a.clipMask) {
    interpolate(outA, t0, a, b);
    if (flatShade_) {
      std::memcpy(outA.front, b.front, sizeof(outA.front));
      std::memcpy(outA.back, b.back, sizeof(outA.back));
    }
  } else {
    outA = a;
  }
  if (b.clipMask) {
    interpolate(outB, t1, b, a);
    if (flatShade_) {  // the trimmed provoking end keeps its own flat colour
      std::memcpy(outB.front, b.front, sizeof(outB.front));
      std::memcpy(outB.back, b.back, sizeof(outB.back));
    }
  } else {
    outB = b;
  }
  return true;
}

void Clipper::interpolate(ProcessedVertex& dst, float t, const ProcessedVertex& out, const ProcessedVertex& in) const {
  for (int k = 0; k < 4; ++k) dst.clip[k] = lerp(t, out.clip[k], in.clip[k]);
  viewport_.applyUnfused(dst.clip, dst.window);
  for (int s = 0; s < 2; ++s)
    for (int k = 0; k < 4; ++k) {
      dst.front[s][k] = lerp(t, out.front[s][k], in.front[s][k]);
      dst.back[s][k] = lerp(t, out.back[s][k], in.back[s][k]);
    }
  for (int k = 0; k < 4; ++k) dst.texCoord[k] = lerp(t, out.texCoord[k], in.texCoord[k]);
  dst.fog = lerp(t, out.fog, in.fog);
  dst.clipMask = 0;
  dst.edgeFlag = false;
}

}  // namespace fgl
