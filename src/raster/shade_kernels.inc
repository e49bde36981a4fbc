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
  kShadeFlagCount = 1 << 6,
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

template <int Flags>
void shadeKernel(const RasterPrim& prim, const FragmentState& fs, Framebuffer& fb) {
  const int flags = (Flags == kRuntime) ? flagsFor(prim, fs) : Flags;
  const bool depthTest = flags & kDepthTest;
  const bool blend = flags & kBlend;
  const bool alphaTest = flags & kAlphaTest;
  const bool colorSum = flags & kColorSum;
  const bool perspective = flags & kPerspective;
  const bool stencilTest = flags & kStencil;

  const int x0 = std::max(prim.xmin, fs.xmin), x1 = std::min(prim.xmax, fs.xmax);
  const int y0 = std::max(prim.ymin, fs.ymin), y1 = std::min(prim.ymax, fs.ymax);
  if (x0 > x1 || y0 > y1) return;
  // Only the colour varyings reach the framebuffer in this engine so far.
  const int numColor = colorSum ? 8 : 4;
  const bool fogOn = fs.fog && prim.numVaryings > kFog;  // (bitmaps carry no fog coordinate)
  const uint32_t writeMask = fs.colorWriteMask;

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

      float var[8];
      float fogCoord = 0.0f;
      if (perspective) {
        const float w = evalPlane(prim.w, fx, fy);
        const float oow = 1.0f / w;
        for (int k = 0; k < numColor; ++k) {
          float a = evalPlane(prim.planes[static_cast<size_t>(k)], fx, fy);
          if (prim.perspectiveMask & (1u << k)) a = a * oow;
          var[k] = a;
        }
        if (fogOn) {
          fogCoord = evalPlane(prim.planes[kFog], fx, fy);
          if (prim.perspectiveMask & (1u << kFog)) fogCoord = fogCoord * oow;
        }
      } else {
        for (int k = 0; k < numColor; ++k) var[k] = evalPlane(prim.planes[static_cast<size_t>(k)], fx, fy);
        if (fogOn) fogCoord = evalPlane(prim.planes[kFog], fx, fy);
      }
      float color[4] = {var[0], var[1], var[2], var[3]};
      if (colorSum)
        for (int c = 0; c < 3; ++c) color[c] = color[c] + var[kColor1 + c];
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

      if (alphaTest) {
        // llvmpipe tests alpha in the colour buffer's precision: both sides as unorm8.
        const uint8_t a8 = toUnorm8(color[3]);
        if (!compareAlpha(fs.alphaFunc, float(a8), float(fs.alphaRef8))) continue;
      }

      if (stencilTest) {
        // Stencil in the high 8 bits of the packed depth/stencil word; the depth
        // test only runs for fragments that pass the stencil test.
        uint32_t* ds = depthRow + px;
        const uint32_t stored = *ds >> 24;
        const uint32_t ref = fs.stencilRef8;
        if (!compareDepth(fs.stencilFunc, ref & fs.stencilValueMask, stored & fs.stencilValueMask)) {
          writeStencil(fs, fs.stencilFailOp, stored, ds);
          continue;
        }
        bool depthPass = true;
        uint32_t z24 = 0;
        if (depthTest) {
          z24 = toZ24(evalPlane(prim.z, fx, fy) + prim.zOffset);
          depthPass = compareDepth(fs.depthFunc, z24, *ds & 0x00ffffffu);
        }
        writeStencil(fs, depthPass ? fs.stencilPassOp : fs.stencilDepthFailOp, stored, ds);
        if (!depthPass) continue;
        if (depthTest && fs.depthWrite) *ds = (*ds & 0xff000000u) | z24;
      } else if (depthTest) {
        const float z = evalPlane(prim.z, fx, fy) + prim.zOffset;
        const uint32_t z24 = toZ24(z);
        uint32_t* dz = depthRow + px;
        const uint32_t stored = *dz & 0x00ffffffu;
        if (!compareDepth(fs.depthFunc, z24, stored)) continue;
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
  }
}

using ShadeFn = void (*)(const RasterPrim&, const FragmentState&, Framebuffer&);

template <int... I>
constexpr std::array<ShadeFn, sizeof...(I)> makeTable(std::integer_sequence<int, I...>) {
  return {&shadeKernel<I>...};
}
constexpr auto kShadeKernels = makeTable(std::make_integer_sequence<int, kShadeFlagCount>{});

