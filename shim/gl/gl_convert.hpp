// Integer-to-float conversions of GL entry points, in the reference's exact
// arithmetic (Mesa's macros.h conversions, GL 1.x signed mapping (2c+1)/(2^b-1)).
#pragma once

#include <GL/gl.h>

namespace fgl::shim {

inline float ubyteToFloat(GLubyte u) { return static_cast<float>(u) / 255.0f; }
inline float byteToFloat(GLbyte b) { return (2.0f * b + 1.0f) * (1.0f / 255.0f); }
inline float ushortToFloat(GLushort s) { return static_cast<float>(s) * (1.0f / 65535.0f); }
inline float shortToFloat(GLshort s) { return (2.0f * s + 1.0f) * (1.0f / 65535.0f); }
inline float uintToFloat(GLuint u) { return static_cast<float>(u * (1.0f / 4294967295.0)); }
inline float intToFloat(GLint i) { return static_cast<float>((2.0f * static_cast<float>(i) + 1.0f) * (1.0f / 4294967294.0)); }

}  // namespace fgl::shim
