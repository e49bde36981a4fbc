// The lighting kernels, compiled twice (lighting_fma.cpp with -mfma,
// lighting_nofma.cpp for baseline x86-64) because llvmpipe's pow polynomials
// fuse exactly when the host has FMA. Include inside a namespace after
// defining FGL_REFMATH_HW_FMA and including lighting/reference_math.hpp.

using refmath::dot3s;
using refmath::maxNanOther;
using refmath::rsq;

// Kernel flags. A kernel instantiated with kRuntimeFlags reads them from the
// uniforms instead (the generic path); every other value is a specialisation
// whose dead branches the compiler removes.
enum KernelFlag : int {
  kDirectional = 1 << 0,
  kSpot = 1 << 1,
  kAttenuated = 1 << 2,
  kShininessZero = 1 << 3,
  kLocalViewer = 1 << 4,
  kTwoSide = 1 << 5,
  kSeparate = 1 << 6,
  kNoSpecular = 1 << 7,  // the light's specular products are zero: skip the half vector and pow
  kFlagCount = 1 << 8,
};
constexpr int kRuntimeFlags = -1;

// Skipping the specular term is exact only when its weight is finite: the LIT
// weight is always in [0, 1], but a spot/attenuation factor may be NaN/Inf and
// NaN * 0 must still reach the colour.
bool hasNoSpecular(const LightingUniforms& u, const LightUniforms& l) {
  if (l.spot || (l.attenuated && !l.directional)) return false;
  for (int face = 0; face < (u.twoSide ? 2 : 1); ++face) {
    if (u.colorMaterial[face] & kCmSpecular) return false;
    for (int c = 0; c < 3; ++c)
      if (l.productSpecular[face][c] != 0.0f) return false;
  }
  return true;
}

int flagsFor(const LightingUniforms& u, const LightUniforms& l) {
  int f = 0;
  if (l.directional) f |= kDirectional;
  if (l.spot) f |= kSpot;
  if (l.attenuated && !l.directional) f |= kAttenuated;  // directional lights are never distance-attenuated
  if (u.shininessZero) f |= kShininessZero;
  if (u.localViewer) f |= kLocalViewer;
  if (u.twoSide) f |= kTwoSide;
  if (u.separateSpecular) f |= kSeparate;
  if (hasNoSpecular(u, l)) f |= kNoSpecular;
  return f;
}

// pow as the active mode defines it: the reference's llvmpipe pow (0^y = 0), or
// the spec's (0^0 = 1).
inline float modePow(LightingMode mode, float x, float y) {
  if (mode == LightingMode::Spec) return (x == 0.0f && y == 0.0f) ? 1.0f : std::pow(x, y);
  return refmath::powLlvmpipe(x, y);
}

// The ARB LIT instruction's z: (0 >= nl) ? 0 : POW(max(nh, 0), clamp(e, -128, 128)).
inline float litSpecular(LightingMode mode, float nl, float nh, float exponent) {
  if (0.0f >= nl) return 0.0f;
  const float e = maxNanOther(refmath::minNanOther(exponent, 128.0f), -128.0f);
  return modePow(mode, maxNanOther(nh, 0.0f), e);
}

// Light product for one face and property: precomputed, or light colour times
// the vertex colour when colour material covers it.
inline void product(const float* light, const float* precomputed, bool fromColor, const float* color, float out[3]) {
  if (fromColor) {
    out[0] = light[0] * color[0];
    out[1] = light[1] * color[1];
    out[2] = light[2] * color[2];
  } else {
    out[0] = precomputed[0];
    out[1] = precomputed[1];
    out[2] = precomputed[2];
  }
}

// One face's contribution of one light: the accumulation order of the generated
// program (ambient, then diffuse, then specular; unfused mul + add each).
inline void accumulateFace(LightingMode mode, bool attenuated, bool shininessZero, bool noSpecular, float att,
                           float nl, float nh, float exponent, const float amb[3], const float diff[3],
                           const float spec[3], float* acc0, float* acc1) {
  float y, z;
  if (attenuated) {
    // LIT then scale all of it by att; the ambient weight is 1*att = att.
    y = maxNanOther(nl, 0.0f) * att;
    z = litSpecular(mode, nl, nh, exponent) * att;
    for (int c = 0; c < 3; ++c) acc0[c] = att * amb[c] + acc0[c];
  } else if (!shininessZero) {
    y = maxNanOther(nl, 0.0f);
    z = noSpecular ? 0.0f : litSpecular(mode, nl, nh, exponent);
    for (int c = 0; c < 3; ++c) acc0[c] = amb[c] + acc0[c];
  } else {
    // Degenerate LIT: specular weight 1 whenever the light faces the surface.
    y = maxNanOther(0.0f, nl);
    z = (0.0f < nl) ? 1.0f : 0.0f;
    for (int c = 0; c < 3; ++c) acc0[c] = amb[c] + acc0[c];
  }
  for (int c = 0; c < 3; ++c) acc0[c] = y * diff[c] + acc0[c];
  if (noSpecular) return;  // z * 0 + acc1 == acc1 for the finite z of an unweighted light
  for (int c = 0; c < 3; ++c) acc1[c] = z * spec[c] + acc1[c];
}

template <int Flags>
void lightKernel(const LightingUniforms& u, const LightUniforms& L, const LightingBatch& b) {
  const int flags = (Flags == kRuntimeFlags) ? flagsFor(u, L) : Flags;
  const bool directional = flags & kDirectional;
  const bool spot = flags & kSpot;
  const bool attenuated = flags & kAttenuated;
  const bool shininessZero = flags & kShininessZero;
  const bool localViewer = flags & kLocalViewer;
  const bool twoSide = flags & kTwoSide;
  const bool separate = flags & kSeparate;
  const bool noSpecular = flags & kNoSpecular;
  const LightingMode mode = u.mode;
  const bool anyColorMaterial = (u.colorMaterial[0] | u.colorMaterial[1]) != 0;

  for (int v = 0; v < b.count; ++v) {
    float vp[3];
    float d2 = 0, r = 0;
    if (directional) {
      vp[0] = L.positionNormalized[0];
      vp[1] = L.positionNormalized[1];
      vp[2] = L.positionNormalized[2];
    } else {
      const float* e = b.eye[v];
      float dir[3] = {L.position[0] + -e[0], L.position[1] + -e[1], L.position[2] + -e[2]};
      d2 = dot3s(dir, dir);
      r = rsq(d2);
      vp[0] = dir[0] * r;
      vp[1] = dir[1] * r;
      vp[2] = dir[2] * r;
    }

    // Spot and distance attenuation (calculate_light_attenuation's order).
    float att = 1.0f;
    if (spot) {
      const float sd = -dot3s(vp, L.spotDirection);
      if (mode == LightingMode::Spec) {
        // The spec's (P_pli V ⊙ s)^e: the dot is clamped at 0 first and the cone includes its boundary.
        const float clamped = maxNanOther(sd, 0.0f);
        att = (clamped >= L.cosCutoff) ? modePow(mode, clamped, L.spotExponent) : 0.0f;
      } else {
        const float inside = (L.cosCutoff < sd) ? 1.0f : 0.0f;
        att = inside * modePow(mode, std::fabs(sd), L.spotExponent);
      }
    }
    if (attenuated) {
      float den;
      if (mode == LightingMode::Spec) {
        const float d = std::sqrt(d2);
        den = L.kc + L.kl * d + L.kq * d2;  // spec: finite at d = 0
      } else {
        const float q = std::sqrt(d2);  // RCP(RSQ(d2)) is rewritten to sqrt by the reference's compiler
        den = (L.kq * d2 + L.kl * q) + L.kc * (r * q);
      }
      const float inv = 1.0f / den;
      att = spot ? inv * att : inv;
    }
    const bool weighted = spot || attenuated;

    float half[3] = {0, 0, 0};
    if (!shininessZero && !noSpecular) {
      if (localViewer) {
        const float* e = b.eye[v];
        const float eyeLen = rsq(dot3s(e, e));
        float h[3] = {vp[0] + -(e[0] * eyeLen), vp[1] + -(e[1] * eyeLen), vp[2] + -(e[2] * eyeLen)};
        const float hl = rsq(dot3s(h, h));
        half[0] = h[0] * hl;
        half[1] = h[1] * hl;
        half[2] = h[2] * hl;
      } else if (directional) {
        half[0] = L.halfVector[0];
        half[1] = L.halfVector[1];
        half[2] = L.halfVector[2];
      } else {
        float h[3] = {vp[0] + 0.0f, vp[1] + 0.0f, vp[2] + 1.0f};
        const float hl = rsq(dot3s(h, h));
        half[0] = h[0] * hl;
        half[1] = h[1] * hl;
        half[2] = h[2] * hl;
      }
    }

    const float* n = b.normal[v];
    const float nl = dot3s(n, vp);
    // With shininess zero the program writes nl to every component of its dot
    // register, so nh and the exponent both read nl (the reference's nl^nl quirk).
    const float nh = (shininessZero || noSpecular) ? nl : dot3s(n, half);
    float exponentFront = shininessZero ? nl : u.shininess[0];
    float exponentBack = shininessZero ? -nl : u.shininess[1];
    if (mode == LightingMode::Spec && shininessZero) exponentFront = exponentBack = 0.0f;

    const float* color = b.color ? b.color[v] : nullptr;
    for (int face = 0; face < (twoSide ? 2 : 1); ++face) {
      float amb[3], diff[3], spec[3];
      const uint8_t cm = anyColorMaterial ? u.colorMaterial[face] : 0;
      product(L.ambient, L.productAmbient[face], cm & kCmAmbient, color, amb);
      product(L.diffuse, L.productDiffuse[face], cm & kCmDiffuse, color, diff);
      product(L.specular, L.productSpecular[face], cm & kCmSpecular, color, spec);
      float* acc0 = face == 0 ? b.front0[v] : b.back0[v];
      float* acc1 = separate ? (face == 0 ? b.front1[v] : b.back1[v]) : acc0;
      const float faceNl = face == 0 ? nl : -nl;
      const float faceNh = face == 0 ? nh : -nh;
      accumulateFace(mode, weighted, shininessZero, noSpecular, att, faceNl, faceNh,
                     face == 0 ? exponentFront : exponentBack, amb, diff, spec, acc0, acc1);
    }
  }
}

using KernelFn = void (*)(const LightingUniforms&, const LightUniforms&, const LightingBatch&);

template <int... I>
constexpr std::array<KernelFn, sizeof...(I)> makeKernelTable(std::integer_sequence<int, I...>) {
  return {&lightKernel<I>...};
}
constexpr auto kKernels = makeKernelTable(std::make_integer_sequence<int, kFlagCount>{});


