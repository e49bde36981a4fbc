// Per-fragment texture sampling and environment, as llvmpipe (Mesa 22.3.6)
// runs them in the fixed-function fragment shader. Include inside a namespace,
// with FGL_SHADE_HW_FMA defined to 0 or 1 (llvmpipe's float lerps are
// llvm.fmuladd, fused on an FMA host: lp_build_lerp_simple -> lp_build_mad).
// Needs <cmath>, <cstdint>, <cstring>, <algorithm> and texture/sampler.hpp.
//
// Order of the fixed-function fragment program (ff_fragment_shader.cpp
// emit_instructions): texture sample, texture environment, then + secondary
// colour (rgb only) when separate specular or colour sum is on, then fog, then
// the output saturate. Per sample (lp_build_sample_soa_code): coordinates are
// projected (nir_lower_tex lower_txp: s * frcp(q), frcp = 1.0f / q, lp_build_rcp),
// one LOD per 2x2 quad from the projected coordinates of its pixels 0, 1, 2,
// then the level(s) are filtered on the 8-bit or the float path.
//
// Vertex side (for the lead; ffvertex_prog.c build_texture_transform): object
// linear = DP4(obj pos, plane), eye linear = DP4(eye pos, eye plane) with
// eye pos = MV transform as for lighting (MUL + 3 MAD, unfused); DP4 evaluates
// ((w*pw + z*pz) + y*py) + x*px. Sphere map (build_sphere_texgen), per vertex:
// u = eye.xyz * rsq(dot3(eye, eye)); t = dot3(n, u); t = t + t; r = (-t)*n + u;
// m = r + (0,0,1); k = rsq(dot3(m, m)) * 0.5; s,t = r * k + 0.5 (all unfused,
// dot3 = (z*z' + y*y') + x*x', rsq = 1/sqrt; n = the transformed normal).
// Coordinates without texgen are copied. The texture matrix is applied
// only when its type is not MATRIX_IDENTITY (texstate.c _TexMatEnabled):
// out = ((s*M0 + t*M1) + r*M2) + q*M3 by columns (MUL + 3 MAD, unfused).
// Texture coordinates are interpolated perspective-correct like colours.

namespace tex {

using ::fgl::tex::LevelView;
using ::fgl::tex::MipFilter;
using ::fgl::tex::SamplerView;
using ::fgl::tex::Wrap;

inline float texMulAdd(float a, float b, float c) {
#if FGL_SHADE_HW_FMA
  return __builtin_fmaf(a, b, c);
#else
  return a * b + c;
#endif
}

// x86 conversions: a value that does not fit (or NaN) becomes INT32_MIN, the
// "integer indefinite" cvtps2dq / cvttps2dq return.
inline int32_t cvtIntegral(float f) {
  if (!(f >= -2147483648.0f && f < 2147483648.0f)) return INT32_MIN;
  return static_cast<int32_t>(f);
}
inline int32_t ifloorX(float x) { return cvtIntegral(std::floor(x)); }
inline int32_t itruncX(float x) { return cvtIntegral(std::trunc(x)); }
inline int32_t iroundX(float x) { return cvtIntegral(__builtin_nearbyintf(x)); }  // cvtps2dq, round-to-even
inline int32_t wrapAdd(int32_t a, int32_t b) {
  return static_cast<int32_t>(static_cast<uint32_t>(a) + static_cast<uint32_t>(b));
}
// SSE maxps / minps: the second operand when either is NaN.
inline float maxSse(float a, float b) { return a > b ? a : b; }
inline float minSse(float a, float b) { return a < b ? a : b; }
inline float fractOf(float x) { return x - std::floor(x); }
// clamp_fract (lp_bld_arit.c): below 1.0.
inline float fractSafe(float x) { return minSse(fractOf(x), 0.99999994f); }

// The exponent field minus (127 - bias) (lp_build_extract_exponent).
inline int32_t exponentOf(float x, int bias) {
  uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return static_cast<int32_t>((bits >> 23) & 255u) - (127 - bias);
}
// lp_build_fast_log2: (exponent - 1) + mantissa in [1,2): a piecewise-linear log2.
inline float fastLog2(float x) {
  uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const uint32_t mant = (bits & 0x007fffffu) | 0x3f800000u;
  float m;
  std::memcpy(&m, &mant, sizeof m);
  return static_cast<float>(exponentOf(x, -1)) + m;
}

// The LOD of one quad and the levels it selects.
struct QuadLod {
  bool minified = false;  // lod_positive
  int level0 = 0, level1 = 0;
  float fpart = 0.0f;  // weight of level1 (linear mip filter)
};

// lp_build_rho + lp_build_lod_selector (lp_bld_sample.c), default GALLIVM_PERF
// (no brilinear, no rho approximation for 2D, per-quad LOD).
inline QuadLod quadLod(const SamplerView& v, const float s[4], const float t[4]) {
  QuadLod q;
  q.level0 = q.level1 = v.firstLevel;
  if (!v.needLod) return q;
  const LevelView& base = v.levels[static_cast<size_t>(v.firstLevel)];
  float rho;
  const bool squared = v.dims > 1;
  if (squared) {
    // max over x/y of (ds*w)^2 + (dt*h)^2, from pixels TR-TL and BL-TL.
    float dsdx = (s[1] - s[0]) * base.widthF, dsdy = (s[2] - s[0]) * base.widthF;
    float dtdx = (t[1] - t[0]) * base.heightF, dtdy = (t[2] - t[0]) * base.heightF;
    const float rx = dsdx * dsdx + dtdx * dtdx;
    const float ry = dsdy * dsdy + dtdy * dtdy;
    rho = maxSse(rx, ry);
  } else {
    rho = maxSse(std::fabs(s[1] - s[0]), std::fabs(s[0] - s[2])) * base.widthF;
  }
  int lodInt = 0;
  if (v.lodShortcut && v.mip != MipFilter::Linear) {
    // rho^2: floor((e + 1) / 2) of the exponent; rho: exponent of rho * sqrt(2).
    lodInt = squared ? (exponentOf(rho, 1) >> 1) : exponentOf(rho * 1.41421354f, 0);
    q.minified = rho > 1.0f;
  } else {
    float lod;
    if (v.minMaxLodEqual) {
      lod = v.minLod;
    } else {
      if (!squared) rho = rho * rho;
      lod = fastLog2(rho) * 0.5f;
      if (v.lodBiasNonZero) lod = lod + v.lodBias;
      if (v.applyMaxLod) lod = minSse(lod, v.maxLod);
      if (v.applyMinLod) lod = maxSse(lod, v.minLod);
    }
    q.minified = lod > 0.0f;
    if (v.mip == MipFilter::Linear) {
      const float fl = std::floor(lod);
      lodInt = cvtIntegral(fl);
      q.fpart = lod - fl;
    } else {
      lodInt = iroundX(lod);
    }
  }
  const int first = v.firstLevel, last = v.lastLevel;
  const int level = static_cast<int>(std::clamp<int64_t>(static_cast<int64_t>(lodInt) + first, INT32_MIN, INT32_MAX));
  if (v.mip == MipFilter::Nearest) {
    q.level0 = q.level1 = std::clamp(level, first, last);
  } else if (v.mip == MipFilter::Linear) {
    // lp_build_linear_mip_levels: both ends clamp and zero the weight.
    q.level0 = level;
    q.level1 = level + 1;
    if (q.level0 < first) {
      q.level0 = q.level1 = first;
      q.fpart = 0.0f;
    }
    if (q.level0 >= last) {
      q.level0 = q.level1 = last;
      q.fpart = 0.0f;
    }
  }
  return q;
}

// ---- the 8-bit fixed-point path (lp_bld_sample_aos.c) ----

// lp_build_lerp_simple for 8-bit unorm in 16-bit lanes: pmulhrsw(w, d << 7),
// i.e. v0 + round-half-up(w * d / 256), then an 8-bit add.
inline int lerp8(int w, int v0, int v1) {
  const int d = v1 - v0;
  const int r = (((w * (d * 128)) >> 14) + 1) >> 1;
  return (v0 + (r & 0xff)) & 0xff;
}

inline int wrapNearestAos(float coord, float sizeF, int size, bool pot, Wrap wrap) {
  if (wrap == Wrap::Repeat) {
    if (pot) return ifloorX(coord * sizeF) & (size - 1);
    return itruncX(fractSafe(coord) * sizeF);
  }
  return std::clamp(ifloorX(coord * sizeF), 0, size - 1);  // CLAMP_TO_EDGE
}

// Texel indices and 8-bit weight of one axis (lp_build_sample_wrap_linear_int).
inline void wrapLinearAos(float coord, float sizeF, float sizeFixedF, int size, bool pot, Wrap wrap, int& i0, int& i1,
                          int& weight) {
  const int32_t fixed = wrapAdd(iroundX(coord * sizeFixedF), -128);
  weight = fixed & 255;
  int32_t c0 = fixed >> 8;
  if (wrap == Wrap::Repeat) {
    if (!pot) {
      // lp_build_coord_repeat_npot_linear_int: recomputed from fract(coord).
      const int32_t f = wrapAdd(iroundX((fractOf(coord) * sizeF) * 256.0f), -128);
      weight = f & 255;
      c0 = f >> 8;
      if (c0 < 0) c0 = size - 1;
      c0 = std::min(c0, size - 1);
    } else {
      c0 &= size - 1;
    }
    i0 = c0;
    i1 = (c0 != size - 1) ? c0 + 1 : 0;
    return;
  }
  const bool lower = c0 >= 0, upper = c0 < size - 1;  // CLAMP_TO_EDGE
  c0 = lower ? c0 : 0;
  c0 = upper ? c0 : size - 1;
  i0 = c0;
  i1 = (lower && upper) ? c0 + 1 : c0;
}

inline void sampleLevelAos(const SamplerView& v, const LevelView& lv, bool linear, float s, float t, int out[4]) {
  if (!linear) {
    const int x = wrapNearestAos(s, lv.widthF, lv.width, v.potWidth, v.wrapS);
    const int y = v.dims > 1 ? wrapNearestAos(t, lv.heightF, lv.height, v.potHeight, v.wrapT) : 0;
    const size_t index = static_cast<size_t>(y) * static_cast<size_t>(lv.width) + static_cast<size_t>(x);
    const uint8_t* p = lv.texels + 4 * index;
    for (int c = 0; c < 4; ++c) out[c] = p[c];
    return;
  }
  int x0, x1, ws, y0 = 0, y1 = 0, wt = 0;
  wrapLinearAos(s, lv.widthF, lv.widthFixedF, lv.width, v.potWidth, v.wrapS, x0, x1, ws);
  if (v.dims > 1) wrapLinearAos(t, lv.heightF, lv.heightFixedF, lv.height, v.potHeight, v.wrapT, y0, y1, wt);
  const auto at = [&](int x, int y) {
    return lv.texels + 4 * (static_cast<size_t>(y) * static_cast<size_t>(lv.width) + static_cast<size_t>(x));
  };
  const uint8_t *p00 = at(x0, y0), *p01 = at(x1, y0);
  for (int c = 0; c < 4; ++c) {
    const int row0 = lerp8(ws, p00[c], p01[c]);
    if (v.dims > 1) {
      const uint8_t *p10 = at(x0, y1), *p11 = at(x1, y1);
      out[c] = lerp8(wt, row0, lerp8(ws, p10[c], p11[c]));
    } else {
      out[c] = row0;
    }
  }
}

// ---- the float path (lp_bld_sample_soa.c) ----

inline void fetchFloat(const SamplerView& v, const LevelView& lv, int x, int y, float out[4]) {
  const bool outS = v.borderS && (x < 0 || x >= lv.width);
  const bool outT = v.borderT && (y < 0 || y >= lv.height);
  if (outS || outT) {
    for (int c = 0; c < 4; ++c) out[c] = v.border[static_cast<size_t>(c)];
    return;
  }
  // (In range for every wrap mode except for NaN coordinates, where llvmpipe
  // reads an undefined address; stay inside the image.)
  x = std::clamp(x, 0, lv.width - 1);
  y = std::clamp(y, 0, lv.height - 1);
  const size_t index = 4 * (static_cast<size_t>(y) * static_cast<size_t>(lv.width) + static_cast<size_t>(x));
  for (int c = 0; c < 4; ++c) {
    // lp_build_unsigned_norm_to_float: (float)u * (float)(1.0 / (2^bits - 1)).
    out[c] = lv.raw ? static_cast<float>(lv.raw[index + static_cast<size_t>(c)]) * v.rawScale[static_cast<size_t>(c)]
                    : static_cast<float>(lv.texels[index + static_cast<size_t>(c)]) * static_cast<float>(1.0 / 255.0);
  }
}

// lp_build_coord_mirror(coord, posOnly): h = coord*0.5; |2*(h - round_even(h))|,
// NaN -> 0.
inline float mirrorCoord(float coord) {
  const float half = coord * 0.5f;
  const float fr = half - __builtin_nearbyintf(half);
  const float m = std::fabs(fr + fr);
  return std::isnan(m) ? 0.0f : m;
}

inline int wrapNearestFloat(float coord, float sizeF, int size, bool pot, Wrap wrap) {
  switch (wrap) {
    case Wrap::Repeat:
      if (pot) return ifloorX(coord * sizeF) & (size - 1);
      return itruncX(fractSafe(coord) * sizeF);
    case Wrap::Clamp:
    case Wrap::ClampToEdge: return std::clamp(itruncX(coord * sizeF), 0, size - 1);
    case Wrap::ClampToBorder: return ifloorX(coord * sizeF);
    case Wrap::MirroredRepeat: return std::min(itruncX(mirrorCoord(coord) * sizeF), size - 1);
  }
  return 0;
}

// lp_build_sample_wrap_linear: texel indices and float weight of one axis.
inline void wrapLinearFloat(float coord, float sizeF, int size, bool pot, Wrap wrap, int& i0, int& i1, float& w) {
  float c = coord;
  switch (wrap) {
    case Wrap::Repeat:
      if (pot) {
        c = c * sizeF - 0.5f;
        const float fl = std::floor(c);
        w = c - fl;
        i0 = cvtIntegral(fl) & (size - 1);
        i1 = wrapAdd(cvtIntegral(fl), 1) & (size - 1);
      } else {
        c = fractOf(c) * sizeF - 0.5f;
        const float fl = std::floor(c);
        w = c - fl;
        i0 = (c < 0.0f) ? size - 1 : cvtIntegral(fl);
        i1 = (i0 != size - 1) ? i0 + 1 : 0;
      }
      return;
    case Wrap::Clamp:
      c = minSse(maxSse(c * sizeF, 0.0f), sizeF) - 0.5f;
      break;
    case Wrap::ClampToEdge:
      c = c * sizeF;
      c = std::isnan(c) ? sizeF : minSse(c, sizeF);
      c = maxSse(c - 0.5f, 0.0f);
      break;
    case Wrap::ClampToBorder:
      c = c * sizeF - 0.5f;
      break;
    case Wrap::MirroredRepeat:
      c = mirrorCoord(c) * sizeF - 0.5f;
      break;
  }
  const float fl = std::floor(c);
  w = c - fl;
  i0 = cvtIntegral(fl);
  i1 = wrapAdd(i0, 1);
  if (wrap == Wrap::ClampToEdge) i1 = std::min(i1, size - 1);
  if (wrap == Wrap::MirroredRepeat) {
    i0 = std::max(i0, 0);
    i1 = std::min(i1, size - 1);
  }
}

inline float lerpF(float w, float v0, float v1) { return texMulAdd(w, v1 - v0, v0); }

// `whack`: llvmpipe's linear filter standing in for nearest (linear_mask off in
// lp_build_sample_image_linear): the heavier texel (weight > 0.5) gets weight 1.
inline void sampleLevelFloat(const SamplerView& v, const LevelView& lv, bool linear, bool whack, float s, float t,
                             float out[4]) {
  if (!linear) {
    const int x = wrapNearestFloat(s, lv.widthF, lv.width, v.potWidth, v.wrapS);
    const int y = v.dims > 1 ? wrapNearestFloat(t, lv.heightF, lv.height, v.potHeight, v.wrapT) : 0;
    fetchFloat(v, lv, x, y, out);
    return;
  }
  int x0, x1, y0 = 0, y1 = 0;
  float ws, wt = 0.0f;
  wrapLinearFloat(s, lv.widthF, lv.width, v.potWidth, v.wrapS, x0, x1, ws);
  if (v.dims > 1) wrapLinearFloat(t, lv.heightF, lv.height, v.potHeight, v.wrapT, y0, y1, wt);
  if (whack) {
    ws = ws > 0.5f ? 1.0f : 0.0f;
    wt = wt > 0.5f ? 1.0f : 0.0f;
  }
  float c00[4], c01[4];
  fetchFloat(v, lv, x0, y0, c00);
  fetchFloat(v, lv, x1, y0, c01);
  if (v.dims == 1) {
    for (int c = 0; c < 4; ++c) out[c] = lerpF(ws, c00[c], c01[c]);
    return;
  }
  float c10[4], c11[4];
  fetchFloat(v, lv, x0, y1, c10);
  fetchFloat(v, lv, x1, y1, c11);
  for (int c = 0; c < 4; ++c) out[c] = lerpF(wt, lerpF(ws, c00[c], c01[c]), lerpF(ws, c10[c], c11[c]));
}

// How a quad is filtered: its own min/mag choice, or (float path, min != mag)
// the linear code with weights forced to 0/1 because the other quad of the
// same 8-wide shader invocation needed the linear filter.
enum class QuadMode { Own, WhackedLinear };

inline void sampleQuadWithLod(const SamplerView& v, const float s[4], const float t[4], const QuadLod& lod,
                              QuadMode mode, float rgba[4][4]) {
  // llvmpipe picks min or mag per quad (lp_build_sample_aos / _general).
  bool linear = lod.minified ? v.minLinear : v.magLinear;
  MipFilter mip = lod.minified ? v.mip : MipFilter::None;
  if (!v.needLod) {
    linear = v.minLinear;
    mip = v.mip;
  }
  bool whack = false;
  if (mode == QuadMode::WhackedLinear) {
    // lp_build_sample_mipmap_both: every pixel runs the linear code with the
    // sampler's mip filter (a magnified quad has a zero mip weight there).
    whack = !linear;
    linear = true;
    mip = v.mip;
  }
  const LevelView& l0 = v.levels[static_cast<size_t>(lod.level0)];
  const LevelView& l1 = v.levels[static_cast<size_t>(lod.level1)];
  for (int i = 0; i < 4; ++i) {
    if (v.aos) {
      int c0[4];
      sampleLevelAos(v, l0, linear, s[i], t[i], c0);
      if (mip == MipFilter::Linear) {
        // lp_build_sample_mipmap: weight = (int)(fpart * 256), 8-bit lerp.
        const int w = static_cast<int>(lod.fpart * 256.0f);
        if (w > 0) {
          int c1[4];
          sampleLevelAos(v, l1, linear, s[i], t[i], c1);
          for (int c = 0; c < 4; ++c) c0[c] = lerp8(w, c0[c], c1[c]);
        }
      }
      for (int c = 0; c < 4; ++c) rgba[i][c] = static_cast<float>(c0[c]) * static_cast<float>(1.0 / 255.0);
    } else {
      sampleLevelFloat(v, l0, linear, whack, s[i], t[i], rgba[i]);
      if (mip == MipFilter::Linear && lod.fpart > 0.0f) {
        float c1[4];
        sampleLevelFloat(v, l1, linear, whack, s[i], t[i], c1);
        for (int c = 0; c < 4; ++c) rgba[i][c] = lerpF(lod.fpart, rgba[i][c], c1[c]);
      }
    }
  }
}

inline void projectQuad(const float strq[4][4], float s[4], float t[4]) {
  for (int i = 0; i < 4; ++i) {
    const float inv = 1.0f / strq[i][3];
    s[i] = strq[i][0] * inv;
    t[i] = strq[i][1] * inv;
  }
}

// One 2x2 quad, pixels (x,y), (x+1,y), (x,y+1), (x+1,y+1) in gallium (y-down)
// order; strq as interpolated (before the projective division).
inline void sampleQuad(const SamplerView& v, const float strq[4][4], float rgba[4][4]) {
  if (!v.valid) {
    for (int i = 0; i < 4; ++i) {
      rgba[i][0] = rgba[i][1] = rgba[i][2] = 0.0f;
      rgba[i][3] = 1.0f;
    }
    return;
  }
  float s[4], t[4];
  projectQuad(strq, s, t);
  sampleQuadWithLod(v, s, t, quadLod(v, s, t), QuadMode::Own, rgba);
}

// Two quads that llvmpipe shades in one 8-wide invocation (AVX2 host). They
// differ from two sampleQuad calls only on the float path with min != mag
// filters: when one quad needs the linear filter, the other's nearest filter
// runs through the linear code with 0/1 weights (lp_build_sample_general).
inline void sampleQuadPair(const SamplerView& v, const float strq[2][4][4], float rgba[2][4][4]) {
  if (!v.valid || v.aos || v.minLinear == v.magLinear) {
    sampleQuad(v, strq[0], rgba[0]);
    sampleQuad(v, strq[1], rgba[1]);
    return;
  }
  float s[2][4], t[2][4];
  QuadLod lod[2];
  bool linear[2];
  for (int k = 0; k < 2; ++k) {
    projectQuad(strq[k], s[k], t[k]);
    lod[k] = quadLod(v, s[k], t[k]);
    linear[k] = lod[k].minified ? v.minLinear : v.magLinear;
  }
  const bool anyLinear = linear[0] || linear[1];
  for (int k = 0; k < 2; ++k)
    sampleQuadWithLod(v, s[k], t[k], lod[k], anyLinear ? QuadMode::WhackedLinear : QuadMode::Own, rgba[k]);
}

// ---- texture environment (texstate.c calculate_derived_texenv, emitted by
// ff_fragment_shader.cpp emit_combine; INTERPOLATE = a0*a2 + a1*(1 - a2), no
// flrp (llvmpipe lowers it), ADD saturated, MODULATE / INTERPOLATE not) ----

inline float satF(float x) { return (x > 0.0f) ? ((x < 1.0f) ? x : 1.0f) : 0.0f; }  // fsat, NaN -> 0

inline void applyTexEnv(const ::fgl::tex::TexEnvParams& env, const float cf[4], const float ct[4], float out[4]) {
  using ::fgl::tex::BaseFormat;
  const BaseFormat b = env.base;
  const bool hasColor = b != BaseFormat::Alpha;
  const bool hasAlpha = b == BaseFormat::Alpha || b == BaseFormat::LuminanceAlpha || b == BaseFormat::Intensity ||
                        b == BaseFormat::RGBA;
  for (int c = 0; c < 4; ++c) out[c] = cf[c];
  switch (env.mode) {
    case GL_REPLACE:
      if (hasColor)
        for (int c = 0; c < 3; ++c) out[c] = ct[c];
      if (hasAlpha) out[3] = ct[3];
      break;
    case GL_MODULATE:
      if (hasColor)
        for (int c = 0; c < 3; ++c) out[c] = ct[c] * cf[c];
      if (hasAlpha) out[3] = ct[3] * cf[3];
      break;
    case GL_DECAL:  // alpha from the fragment; A/L/LA/I keep the fragment colour (Mesa's choice)
      if (b == BaseFormat::RGB)
        for (int c = 0; c < 3; ++c) out[c] = ct[c];
      if (b == BaseFormat::RGBA)
        for (int c = 0; c < 3; ++c) out[c] = ct[c] * ct[3] + cf[c] * (1.0f - ct[3]);
      break;
    case GL_BLEND:
      if (hasColor)
        for (int c = 0; c < 3; ++c) out[c] = env.color[static_cast<size_t>(c)] * ct[c] + cf[c] * (1.0f - ct[c]);
      if (b == BaseFormat::Intensity)
        out[3] = env.color[3] * ct[3] + cf[3] * (1.0f - ct[3]);
      else if (hasAlpha)
        out[3] = ct[3] * cf[3];
      break;
    case GL_ADD:
      if (hasColor)
        for (int c = 0; c < 3; ++c) out[c] = satF(ct[c] + cf[c]);
      if (b == BaseFormat::Intensity)
        out[3] = satF(ct[3] + cf[3]);
      else if (hasAlpha)
        out[3] = ct[3] * cf[3];
      break;
    default: break;
  }
}

}  // namespace tex
