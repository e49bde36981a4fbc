// The per-pixel kernels, compiled twice (shade_fma.cpp with FMA and SSE4.1
// instructions, shade_nofma.cpp for baseline x86-64); shade.cpp picks the
// variant matching the host, since llvmpipe's results follow the host too.
// Include inside a namespace, with FGL_SHADE_HW_FMA defined to 0 or 1.

enum ShadeFlag : int {
  kDepthTest = 1 << 0,
  kBlend = 1 << 1,
  kAlphaTest = 1 << 2,
  kColorSum = 1 << 3,
  kPerspective = 1 << 4,
  kStencil = 1 << 5,
  kTexture = 1 << 6,
  kShadeFlagCount = 1 << 7,
};
constexpr int kRuntime = -1;

int flagsFor(const RasterPrim& p, const FragmentState& fs) {
  int f = 0;
  if (fs.depthTest) f |= kDepthTest;
  if (fs.blend) f |= kBlend;
  if (fs.alphaTest) f |= kAlphaTest;
  if (fs.colorSum) f |= kColorSum;
  if (p.perspectiveMask != 0) f |= kPerspective;
  if (fs.stencilTest) f |= kStencil;
  if (fs.sampler != nullptr && p.numVaryings >= kTex0 + 4) f |= kTexture;
  return f;
}

// floor(a / b) for b > 0, exact in integers.
inline int64_t floorDiv(int64_t a, int64_t b) {
  const int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}

// Narrows [xl, xr] to the pixels of row py that are inside every edge: the
// same strict integer inequalities as a per-pixel test, solved for px.
bool coveredSpan(const RasterPrim& prim, int py, int& xl, int& xr) {
  int64_t lo = xl, hi = xr;
  for (int e = 0; e < prim.numEdges; ++e) {
    const EdgeFn& f = prim.edges[static_cast<size_t>(e)];
    const int64_t base = f.c + f.stepY * py;  // value(px) = base + stepX * px > 0
    if (f.stepX > 0) {
      lo = std::max(lo, floorDiv(-base, f.stepX) + 1);
    } else if (f.stepX < 0) {
      hi = std::min(hi, floorDiv(base - 1, -f.stepX));
    } else if (base <= 0) {
      return false;
    }
    if (lo > hi) return false;
  }
  xl = static_cast<int>(lo);
  xr = static_cast<int>(hi);
  return true;
}

// llvmpipe's per-pixel a0 + dadx*x + dady*y: fused multiply-adds on an FMA
// host, separately rounded mul + add otherwise (as llvmpipe itself does).
inline float mulAdd(float a, float b, float c) {
#if FGL_SHADE_HW_FMA
  return __builtin_fmaf(a, b, c);
#else
  return a * b + c;
#endif
}
// Conversions defined here rather than taken from shared inline headers, so
// each variant's code (with or without SSE4.1 rounding) stays in its own TU.
inline uint8_t toUnorm8(float c) {
  c = (c > 0.0f) ? c : 0.0f;  // fsat: NaN -> 0
  c = (c < 1.0f) ? c : 1.0f;
  return static_cast<uint8_t>(__builtin_nearbyintf(c * 255.0f));
}
inline uint32_t toZ24(float z) {
  z = (z > 0.0f) ? z : 0.0f;
  z = (z < 1.0f) ? z : 1.0f;
  return static_cast<uint32_t>(static_cast<int32_t>(__builtin_nearbyintf(z * 16777215.0f)));
}

// The GL stencil operation on the 8-bit stored value, through the write mask.
inline void writeStencil(const FragmentState& fs, GLenum op, uint32_t stored, uint32_t* ds) {
  uint32_t v = stored;
  switch (op) {
    case GL_ZERO: v = 0; break;
    case GL_REPLACE: v = fs.stencilRef8; break;
    case GL_INCR: v = stored < 255 ? stored + 1 : 255; break;
    case GL_DECR: v = stored > 0 ? stored - 1 : 0; break;
    case GL_INVERT: v = ~stored & 0xffu; break;
    case GL_INCR_WRAP: v = (stored + 1) & 0xffu; break;
    case GL_DECR_WRAP: v = (stored - 1) & 0xffu; break;
    default: return;  // GL_KEEP
  }
  const uint32_t mask = fs.stencilWriteMask & 0xffu;
  const uint32_t merged = (stored & ~mask) | (v & mask);
  *ds = (*ds & 0x00ffffffu) | (merged << 24);
}

inline float evalPlane(const Plane& p, float fx, float fy) { return mulAdd(p.dady, fy, mulAdd(p.dadx, fx, p.a0)); }

// Smooth lines and points (raster/smooth_prims.hpp): the draw module's lowering
// of the fragment shader scales the final, already saturated alpha by a
// coverage computed from the kSmooth varying; points also discard outside their
// circle. Separately rounded float operations (llvmpipe fuses none of them).
// Returns false for a discarded fragment.
inline bool applySmoothCoverage(const RasterPrim& prim, float fx, float fy, float& alpha) {
  const bool perspective = prim.perspectiveMask & (1u << kSmooth);
  const float oow = perspective ? 1.0f / evalPlane(prim.w, fx, fy) : 1.0f;
  float s[4];
  for (int k = 0; k < 4; ++k) {
    s[k] = evalPlane(prim.planes[static_cast<size_t>(kSmooth + k)], fx, fy);
    if (perspective) s[k] = s[k] * oow;
  }
  auto sat = [](float v) {  // fmin(fmax(v, 0), 1): NaN -> 0
    v = (v > 0.0f) ? v : 0.0f;
    return (v < 1.0f) ? v : 1.0f;
  };
  const float a = sat(alpha);
  if (prim.smooth == SmoothKind::kLine) {
    const float across = sat(s[1] + -std::fabs(s[0]));
    const float along = sat(s[3] + -std::fabs(s[2]));
    alpha = a * (across * along);
    return true;
  }
  const float dist = s[0] * s[0] + s[1] * s[1];
  if (s[3] < dist) return false;
  const float coverage = (1.0f / (s[3] + -s[2])) * (s[3] + -dist);
  // As the reference selects it: the fade value inside radius k, 1 outside it.
  alpha = a * (s[2] >= dist ? coverage : s[3]);
  return true;
}

// Everything after the fragment's primary colour is known (texturing done):
// colour sum, fog, alpha test, stencil and depth tests, blending, masked write.
template <int Flags>
__attribute__((always_inline)) inline void finishFragment(const RasterPrim& prim, const FragmentState& fs,
                                                         int flags, float color[4], const float* secondary,
                                                         float fogCoord, bool fogOn, float fx, float fy, int px,
                                                         uint8_t* colorRow, uint32_t* depthRow) {
  const bool depthTest = flags & kDepthTest;
  const bool blend = flags & kBlend;
  const bool alphaTest = flags & kAlphaTest;
  const bool colorSum = flags & kColorSum;
  const bool stencilTest = flags & kStencil;
  if (colorSum)
    for (int c = 0; c < 3; ++c) color[c] = color[c] + secondary[c];
  if (fogOn) {
    float f;
    if (fs.fogMode == GL_LINEAR) {
      f = fogCoord * fs.fogParams[0] + fs.fogParams[1];
    } else if (fs.fogMode == GL_EXP) {
      f = refmath::exp2Llvmpipe(-(fogCoord * fs.fogParams[2]));
    } else {
      const float t = fogCoord * fs.fogParams[3];
      f = refmath::exp2Llvmpipe(-(t * t));
    }
    f = std::min(std::max(f, 0.0f), 1.0f);  // saturate, as min(max(f, 0), 1)
    const float g = 1.0f - f;
    for (int c = 0; c < 3; ++c) color[c] = fs.fogColor[c] * g + color[c] * f;
  }

  // Smooth line/point coverage: after colour sum and fog, before the alpha test.
  if (prim.smooth != SmoothKind::kNone && !applySmoothCoverage(prim, fx, fy, color[3])) return;

  if (alphaTest) {
    // llvmpipe tests alpha in the colour buffer's precision: both sides as unorm8.
    const uint8_t a8 = toUnorm8(color[3]);
    if (!compareAlpha(fs.alphaFunc, float(a8), float(fs.alphaRef8))) return;
  }

  if (stencilTest) {
    // Stencil in the high 8 bits of the packed depth/stencil word; the depth
    // test only runs for fragments that pass the stencil test.
    uint32_t* ds = depthRow + px;
    const uint32_t stored = *ds >> 24;
    const uint32_t ref = fs.stencilRef8;
    if (!compareDepth(fs.stencilFunc, ref & fs.stencilValueMask, stored & fs.stencilValueMask)) {
      writeStencil(fs, fs.stencilFailOp, stored, ds);
      return;
    }
    bool depthPass = true;
    uint32_t z24 = 0;
    if (depthTest) {
      z24 = toZ24(evalPlane(prim.z, fx, fy) + prim.zOffset);
      depthPass = compareDepth(fs.depthFunc, z24, *ds & 0x00ffffffu);
    }
    writeStencil(fs, depthPass ? fs.stencilPassOp : fs.stencilDepthFailOp, stored, ds);
    if (!depthPass) return;
    if (depthTest && fs.depthWrite) *ds = (*ds & 0xff000000u) | z24;
  } else if (depthTest) {
    const float z = evalPlane(prim.z, fx, fy) + prim.zOffset;
    const uint32_t z24 = toZ24(z);
    uint32_t* dz = depthRow + px;
    const uint32_t stored = *dz & 0x00ffffffu;
    if (!compareDepth(fs.depthFunc, z24, stored)) return;
    if (fs.depthWrite) *dz = (*dz & 0xff000000u) | z24;
  }

  uint8_t src[4];
  for (int c = 0; c < 4; ++c) src[c] = toUnorm8(color[c]);
  uint8_t* dst = colorRow + 4 * static_cast<ptrdiff_t>(px);
  if (blend) {
    uint8_t blended[4] = {dst[0], dst[1], dst[2], dst[3]};
    blendPixel(fs, src, blended);
    std::memcpy(src, blended, 4);
  }
  const uint32_t writeMask = fs.colorWriteMask;
  if (writeMask == 0xffffffffu) {
    std::memcpy(dst, src, 4);
  } else {
    uint32_t d, s;
    std::memcpy(&d, dst, 4);
    std::memcpy(&s, src, 4);
    d = (d & ~writeMask) | (s & writeMask);
    std::memcpy(dst, &d, 4);
  }
}

// The varyings of one pixel as llvmpipe's interpolation gives them: colours
// (numColor of them), the texture coordinate when `texCoords`, the fog coordinate.
struct PixelVaryings {
  float color[8];
  float strq[4];
  float fog = 0.0f;
};

__attribute__((always_inline)) inline void interpolate(const RasterPrim& prim, bool perspective, int numColor,
                                                      bool texCoords, bool fogOn, float fx, float fy,
                                                      PixelVaryings& out) {
  float oow = 1.0f;
  if (perspective) oow = 1.0f / evalPlane(prim.w, fx, fy);
  auto eval = [&](int k) {
    float a = evalPlane(prim.planes[static_cast<size_t>(k)], fx, fy);
    if (perspective && (prim.perspectiveMask & (1u << k))) a = a * oow;
    return a;
  };
  for (int k = 0; k < numColor; ++k) out.color[k] = eval(k);
  if (texCoords)
    for (int k = 0; k < 4; ++k) out.strq[k] = eval(kTex0 + k);
  if (fogOn) out.fog = eval(kFog);
}

#include "texture/sampler_kernels.inc"

// Textured primitives: llvmpipe shades 2x2 quads (aligned to even pixel
// coordinates) and derives the texture LOD from the quad's four coordinates,
// so pixels outside the primitive are interpolated too (as helpers).
template <int Flags>
void shadeQuads(const RasterPrim& prim, const FragmentState& fs, Framebuffer& fb, int flags) {
  const bool perspective = flags & kPerspective;
  const int x0 = std::max(prim.xmin, fs.xmin), x1 = std::min(prim.xmax, fs.xmax);
  const int y0 = std::max(prim.ymin, fs.ymin), y1 = std::min(prim.ymax, fs.ymax);
  if (x0 > x1 || y0 > y1) return;
  const int numColor = (flags & kColorSum) ? 8 : 4;
  const bool fogOn = fs.fog && prim.numVaryings > kFog;
  for (int qy = y0 & ~1; qy <= y1; qy += 2) {
    int spanL[2] = {0, 0}, spanR[2] = {-1, -1};
    uint32_t stippleRow[2] = {0, 0};
    bool anyRow = false;
    for (int r = 0; r < 2; ++r) {
      const int py = qy + r;
      int xl = x0, xr = x1;
      if (py < y0 || py > y1 || !coveredSpan(prim, py, xl, xr)) continue;
      spanL[r] = xl;
      spanR[r] = xr;
      stippleRow[r] = prim.stipple ? prim.stipple[py & 31] : 0xffffffffu;
      anyRow = true;
    }
    if (!anyRow) continue;
    const int qxBegin = std::min(spanR[0] >= spanL[0] ? spanL[0] : x1, spanR[1] >= spanL[1] ? spanL[1] : x1) & ~3;
    const int qxEnd = std::max(spanR[0], spanR[1]);
    // llvmpipe shades two horizontally adjacent quads (x = 4k, 4k + 2) as one
    // 8-wide vector on AVX hosts; on its float path with different min and mag
    // filters the pair shares the filter choice, so both are sampled together
    // (an uncovered partner included, from its plane equations).
    const bool pairs = FGL_SHADE_HW_FMA && fs.sampler->valid && !fs.sampler->aos &&
                       fs.sampler->minLinear != fs.sampler->magLinear;
    for (int px4 = qxBegin; px4 <= qxEnd; px4 += 4) {
      bool covered[2][4];
      bool anyQuad[2] = {false, false};
      for (int q = 0; q < 2; ++q)
        for (int i = 0; i < 4; ++i) {
          const int px = px4 + 2 * q + (i & 1), r = i >> 1;
          covered[q][i] = px >= spanL[r] && px <= spanR[r] && ((stippleRow[r] << (px & 31)) & 0x80000000u);
          anyQuad[q] |= covered[q][i];
        }
      if (!anyQuad[0] && !anyQuad[1]) continue;
      PixelVaryings pv[2][4];
      float strq[2][4][4];
      float texel[2][4][4] = {};
      for (int q = 0; q < 2; ++q) {
        if (!anyQuad[q] && !pairs) continue;
        for (int i = 0; i < 4; ++i) {
          interpolate(prim, perspective, numColor, true, fogOn, static_cast<float>(px4 + 2 * q + (i & 1)),
                      static_cast<float>(qy + (i >> 1)), pv[q][i]);
          std::memcpy(strq[q][i], pv[q][i].strq, sizeof(strq[q][i]));
        }
      }
      if (pairs) {
        tex::sampleQuadPair(*fs.sampler, strq, texel);
      } else {
        for (int q = 0; q < 2; ++q)
          if (anyQuad[q]) tex::sampleQuad(*fs.sampler, strq[q], texel[q]);
      }
      for (int q = 0; q < 2; ++q) {
        if (!anyQuad[q]) continue;
        for (int i = 0; i < 4; ++i) {
          if (!covered[q][i]) continue;
          const int px = px4 + 2 * q + (i & 1), py = qy + (i >> 1);
          const int glRow = fb.height - 1 - py;
          uint8_t* colorRow = fb.colorAt(0, glRow);
          uint32_t* depthRow = fb.depthStencil.empty() ? nullptr : fb.depthAt(0, glRow);
          float color[4];
          tex::applyTexEnv(fs.texEnv, pv[q][i].color, texel[q][i], color);
          finishFragment<Flags>(prim, fs, flags, color, pv[q][i].color + kColor1, pv[q][i].fog, fogOn,
                                static_cast<float>(px), static_cast<float>(py), px, colorRow, depthRow);
        }
      }
    }
  }
}

template <int Flags>
void shadeKernel(const RasterPrim& prim, const FragmentState& fs, Framebuffer& fb) {
  const int flags = (Flags == kRuntime) ? flagsFor(prim, fs) : Flags;
  if constexpr (Flags == kRuntime || (Flags & kTexture) != 0) {
    if (flags & kTexture) {
      shadeQuads<Flags>(prim, fs, fb, flags);
      return;
    }
  }
  const bool perspective = flags & kPerspective;
  const int x0 = std::max(prim.xmin, fs.xmin), x1 = std::min(prim.xmax, fs.xmax);
  const int y0 = std::max(prim.ymin, fs.ymin), y1 = std::min(prim.ymax, fs.ymax);
  if (x0 > x1 || y0 > y1) return;
  const int numColor = (flags & kColorSum) ? 8 : 4;
  const bool fogOn = fs.fog && prim.numVaryings > kFog;  // (bitmaps carry no fog coordinate)

  for (int py = y0; py <= y1; ++py) {
    int xl = x0, xr = x1;
    if (!coveredSpan(prim, py, xl, xr)) continue;
    const int glRow = fb.height - 1 - py;
    const float fy = static_cast<float>(py);
    uint8_t* colorRow = fb.colorAt(0, glRow);
    uint32_t* depthRow = fb.depthStencil.empty() ? nullptr : fb.depthAt(0, glRow);
    const uint32_t stippleRow = prim.stipple ? prim.stipple[py & 31] : 0xffffffffu;
    for (int px = xl; px <= xr; ++px) {
      if (!((stippleRow << (px & 31)) & 0x80000000u)) continue;
      const float fx = static_cast<float>(px);
      PixelVaryings pv;
      interpolate(prim, perspective, numColor, false, fogOn, fx, fy, pv);
      float color[4] = {pv.color[0], pv.color[1], pv.color[2], pv.color[3]};
      finishFragment<Flags>(prim, fs, flags, color, pv.color + kColor1, pv.fog, fogOn, fx, fy, px, colorRow,
                            depthRow);
    }
  }
}

using ShadeFn = void (*)(const RasterPrim&, const FragmentState&, Framebuffer&);

template <int... I>
constexpr std::array<ShadeFn, sizeof...(I)> makeTable(std::integer_sequence<int, I...>) {
  return {&shadeKernel<I>...};
}
constexpr auto kShadeKernels = makeTable(std::make_integer_sequence<int, kShadeFlagCount>{});

