// Float-to-integer conversions of the glGet*iv queries, as the reference
// performs them (Mesa's FLOAT_TO_INT and IROUND on x86-64).
#pragma once

#include <GL/gl.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace fgl::queryconv {

// Normalised values (colours, normals, depth range, matrices in glGetIntegerv):
// (GLint)(2147483647.0 * x), truncating; out of range or NaN gives INT_MIN.
inline GLint normalizedToInt(double x) {
  const double v = 2147483647.0 * x;
  if (!(v > -2147483649.0 && v < 2147483648.0)) return std::numeric_limits<GLint>::min();
  return static_cast<GLint>(v);
}

// Other floats: (GLint)lroundf(x) — half away from zero; lroundf's LONG_MIN for
// NaN or overflow truncates to 0, and other longs wrap to 32 bits.
inline GLint roundToInt(double x) {
  const float f = static_cast<float>(x);
  if (!(f > -9.2233715e18f && f < 9.2233715e18f)) return 0;
  const long r = std::lround(f);
  return static_cast<GLint>(static_cast<uint32_t>(static_cast<unsigned long>(r)));
}

// Plain truncation (glGetLightiv of positions and scalars).
inline GLint truncateToInt(double x) {
  if (!(x > -2147483649.0 && x < 2147483648.0)) return std::numeric_limits<GLint>::min();
  return static_cast<GLint>(x);
}

}  // namespace fgl::queryconv
