// Homogeneous polygon clipping against the 6 frustum planes and up to 6 user
// planes, reproducing the reference's draw-module clipper
// (research/mesa-reference.md §4.2): Sutherland–Hodgman over the set plane bits
// in increasing order, its two t branches, clip-space interpolation of every
// attribute, an unfused window transform for new vertices, and a fan
// (v[i-1], v[i], v[0]) whose v[0] carries the provoking vertex's flat values.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

#include "transform/viewport.hpp"
#include "vertex/vertex_types.hpp"

namespace fgl {

inline constexpr int kFrustumPlanes = 6;
inline constexpr int kMaxUserPlanes = 8;
inline constexpr int kMaxClippedVertices = 3 + kFrustumPlanes + kMaxUserPlanes + 2;

// Clip-test bits as the reference's vertex stage computes them.
uint32_t computeClipMask(const float clip[4], const std::array<std::array<float, 4>, kMaxUserPlanes>& userPlanes,
                         uint32_t userPlaneMask);

struct ClipTriangle {
  const ProcessedVertex* v[3];
  bool edge[3];  // edge i runs from v[i] to v[(i+1)%3] and is a boundary edge of the original polygon
  bool resetStipple = false;  // first triangle of its primitive (restarts the line stipple of unfilled edges)
};

class Clipper {
 public:
  void configure(const ViewportTransform& viewport, const std::array<std::array<float, 4>, kMaxUserPlanes>& userPlanes,
                 uint32_t userPlaneMask, bool flatShade) {
    viewport_ = viewport;
    userPlanes_ = userPlanes;
    userPlaneMask_ = userPlaneMask;
    flatShade_ = flatShade;
  }

  // Clips triangle (a, b, c) whose provoking vertex is c (last-vertex
  // convention) and calls emit(ClipTriangle) for each output triangle.
  // edges[i] tells whether edge i of the input is a boundary edge.
  template <class Emit>
  void clipTriangle(const ProcessedVertex& a, const ProcessedVertex& b, const ProcessedVertex& c,
                    const bool edges[3], Emit&& emit);

  // Clips segment (a, b); returns false if nothing remains. The clipped ends are
  // written to outA/outB (which may alias a/b when that end is inside).
  bool clipLine(const ProcessedVertex& a, const ProcessedVertex& b, ProcessedVertex& outA, ProcessedVertex& outB) const;

 private:
  float planeDistance(const ProcessedVertex& v, int plane) const;
  // new = out + t * (in - out) for position and every attribute; window by the unfused transform.
  void interpolate(ProcessedVertex& dst, float t, const ProcessedVertex& out, const ProcessedVertex& in) const;

  ViewportTransform viewport_;
  std::array<std::array<float, 4>, kMaxUserPlanes> userPlanes_{};
  uint32_t userPlaneMask_ = 0;
  bool flatShade_ = false;
  std::array<ProcessedVertex, kMaxClippedVertices + 2> scratch_{};
};

template <class Emit>
void Clipper::clipTriangle(const ProcessedVertex& a, const ProcessedVertex& b, const ProcessedVertex& c,
                           const bool edges[3], Emit&& emit) {
  uint32_t mask = a.clipMask | b.clipMask | c.clipMask;
  const ProcessedVertex* bufA[kMaxClippedVertices + 1];
  const ProcessedVertex* bufB[kMaxClippedVertices + 1];
  bool edgeA[kMaxClippedVertices + 1], edgeB[kMaxClippedVertices + 1];
  const ProcessedVertex** in = bufA;
  const ProcessedVertex** out = bufB;
  bool* inEdge = edgeA;
  bool* outEdge = edgeB;
  in[0] = &a;
  in[1] = &b;
  in[2] = &c;
  inEdge[0] = edges[0];
  inEdge[1] = edges[1];
  inEdge[2] = edges[2];
  int n = 3;
  int scratchUsed = 0;

  while (mask != 0 && n >= 3) {
    const int plane = __builtin_ctz(mask);
    mask &= mask - 1;
    const ProcessedVertex* prev = in[0];
    bool prevEdge = inEdge[0];
    float dpPrev = planeDistance(*prev, plane);
    if (!std::isfinite(dpPrev)) return;
    if (n >= kMaxClippedVertices) return;
    in[n] = in[0];
    inEdge[n] = inEdge[0];
    int outCount = 0;
    for (int i = 1; i <= n; ++i) {
      const ProcessedVertex* cur = in[i];
      const bool curEdge = inEdge[i];
      const float dp = planeDistance(*cur, plane);
      if (!std::isfinite(dp)) return;
      bool differentSign;
      if (dpPrev >= 0.0f) {
        if (outCount >= kMaxClippedVertices) return;
        outEdge[outCount] = prevEdge;
        out[outCount++] = prev;
        differentSign = dp < 0.0f;
      } else {
        differentSign = !(dp < 0.0f);
      }
      if (differentSign) {
        if (outCount >= kMaxClippedVertices || scratchUsed >= static_cast<int>(scratch_.size())) return;
        ProcessedVertex& nv = scratch_[static_cast<size_t>(scratchUsed++)];
        const float denom = dp - dpPrev;
        if (dp < 0.0f) {  // leaving the half-space
          if (-dp < dpPrev)
            interpolate(nv, dp / denom, *cur, *prev);
          else
            interpolate(nv, -dpPrev / denom, *prev, *cur);
          // User planes show an edge along the cut; frustum planes do not.
          nv.edgeFlag = plane >= kFrustumPlanes;
          outEdge[outCount] = plane >= kFrustumPlanes ? true : prevEdge;
        } else {  // coming back in
          if (-dpPrev < dp)
            interpolate(nv, -dpPrev / denom, *prev, *cur);
          else
            interpolate(nv, dp / denom, *cur, *prev);
          nv.edgeFlag = prev->edgeFlag;
          outEdge[outCount] = prevEdge;
        }
        out[outCount++] = &nv;
      }
      prev = cur;
      prevEdge = curEdge;
      dpPrev = dp;
    }
    std::swap(in, out);
    std::swap(inEdge, outEdge);
    n = outCount;
  }
  if (n < 3) return;

  if (flatShade_ && in[0] != &c) {
    if (scratchUsed >= static_cast<int>(scratch_.size())) return;
    ProcessedVertex& dup = scratch_[static_cast<size_t>(scratchUsed++)];
    dup = *in[0];
    for (int s = 0; s < 2; ++s)
      for (int k = 0; k < 4; ++k) {
        dup.front[s][k] = c.front[s][k];
        dup.back[s][k] = c.back[s][k];
      }
    in[0] = &dup;
  }
  // Fan (v[i-1], v[i], v[0]); edge flags follow the polygon's boundary.
  for (int i = 2; i < n; ++i) {
    ClipTriangle t;
    t.v[0] = in[i - 1];
    t.v[1] = in[i];
    t.v[2] = in[0];
    t.edge[0] = inEdge[i - 1];
    t.edge[1] = (i == n - 1) ? inEdge[i] : false;
    t.edge[2] = (i == 2) ? inEdge[0] : false;
    t.resetStipple = (i == 2);
    emit(t);
  }
}

}  // namespace fgl
