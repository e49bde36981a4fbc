// Texel storage in the reference's storage formats (see texture_image.hpp).
//
// The choice follows st_format.c (st_choose_format's format_map, first format
// llvmpipe supports) plus its "unsized internal format with a matching client
// format/type" rule, checked against OSMesa's GL_TEXTURE_*_SIZE answers for
// every internal format and format/type pair. The quantisation follows
// texstore_rgba -> _mesa_format_convert: array formats convert each channel
// directly (_mesa_float_to_unorm = round-half-even, _mesa_unorm_to_unorm);
// packed formats pack from float RGBA with util_iround (half away from zero)
// or from 8-bit RGBA with _mesa_unorm_to_unorm, through a temporary 8-bit image
// when neither side is wider than 8 bits.
#include "texture/texture_image.hpp"

#include <algorithm>
#include <cmath>

namespace fgl::tex {
namespace {

uint32_t maxOf(int bits) { return bits >= 32 ? 0xffffffffu : (1u << bits) - 1u; }

// _mesa_float_to_unorm: clamp, then round half to even (NaN -> 0).
uint32_t floatToUnorm(float x, int bits) {
  if (!(x > 0.0f)) return 0;
  if (x >= 1.0f) return maxOf(bits);
  if (bits > 24) return static_cast<uint32_t>(std::llrint(static_cast<double>(x) * maxOf(bits)));  // beyond float
  return static_cast<uint32_t>(std::lrint(x * static_cast<float>(maxOf(bits))));
}

// util_format's float pack: util_iround(CLAMP(x, 0, 1) * max), half away from zero in float.
uint32_t floatToUnormPacked(float x, int bits) {
  const float c = x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f;  // NaN -> 0
  return static_cast<uint32_t>(static_cast<int>(c * static_cast<float>(maxOf(bits)) + 0.5f));
}

// _mesa_unorm_to_unorm.
uint32_t unormToUnorm(uint32_t x, int src, int dst) {
  if (src == dst) return x;
  if (src < dst) {
    const uint64_t factor = maxOf(dst) / maxOf(src);
    uint64_t v = static_cast<uint64_t>(x) * factor;
    if (dst % src) v += x >> (src - dst % src);
    return static_cast<uint32_t>(v);
  }
  const uint64_t half = (1ull << (src - 1)) - 1;
  return static_cast<uint32_t>((static_cast<uint64_t>(x) * maxOf(dst) + half) / maxOf(src));
}

// Bits per component of an unsigned normalized client type (0 = not one).
std::array<int, 4> unsignedTypeBits(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return {8, 8, 8, 8};
    case GL_UNSIGNED_SHORT: return {16, 16, 16, 16};
    case GL_UNSIGNED_INT: return {32, 32, 32, 32};
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: return {3, 3, 2, 0};
    case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV: return {5, 6, 5, 0};
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: return {4, 4, 4, 4};
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV: return {5, 5, 5, 1};
    case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV: return {8, 8, 8, 8};
    case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV: return {10, 10, 10, 2};
    default: return {0, 0, 0, 0};
  }
}

bool packedType(GLenum type) {
  return type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT && type != GL_BYTE &&
         type != GL_SHORT && type != GL_INT && type != GL_FLOAT && type != GL_HALF_FLOAT;
}

StorageFormat fmt(BaseFormat base, uint8_t r, uint8_t g, uint8_t b, uint8_t a, bool packed = false) {
  return StorageFormat{base, {r, g, b, a}, packed};
}

}  // namespace

bool baseFormatOf(GLint internalFormat, BaseFormat& base) {
  switch (internalFormat) {
    case GL_ALPHA: case GL_ALPHA4: case GL_ALPHA8: case GL_ALPHA12: case GL_ALPHA16:
      base = BaseFormat::Alpha; return true;
    case 1: case GL_LUMINANCE: case GL_LUMINANCE4: case GL_LUMINANCE8: case GL_LUMINANCE12: case GL_LUMINANCE16:
      base = BaseFormat::Luminance; return true;
    case 2: case GL_LUMINANCE_ALPHA: case GL_LUMINANCE4_ALPHA4: case GL_LUMINANCE6_ALPHA2: case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4: case GL_LUMINANCE12_ALPHA12: case GL_LUMINANCE16_ALPHA16:
      base = BaseFormat::LuminanceAlpha; return true;
    case GL_INTENSITY: case GL_INTENSITY4: case GL_INTENSITY8: case GL_INTENSITY12: case GL_INTENSITY16:
      base = BaseFormat::Intensity; return true;
    case 3: case GL_RGB: case GL_R3_G3_B2: case GL_RGB4: case GL_RGB5: case GL_RGB8: case GL_RGB10: case GL_RGB12:
    case GL_RGB16:
      base = BaseFormat::RGB; return true;
    case 4: case GL_RGBA: case GL_RGBA2: case GL_RGBA4: case GL_RGB5_A1: case GL_RGBA8: case GL_RGB10_A2:
    case GL_RGBA12: case GL_RGBA16:
      base = BaseFormat::RGBA; return true;
    default: return false;
  }
}

StorageFormat chooseStorage(GLint internalFormat, GLenum format, GLenum type) {
  using B = BaseFormat;
  // Unsized formats whose client format/type has a matching storage format of
  // the same base format (st_choose_matching_format), as measured.
  const bool bgraOrRgba = format == GL_RGBA || format == GL_BGRA;
  switch (internalFormat) {
    case GL_RGBA:
      if (format == GL_RGBA && type == GL_UNSIGNED_SHORT) return fmt(B::RGBA, 16, 16, 16, 16);
      if ((bgraOrRgba || format == GL_ABGR_EXT) &&
          (type == GL_UNSIGNED_SHORT_4_4_4_4 || type == GL_UNSIGNED_SHORT_4_4_4_4_REV))
        return fmt(B::RGBA, 4, 4, 4, 4, true);
      if (type == GL_UNSIGNED_SHORT_5_5_5_1 || (bgraOrRgba && type == GL_UNSIGNED_SHORT_1_5_5_5_REV))
        return fmt(B::RGBA, 5, 5, 5, 1, true);
      if (type == GL_UNSIGNED_INT_2_10_10_10_REV || (bgraOrRgba && type == GL_UNSIGNED_INT_10_10_10_2))
        return fmt(B::RGBA, 10, 10, 10, 2, true);
      break;
    case GL_RGB:
      if (format == GL_RGB && (type == GL_UNSIGNED_BYTE_3_3_2 || type == GL_UNSIGNED_BYTE_2_3_3_REV))
        return fmt(B::RGB, 3, 3, 2, 8, true);
      if (format == GL_RGB && (type == GL_UNSIGNED_SHORT_5_6_5 || type == GL_UNSIGNED_SHORT_5_6_5_REV))
        return fmt(B::RGB, 5, 6, 5, 8, true);
      if (type == GL_UNSIGNED_SHORT_5_5_5_1) return fmt(B::RGB, 5, 5, 5, 8, true);
      if (type == GL_UNSIGNED_INT_2_10_10_10_REV) return fmt(B::RGB, 10, 10, 10, 10, true);
      break;
    case GL_ALPHA:
      if (format == GL_ALPHA && type == GL_UNSIGNED_SHORT) return fmt(B::Alpha, 16, 16, 16, 16);
      break;
    case GL_LUMINANCE:
      if (format == GL_LUMINANCE && type == GL_UNSIGNED_SHORT) return fmt(B::Luminance, 16, 16, 16, 16);
      break;
    case GL_LUMINANCE_ALPHA:
      if (format == GL_LUMINANCE_ALPHA && type == GL_UNSIGNED_SHORT) return fmt(B::LuminanceAlpha, 16, 16, 16, 16);
      break;
    default: break;
  }
  switch (internalFormat) {
    case GL_ALPHA12: case GL_ALPHA16: return fmt(B::Alpha, 16, 16, 16, 16);
    case GL_LUMINANCE12: case GL_LUMINANCE16: return fmt(B::Luminance, 16, 16, 16, 16);
    case GL_LUMINANCE4_ALPHA4: return fmt(B::LuminanceAlpha, 4, 4, 4, 4, true);
    case GL_LUMINANCE12_ALPHA4: case GL_LUMINANCE12_ALPHA12: case GL_LUMINANCE16_ALPHA16:
      return fmt(B::LuminanceAlpha, 16, 16, 16, 16);
    case GL_INTENSITY12: case GL_INTENSITY16: return fmt(B::Intensity, 16, 16, 16, 16);
    case GL_R3_G3_B2: return fmt(B::RGB, 3, 3, 2, 8, true);
    case GL_RGB4: return fmt(B::RGB, 4, 4, 4, 8, true);
    case GL_RGB5: return fmt(B::RGB, 5, 5, 5, 8, true);
    case GL_RGB10: return fmt(B::RGB, 10, 10, 10, 10, true);
    case GL_RGB12: case GL_RGB16: return fmt(B::RGB, 16, 16, 16, 16);
    case GL_RGBA2: case GL_RGBA4: return fmt(B::RGBA, 4, 4, 4, 4, true);
    case GL_RGB5_A1: return fmt(B::RGBA, 5, 5, 5, 1, true);
    case GL_RGB10_A2: return fmt(B::RGBA, 10, 10, 10, 2, true);
    case GL_RGBA12: case GL_RGBA16: return fmt(B::RGBA, 16, 16, 16, 16);
    default: break;
  }
  BaseFormat base = B::RGBA;
  baseFormatOf(internalFormat, base);
  return fmt(base, 8, 8, 8, 8);
}

void describeImage(Image& img, GLint internalFormat, const StorageFormat& s) {
  img.internalFormat = internalFormat;
  img.base = s.base;
  img.redBits = img.greenBits = img.blueBits = img.alphaBits = img.luminanceBits = img.intensityBits = 0;
  const auto& b = s.bits;
  switch (s.base) {
    case BaseFormat::Alpha: img.alphaBits = b[3]; img.storageBits = {b[3], b[3], b[3], b[3]}; break;
    case BaseFormat::Luminance: img.luminanceBits = b[0]; img.storageBits = {b[0], b[0], b[0], b[0]}; break;
    case BaseFormat::Intensity: img.intensityBits = b[0]; img.storageBits = {b[0], b[0], b[0], b[0]}; break;
    case BaseFormat::LuminanceAlpha:
      img.luminanceBits = b[0];
      img.alphaBits = b[3];
      img.storageBits = {b[0], b[0], b[0], b[3]};
      break;
    case BaseFormat::RGB:
      img.redBits = b[0]; img.greenBits = b[1]; img.blueBits = b[2];
      img.storageBits = {b[0], b[1], b[2], b[0]};
      break;
    case BaseFormat::RGBA:
      img.redBits = b[0]; img.greenBits = b[1]; img.blueBits = b[2]; img.alphaBits = b[3];
      img.storageBits = b;
      break;
  }
  img.packedStorage = s.packed;
}

void allocateTexels(Image& img, int w, int h) {
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h) * 4;
  img.width = w;
  img.height = h;
  img.texels.assign(n, 0);
  img.raw.assign(n, 0);
  // Undefined contents: the reference's freshly allocated resource reads as zero
  // in every stored channel; the constant channels still read as their constant.
  if (img.base != BaseFormat::Luminance && img.base != BaseFormat::RGB) return;
  for (size_t i = 0; i < n; i += 4) {
    img.raw[i + 3] = static_cast<uint16_t>(maxOf(img.storageBits[3]));
    img.texels[i + 3] = 255;
  }
}

void storeTexels(Image& img, int x0, int y0, int w, int h, const float* rgba, const TexelSource& src) {
  const bool packedDst = img.packedStorage;
  const std::array<int, 4> srcBits = unsignedTypeBits(src.type);
  // The reference's source classes: float RGBA (client GL_RGBA/GL_FLOAT, or
  // after the transfer operations), 8-bit RGBA (client GL_RGBA/GL_UNSIGNED_BYTE,
  // colour indices), unsigned normalized integers of srcBits, anything else float.
  const bool colorIndex = src.format == GL_COLOR_INDEX;
  const bool floatRGBA = src.transferApplied || (src.format == GL_RGBA && src.type == GL_FLOAT);
  const bool ubyteRGBA = !floatRGBA && (colorIndex || (src.format == GL_RGBA && src.type == GL_UNSIGNED_BYTE));
  const bool unsignedSrc = !floatRGBA && (colorIndex || srcBits[0] > 0);
  const bool packedSrc = !floatRGBA && !colorIndex && packedType(src.type);
  // Signed client integers convert as integers (the pixel library gave c / (2^(n-1) - 1)).
  const int signedBits = floatRGBA ? 0 : src.type == GL_BYTE ? 8 : src.type == GL_SHORT ? 16 : src.type == GL_INT ? 32 : 0;
  int dstMax = 0;
  for (int c = 0; c < 4; ++c) dstMax = std::max(dstMax, static_cast<int>(img.storageBits[static_cast<size_t>(c)]));

  // One channel of the client pixel as the integer the reference's path holds.
  auto sourceInteger = [&](float f, int c) -> uint32_t {
    const int bits = colorIndex ? 8 : srcBits[static_cast<size_t>(c)];
    return floatToUnorm(f, bits > 0 ? bits : 8);
  };
  auto quantise = [&](float f, int c, int bits) -> uint32_t {
    // A channel the client type lacks (alpha of 5_6_5) is a constant: any width holds it.
    const int sb = colorIndex || srcBits[static_cast<size_t>(c)] == 0 ? 8 : srcBits[static_cast<size_t>(c)];
    // The temporary image is float when the storage is wider than 8 bits,
    // else 8-bit (_mesa_format_convert decides on the destination's bits alone).
    if (!packedDst) {
      if (signedBits > 0) {  // _mesa_snorm_to_unorm: negative -> 0, else the magnitude bits widened
        const double m = static_cast<double>(maxOf(signedBits - 1));
        const int64_t v = std::llrint(static_cast<double>(f) * m);
        return v <= 0 ? 0 : unormToUnorm(static_cast<uint32_t>(v), signedBits - 1, bits);
      }
      if (!unsignedSrc) return floatToUnorm(f, bits);
      if (!packedSrc) return unormToUnorm(sourceInteger(f, c), sb, bits);
      // Through float: the packed value times 1/max (_mesa_unorm_to_float), then rounded.
      if (dstMax > 8) return floatToUnorm(static_cast<float>(sourceInteger(f, c)) * (1.0f / static_cast<float>(maxOf(sb))), bits);
      return unormToUnorm(unormToUnorm(sourceInteger(f, c), sb, 8), 8, bits);
    }
    // llvmpipe's blit into B5G5R5A1 truncates the 8-bit colour (measured on
    // every 8-bit value); RGBA4 and the others round as the texstore path.
    if (src.colorBuffer && img.storageBits == std::array<uint8_t, 4>{5, 5, 5, 1})
      return sourceInteger(f, c) >> (8 - bits);
    if (floatRGBA) return floatToUnormPacked(f, bits);
    if (ubyteRGBA) return unormToUnorm(sourceInteger(f, c), 8, bits);
    if (dstMax > 8) return floatToUnormPacked(f, bits);
    const uint32_t u8 = unsignedSrc ? unormToUnorm(sourceInteger(f, c), sb, 8) : floatToUnorm(f, 8);
    return unormToUnorm(u8, 8, bits);
  };

  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float* p = rgba + 4 * (static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x));
      // Rebase to the base format: luminance and intensity take red.
      std::array<uint32_t, 4> v{};
      const auto& b = img.storageBits;
      switch (img.base) {
        case BaseFormat::Alpha: {
          const uint32_t a = quantise(p[3], 3, b[3]);
          v = {0, 0, 0, a};
          break;
        }
        case BaseFormat::Luminance: {
          const uint32_t l = quantise(p[0], 0, b[0]);
          v = {l, l, l, maxOf(b[3])};
          break;
        }
        case BaseFormat::Intensity: {
          const uint32_t i = quantise(p[0], 0, b[0]);
          v = {i, i, i, i};
          break;
        }
        case BaseFormat::LuminanceAlpha: {
          const uint32_t l = quantise(p[0], 0, b[0]);
          v = {l, l, l, quantise(p[3], 3, b[3])};
          break;
        }
        case BaseFormat::RGB:
          v = {quantise(p[0], 0, b[0]), quantise(p[1], 1, b[1]), quantise(p[2], 2, b[2]), maxOf(b[3])};
          break;
        case BaseFormat::RGBA:
          v = {quantise(p[0], 0, b[0]), quantise(p[1], 1, b[1]), quantise(p[2], 2, b[2]), quantise(p[3], 3, b[3])};
          break;
      }
      const size_t o =
          4 * (static_cast<size_t>(y0 + y) * static_cast<size_t>(img.width) + static_cast<size_t>(x0 + x));
      for (size_t c = 0; c < 4; ++c) {
        img.raw[o + c] = static_cast<uint16_t>(v[c]);
        img.texels[o + c] = static_cast<uint8_t>(unormToUnorm(v[c], b[c], 8));
      }
    }
  }
}

void readTexels(const Image& img, bool byteExact, std::vector<float>& rgba) {
  const size_t n = static_cast<size_t>(img.width) * static_cast<size_t>(img.height);
  rgba.assign(n * 4, 0.0f);
  for (size_t i = 0; i < n; ++i) {
    float v[4];
    for (size_t c = 0; c < 4; ++c) {
      const int bits = img.storageBits[c];
      v[c] = byteExact ? static_cast<float>(img.texels[4 * i + c]) / 255.0f
                       : static_cast<float>(img.raw[4 * i + c]) * (1.0f / static_cast<float>(maxOf(bits)));
    }
    float* o = &rgba[4 * i];
    switch (img.base) {
      case BaseFormat::Alpha: o[0] = o[1] = o[2] = 0.0f; o[3] = v[3]; break;
      case BaseFormat::Luminance: case BaseFormat::Intensity: o[0] = v[0]; o[1] = o[2] = 0.0f; o[3] = 1.0f; break;
      case BaseFormat::LuminanceAlpha: o[0] = v[0]; o[1] = o[2] = 0.0f; o[3] = v[3]; break;
      case BaseFormat::RGB: o[0] = v[0]; o[1] = v[1]; o[2] = v[2]; o[3] = 1.0f; break;
      case BaseFormat::RGBA: for (size_t c = 0; c < 4; ++c) o[c] = v[c]; break;
    }
  }
}

}  // namespace fgl::tex
