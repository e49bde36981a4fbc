// Float primitives with the exact rounding and NaN behaviour of the reference
// (Mesa 22.3.6: the CPU-side C code built without FMA, and llvmpipe's JIT code
// for the generated fixed-function vertex program). Every helper documents the
// operation order it reproduces; see research/mesa-reference.md §3.1.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace fgl::refmath {

// Where llvmpipe emits llvm.fmuladd, its code fuses on FMA hosts and rounds the
// multiply and the add separately elsewhere. A translation unit compiled for a
// known variant defines FGL_REFMATH_HW_FMA to 1 (inline fused, built with
// -mfma) or 0 (separate); otherwise the host is asked at run time.
bool hostHasFma();

static inline float mulAdd(float a, float b, float c) {
#if defined(FGL_REFMATH_HW_FMA) && FGL_REFMATH_HW_FMA
  return __builtin_fmaf(a, b, c);
#elif defined(FGL_REFMATH_HW_FMA)
  return a * b + c;
#else
  return hostHasFma() ? std::fma(a, b, c) : a * b + c;
#endif
}

// Dot products as the scalarised vertex program evaluates them: components from
// last to first, each product and sum rounded separately.
static inline float dot3s(const float* a, const float* b) { return (a[2] * b[2] + a[1] * b[1]) + a[0] * b[0]; }
// Dot product in C source order (Mesa's CPU-side DOT3).
static inline float dot3c(const float* a, const float* b) { return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]; }

// RSQ: 1/sqrt of the absolute value, two correctly rounded operations.
static inline float rsq(float x) { return 1.0f / std::sqrt(std::fabs(x)); }

// Vertex-program MAX/MIN lowered by llvmpipe: a NaN operand yields the other one.
static inline float maxNanOther(float a, float b) {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return a > b ? a : b;
}
static inline float minNanOther(float a, float b) {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return a < b ? a : b;
}

// The draw module's vertex colour clamp max(min(x, 1), 0) with SSE operand order:
// minps returns its second operand when either is NaN, so NaN becomes 1.
static inline float clampVertexColor(float x) {
  float m = (x < 1.0f) ? x : 1.0f;  // NaN compares false -> 1
  return (m > 0.0f) ? m : 0.0f;
}

// llvmpipe's log2 (lp_build_log2_approx with edge cases): exponent + t*P(t^2),
// t = (m-1)/(m+1), degree-4 polynomial, final step fused.
static inline float log2Llvmpipe(float x) {
  // Edge cases as llvmpipe selects them: x < 0 -> NaN, x == 0 -> -inf, +inf -> +inf.
  // A NaN input matches none of them and goes through the polynomial on its bit
  // pattern (exponent field 255): a finite result, e.g. 128.58 for 0x7fc00000.
  if (x < 0.0f) return NAN;
  if (x == 0.0f) return -INFINITY;
  if (x == INFINITY) return INFINITY;
  const uint32_t bits = std::bit_cast<uint32_t>(x);
  const float exponent = static_cast<float>(static_cast<int32_t>((bits & 0x7f800000u) >> 23) - 127);
  const float mant = std::bit_cast<float>((bits & 0x007fffffu) | 0x3f800000u);
  const float t = (mant - 1.0f) / (mant + 1.0f);
  const float z = t * t;
  // Odd/even split Horner in z^2, highest coefficient first (lp_build_polynomial).
  constexpr float c0 = static_cast<float>(2.88539009343309178325);
  constexpr float c1 = static_cast<float>(0.961791550404184197881);
  constexpr float c2 = static_cast<float>(0.577440339438736392009);
  constexpr float c3 = static_cast<float>(0.403343858251329912514);
  constexpr float c4 = static_cast<float>(0.406718052498846252698);
  const float z2 = z * z;
  float even = c4;
  even = mulAdd(z2, even, c2);
  even = mulAdd(z2, even, c0);
  float odd = c3;
  odd = mulAdd(z2, odd, c1);
  const float poly = mulAdd(odd, z, even);
  return mulAdd(t, poly, exponent);
}

// llvmpipe's exp2 (lp_build_exp2): clamp to [-126.99999, 128], split into
// floor and fraction, 2^floor by exponent bits times a degree-5 polynomial.
static inline float exp2Llvmpipe(float x) {
  if (std::isnan(x)) return x;
  x = (x < 128.0f) ? x : 128.0f;
  x = (x > -126.99999f) ? x : -126.99999f;
  const float ipart = std::floor(x);
  const float fpart = x - ipart;
  const int32_t i = static_cast<int32_t>(ipart);
  const float expipart = std::bit_cast<float>(static_cast<uint32_t>(i + 127) << 23);
  constexpr float c0 = 1.0f;
  constexpr float c1 = static_cast<float>(0.693153073200168932794);
  constexpr float c2 = static_cast<float>(0.240153617044375388211);
  constexpr float c3 = static_cast<float>(0.0558263180532956664775);
  constexpr float c4 = static_cast<float>(0.00898934009049466391101);
  constexpr float c5 = static_cast<float>(0.00187757667519147912699);
  const float f2 = fpart * fpart;
  float even = c4;
  even = mulAdd(f2, even, c2);
  even = mulAdd(f2, even, c0);
  float odd = c5;
  odd = mulAdd(f2, odd, c3);
  odd = mulAdd(f2, odd, c1);
  const float poly = mulAdd(odd, fpart, even);
  return expipart * poly;
}

// POW as llvmpipe builds it: x == 0 gives 0 (so pow(0, 0) = 0), else exp2(log2(x)*y).
static inline float powLlvmpipe(float x, float y) {
  if (x == 0.0f) return 0.0f;
  return exp2Llvmpipe(log2Llvmpipe(x) * y);
}

// Float to unorm8 as llvmpipe converts fragment colours: round-half-even of
// min(1, c) * 255 (c already saturated to [0, 1]; NaN saturates to 0).
static inline uint8_t floatToUnorm8(float c) {
  c = (c > 0.0f) ? c : 0.0f;  // fsat: NaN -> 0
  c = (c < 1.0f) ? c : 1.0f;
  return static_cast<uint8_t>(std::nearbyint(c * 255.0f));
}

}  // namespace fgl::refmath
