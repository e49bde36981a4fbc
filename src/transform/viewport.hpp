// The viewport transform in the reference's Y-down window space
// (research/mesa-reference.md §4.1).
#pragma once

#include <cmath>

namespace fgl {

struct ViewportTransform {
  float sx = 0, sy = 0, sz = 0, tx = 0, ty = 0, tz = 0;

  // glViewport/glDepthRange values and the framebuffer height (OSMesa renders
  // Y-down and flips on read-back).
  static ViewportTransform make(int x, int y, int width, int height, double n, double f, int framebufferHeight) {
    ViewportTransform v;
    const float halfW = 0.5f * static_cast<float>(width);
    const float halfH = 0.5f * static_cast<float>(height);
    v.sx = halfW;
    v.tx = halfW + static_cast<float>(x);
    v.sy = -halfH;
    v.ty = static_cast<float>(framebufferHeight) - (halfH + static_cast<float>(y));
    v.sz = static_cast<float>(0.5 * (f - n));
    v.tz = static_cast<float>(0.5 * (n + f));
    return v;
  }

  // Vertex path (JIT): the product with 1/w is rounded, then fused multiply-add.
  void applyFused(const float clip[4], float out[4]) const {
    const float invW = 1.0f / clip[3];
    out[0] = std::fma(clip[0] * invW, sx, tx);
    out[1] = std::fma(clip[1] * invW, sy, ty);
    out[2] = std::fma(clip[2] * invW, sz, tz);
    out[3] = invW;
  }

  // Clipper path (C code): every operation rounded, no fusion.
  void applyUnfused(const float clip[4], float out[4]) const {
    const float invW = 1.0f / clip[3];
    out[0] = clip[0] * invW * sx + tx;
    out[1] = clip[1] * invW * sy + ty;
    out[2] = clip[2] * invW * sz + tz;
    out[3] = invW;
  }
};

}  // namespace fgl
