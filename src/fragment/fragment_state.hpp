// The per-fragment operations' validated snapshot, and the ops themselves in
// the reference's arithmetic: colour sum and saturate in float, RNE to unorm8,
// depth as RNE(z * (2^24 - 1)) compared as integers, blending in unorm8 with
// llvmpipe's normalised multiply.
#pragma once

#include <GL/gl.h>

#include <cstdint>

#include "texture/texture_object.hpp"

namespace fgl {

struct FragmentState {
  bool depthTest = false;
  GLenum depthFunc = GL_LESS;
  bool depthWrite = true;
  bool alphaTest = false;
  GLenum alphaFunc = GL_ALWAYS;
  float alphaRef = 0;
  uint8_t alphaRef8 = 0;  // the reference value as the RGBA8 buffer stores it
  bool blend = false;
  GLenum blendSrc = GL_ONE, blendDst = GL_ZERO;
  uint8_t blendColor8[4]{};  // GL_BLEND_COLOR in the buffer's unorm8
  uint32_t colorWriteMask = 0xffffffffu;  // byte mask over RGBA8
  bool stencilTest = false;
  GLenum stencilFunc = GL_ALWAYS;
  uint32_t stencilRef8 = 0;  // reference clamped to the 8 stencil bits
  uint32_t stencilValueMask = 0xff, stencilWriteMask = 0xff;
  GLenum stencilFailOp = GL_KEEP, stencilDepthFailOp = GL_KEEP, stencilPassOp = GL_KEEP;
  bool logicOpEnabled = false;  // replaces blending (the kernels route it through blendPixel)
  GLenum logicOp = GL_COPY;
  bool colorSum = false;
  // Texturing (null: off): the sampler prepared for this draw and the environment.
  const tex::SamplerView* sampler = nullptr;
  tex::TexEnvParams texEnv;
  // Fog in the reference's fragment program: f from the interpolated |z_eye|
  // with the precomputed parameters (linear: c*p0 + p1; exp: 2^-(c*p2);
  // exp2: 2^-((c*p3)^2)), saturated, then rgb = fogColor*(1-f) + rgb*f.
  bool fog = false;
  GLenum fogMode = GL_EXP;
  float fogParams[4]{};
  float fogColor[3]{};                  // add the secondary colour (separate specular)
  // Drawable region in the Y-down pixel space: framebuffer ∩ scissor, inclusive.
  int xmin = 0, ymin = 0, xmax = -1, ymax = -1;
  bool drawsNothing() const { return xmax < xmin || ymax < ymin; }
};

inline bool compareDepth(GLenum func, uint32_t fragment, uint32_t stored) {
  switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return fragment < stored;
    case GL_EQUAL: return fragment == stored;
    case GL_LEQUAL: return fragment <= stored;
    case GL_GREATER: return fragment > stored;
    case GL_NOTEQUAL: return fragment != stored;
    case GL_GEQUAL: return fragment >= stored;
    default: return true;  // GL_ALWAYS
  }
}

inline bool compareAlpha(GLenum func, float a, float ref) {
  switch (func) {
    case GL_NEVER: return false;
    case GL_LESS: return a < ref;
    case GL_EQUAL: return a == ref;
    case GL_LEQUAL: return a <= ref;
    case GL_GREATER: return a > ref;
    case GL_NOTEQUAL: return a != ref;
    case GL_GEQUAL: return a >= ref;
    default: return true;
  }
}

// Depth as the reference stores it: clamp to [0, 1], then RNE(z * 16777215.0f).
inline uint32_t depthToZ24(float z) {
  z = (z > 0.0f) ? z : 0.0f;  // NaN -> 0
  z = (z < 1.0f) ? z : 1.0f;
  return static_cast<uint32_t>(static_cast<int32_t>(__builtin_nearbyintf(z * 16777215.0f)));
}

// llvmpipe's unorm8 multiply: (ab + (ab >> 8) + 128) >> 8, ab = a * b.
inline uint32_t mulUnorm8(uint32_t a, uint32_t b) {
  uint32_t ab = a * b;
  ab += ab >> 8;
  ab += 0x80;
  return ab >> 8;
}

void blendPixel(const FragmentState& fs, const uint8_t src[4], uint8_t dst[4]);

}  // namespace fgl
