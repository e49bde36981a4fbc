#include <algorithm>

#include "fragment/fragment_state.hpp"

namespace fgl {
namespace {

// Blend factor for one channel (c = 0..3), in unorm8. kOne is special-cased the
// way the reference's code generator folds constant factors.
constexpr uint32_t kOne = 255;

uint32_t factor(GLenum f, int c, const uint8_t src[4], const uint8_t dst[4], const uint8_t constant[4]) {
  switch (f) {
    case GL_ZERO: return 0;
    case GL_ONE: return kOne;
    case GL_SRC_COLOR: return src[c];
    case GL_ONE_MINUS_SRC_COLOR: return 255u - src[c];
    case GL_DST_COLOR: return dst[c];
    case GL_ONE_MINUS_DST_COLOR: return 255u - dst[c];
    case GL_SRC_ALPHA: return src[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 255u - src[3];
    case GL_DST_ALPHA: return dst[3];
    case GL_ONE_MINUS_DST_ALPHA: return 255u - dst[3];
    case GL_SRC_ALPHA_SATURATE: return c == 3 ? kOne : std::min<uint32_t>(src[3], 255u - dst[3]);
    case GL_CONSTANT_COLOR: return constant[c];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 255u - constant[c];
    case GL_CONSTANT_ALPHA: return constant[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 255u - constant[3];
    default: return kOne;
  }
}

uint32_t scaled(uint32_t value, uint32_t f) {
  if (f == 0) return 0;
  if (f == kOne) return value;
  return mulUnorm8(value, f);
}

}  // namespace

// glLogicOp on the buffer's 8-bit values.
uint8_t logicOp(GLenum op, uint8_t s, uint8_t d) {
  switch (op) {
    case GL_CLEAR: return 0;
    case GL_AND: return s & d;
    case GL_AND_REVERSE: return s & static_cast<uint8_t>(~d);
    case GL_COPY: return s;
    case GL_AND_INVERTED: return static_cast<uint8_t>(~s) & d;
    case GL_NOOP: return d;
    case GL_XOR: return s ^ d;
    case GL_OR: return s | d;
    case GL_NOR: return static_cast<uint8_t>(~(s | d));
    case GL_EQUIV: return static_cast<uint8_t>(~(s ^ d));
    case GL_INVERT: return static_cast<uint8_t>(~d);
    case GL_OR_REVERSE: return s | static_cast<uint8_t>(~d);
    case GL_COPY_INVERTED: return static_cast<uint8_t>(~s);
    case GL_OR_INVERTED: return static_cast<uint8_t>(~s) | d;
    case GL_NAND: return static_cast<uint8_t>(~(s & d));
    default: return 0xff;  // GL_SET
  }
}

void blendPixel(const FragmentState& fs, const uint8_t src[4], uint8_t dst[4]) {
  if (fs.logicOpEnabled) {
    for (int c = 0; c < 4; ++c) dst[c] = logicOp(fs.logicOp, src[c], dst[c]);
    return;
  }
  uint8_t out[4];
  for (int c = 0; c < 4; ++c) {
    const uint32_t s = scaled(src[c], factor(fs.blendSrc, c, src, dst, fs.blendColor8));
    const uint32_t d = scaled(dst[c], factor(fs.blendDst, c, src, dst, fs.blendColor8));
    out[c] = static_cast<uint8_t>(std::min<uint32_t>(s + d, 255u));  // saturating add
  }
  for (int c = 0; c < 4; ++c) dst[c] = out[c];
}

}  // namespace fgl
