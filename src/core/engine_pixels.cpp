// Framebuffer operations: glClear, glReadPixels, glPixelStore.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/engine.hpp"
#include "lighting/reference_math.hpp"

namespace fgl {
namespace {

// Bytes per component for a glReadPixels type (0: invalid).
int typeSize(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: return 0;
  }
}

int componentCount(GLenum format) {
  switch (format) {
    case GL_RGBA: case GL_BGRA: return 4;
    case GL_RGB: case GL_BGR: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE:
    case GL_DEPTH_COMPONENT: case GL_STENCIL_INDEX:
      return 1;
    default: return 0;
  }
}

// GL 1.2 packed pixel types: bits per component, most significant first
// (`reversed` types store the first component in the least significant bits).
struct PackedType {
  GLenum type;
  int bytes, components;
  int bits[4];
  bool reversed;
};
constexpr PackedType kPacked[] = {
    {GL_UNSIGNED_BYTE_3_3_2, 1, 3, {3, 3, 2, 0}, false},
    {GL_UNSIGNED_BYTE_2_3_3_REV, 1, 3, {3, 3, 2, 0}, true},
    {GL_UNSIGNED_SHORT_5_6_5, 2, 3, {5, 6, 5, 0}, false},
    {GL_UNSIGNED_SHORT_5_6_5_REV, 2, 3, {5, 6, 5, 0}, true},
    {GL_UNSIGNED_SHORT_4_4_4_4, 2, 4, {4, 4, 4, 4}, false},
    {GL_UNSIGNED_SHORT_4_4_4_4_REV, 2, 4, {4, 4, 4, 4}, true},
    {GL_UNSIGNED_SHORT_5_5_5_1, 2, 4, {5, 5, 5, 1}, false},
    {GL_UNSIGNED_SHORT_1_5_5_5_REV, 2, 4, {5, 5, 5, 1}, true},
    {GL_UNSIGNED_INT_8_8_8_8, 4, 4, {8, 8, 8, 8}, false},
    {GL_UNSIGNED_INT_8_8_8_8_REV, 4, 4, {8, 8, 8, 8}, true},
    {GL_UNSIGNED_INT_10_10_10_2, 4, 4, {10, 10, 10, 2}, false},
    {GL_UNSIGNED_INT_2_10_10_10_REV, 4, 4, {10, 10, 10, 2}, true},
};

const PackedType* packedType(GLenum type) {
  for (const PackedType& p : kPacked)
    if (p.type == type) return &p;
  return nullptr;
}

// Packs up to 4 unorm8 components into one packed value.
uint32_t packComponents(const PackedType& p, const uint8_t* c) {
  uint32_t out = 0;
  int shift = 0;
  for (int i = p.reversed ? 0 : p.components - 1; p.reversed ? i < p.components : i >= 0; i += p.reversed ? 1 : -1) {
    const uint32_t maxv = (1u << p.bits[i]) - 1u;
    const uint32_t v = static_cast<uint32_t>(std::nearbyint(c[i] / 255.0 * maxv));
    out |= v << shift;
    shift += p.bits[i];
  }
  return out;
}

// Stores one normalised component in `type` (the spec's table 2.9 conversions).
void storeNormalized(GLenum type, float f, uint8_t* dst) {
  f = std::clamp(f, type == GL_FLOAT ? -INFINITY : 0.0f, type == GL_FLOAT ? INFINITY : 1.0f);
  switch (type) {
    case GL_UNSIGNED_BYTE: *dst = static_cast<uint8_t>(std::nearbyint(f * 255.0f)); break;
    case GL_BYTE: { const int8_t v = static_cast<int8_t>(std::nearbyint(f * 127.0f)); std::memcpy(dst, &v, 1); break; }
    case GL_UNSIGNED_SHORT: { const uint16_t v = static_cast<uint16_t>(std::nearbyint(f * 65535.0f)); std::memcpy(dst, &v, 2); break; }
    case GL_SHORT: { const int16_t v = static_cast<int16_t>(std::nearbyint(f * 32767.0f)); std::memcpy(dst, &v, 2); break; }
    case GL_UNSIGNED_INT: { const uint32_t v = static_cast<uint32_t>(std::llround(double(f) * 4294967295.0)); std::memcpy(dst, &v, 4); break; }
    case GL_INT: { const int32_t v = static_cast<int32_t>(std::llround(double(f) * 2147483647.0)); std::memcpy(dst, &v, 4); break; }
    default: std::memcpy(dst, &f, 4); break;
  }
}

void swapBytes(uint8_t* p, int size) {
  if (size == 2) std::swap(p[0], p[1]);
  if (size == 4) {
    std::swap(p[0], p[3]);
    std::swap(p[1], p[2]);
  }
}

}  // namespace

void Engine::clear(GLbitfield mask) {
  FGL_COMPILED(clear(mask));
  if (rejectInsideBeginEnd()) return;
  if (mask & ~(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT)) {
    recordError(GL_INVALID_VALUE);
    return;
  }
  flushVertices();
  flushBitmapCache();
  if (!fb_.valid()) return;
  int x0 = 0, y0 = 0, x1 = fb_.width - 1, y1 = fb_.height - 1;  // GL rows
  if (st_.scissor.enabled) {
    x0 = std::max(x0, st_.scissor.x);
    y0 = std::max(y0, st_.scissor.y);
    // Clamped at -1 before narrowing: x = INT_MIN with width 0 must not wrap to INT_MAX.
    x1 = static_cast<int>(std::max<int64_t>(std::min<int64_t>(x1, int64_t(st_.scissor.x) + st_.scissor.width - 1), -1));
    y1 = static_cast<int>(std::max<int64_t>(std::min<int64_t>(y1, int64_t(st_.scissor.y) + st_.scissor.height - 1), -1));
  }
  if (x0 > x1 || y0 > y1) return;
  if (mask & GL_COLOR_BUFFER_BIT) {
    uint8_t c[4];
    for (int i = 0; i < 4; ++i) c[i] = refmath::floatToUnorm8(st_.color.clearColor[static_cast<size_t>(i)]);
    const auto& wm = st_.color.writeMask;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        uint8_t* p = fb_.colorAt(x, y);
        for (int i = 0; i < 4; ++i)
          if (wm[static_cast<size_t>(i)]) p[i] = c[i];
      }
  }
  const bool depth = (mask & GL_DEPTH_BUFFER_BIT) && fb_.hasDepth && st_.depth.writeMask;
  const bool stencil = (mask & GL_STENCIL_BUFFER_BIT) && fb_.hasStencil && (st_.stencil.writeMask & 0xffu);
  if (depth || stencil) {
    const uint32_t z = static_cast<uint32_t>(std::lrint(st_.depth.clearValue * 16777215.0));
    const uint32_t s = static_cast<uint32_t>(st_.stencil.clearValue & 0xff) << 24;
    const uint32_t smask = (st_.stencil.writeMask & 0xffu) << 24;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        uint32_t* p = fb_.depthAt(x, y);
        if (depth) *p = (*p & 0xff000000u) | z;
        if (stencil) *p = (*p & ~smask) | (s & smask);
      }
  }
}

void Engine::pixelStore(GLenum pname, GLint value) {
  if (rejectInsideBeginEnd()) return;
  PixelStoreModes* m = nullptr;
  GLenum base = pname;
  switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_PACK_LSB_FIRST: case GL_PACK_ROW_LENGTH: case GL_PACK_SKIP_ROWS:
    case GL_PACK_SKIP_PIXELS: case GL_PACK_ALIGNMENT:
      m = &st_.pack;
      break;
    case GL_UNPACK_SWAP_BYTES: case GL_UNPACK_LSB_FIRST: case GL_UNPACK_ROW_LENGTH: case GL_UNPACK_SKIP_ROWS:
    case GL_UNPACK_SKIP_PIXELS: case GL_UNPACK_ALIGNMENT:
      m = &st_.unpack;
      base = pname - (GL_UNPACK_SWAP_BYTES - GL_PACK_SWAP_BYTES);
      break;
    default:
      recordError(GL_INVALID_ENUM);
      return;
  }
  switch (base) {
    case GL_PACK_SWAP_BYTES: m->swapBytes = value != 0; return;
    case GL_PACK_LSB_FIRST: m->lsbFirst = value != 0; return;
    case GL_PACK_ALIGNMENT:
      if (value != 1 && value != 2 && value != 4 && value != 8) {
        recordError(GL_INVALID_VALUE);
        return;
      }
      m->alignment = value;
      return;
    default:
      if (value < 0) {
        recordError(GL_INVALID_VALUE);
        return;
      }
      if (base == GL_PACK_ROW_LENGTH) m->rowLength = value;
      if (base == GL_PACK_SKIP_ROWS) m->skipRows = value;
      if (base == GL_PACK_SKIP_PIXELS) m->skipPixels = value;
      return;
  }
}

void Engine::readPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, void* pixels) {
  if (rejectInsideBeginEnd()) return;
  flushVertices();
  flushBitmapCache();
  if (w < 0 || h < 0) {
    recordError(GL_INVALID_VALUE);
    return;
  }
  const int comps = componentCount(format);
  const PackedType* packed = packedType(type);
  const int size = packed ? packed->bytes : typeSize(type);
  if (format == GL_COLOR_INDEX) {  // a valid format, but this is an RGBA context
    recordError(GL_INVALID_OPERATION);
    return;
  }
  if (comps == 0 || size == 0) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  if (packed && packed->components != comps) {  // e.g. GL_RGBA with 5_6_5
    recordError(GL_INVALID_OPERATION);
    return;
  }
  if ((format == GL_DEPTH_COMPONENT && !fb_.hasDepth) || (format == GL_STENCIL_INDEX && !fb_.hasStencil)) {
    recordError(GL_INVALID_OPERATION);
    return;
  }
  flushVertices();
  if (!pixels || w == 0 || h == 0 || !fb_.valid()) return;
  const PixelStoreModes& pk = st_.pack;
  const int64_t rowPixels = pk.rowLength > 0 ? pk.rowLength : w;
  const int64_t pixelBytes = packed ? int64_t(size) : int64_t(comps) * size;
  int64_t rowBytes = rowPixels * pixelBytes;
  if (size < pk.alignment) rowBytes = (rowBytes + pk.alignment - 1) / pk.alignment * pk.alignment;
  uint8_t* base = static_cast<uint8_t*>(pixels) + pk.skipRows * rowBytes + pk.skipPixels * pixelBytes;

  for (int j = 0; j < h; ++j) {
    const int64_t gy = int64_t(y) + j;
    if (gy < 0 || gy >= fb_.height) continue;
    uint8_t* row = base + j * rowBytes;
    for (int i = 0; i < w; ++i) {
      const int64_t gx = int64_t(x) + i;
      if (gx < 0 || gx >= fb_.width) continue;
      uint8_t* dst = row + i * pixelBytes;
      const int px = static_cast<int>(gx), py = static_cast<int>(gy);
      if (format == GL_DEPTH_COMPONENT) {
        const uint32_t z = *fb_.depthAt(px, py) & 0x00ffffffu;
        switch (type) {
          case GL_UNSIGNED_INT: { const uint32_t v = (z << 8) | (z >> 16); std::memcpy(dst, &v, 4); break; }
          case GL_UNSIGNED_SHORT: { const uint16_t v = static_cast<uint16_t>(z >> 8); std::memcpy(dst, &v, 2); break; }
          case GL_FLOAT: { const float v = static_cast<float>(z * (1.0 / 16777215.0)); std::memcpy(dst, &v, 4); break; }
          default: storeNormalized(type, static_cast<float>(z * (1.0 / 16777215.0)), dst); break;
        }
      } else if (format == GL_STENCIL_INDEX) {
        const uint32_t s = *fb_.depthAt(px, py) >> 24;
        if (type == GL_FLOAT) {
          const float v = static_cast<float>(s);
          std::memcpy(dst, &v, 4);
        } else {
          std::memcpy(dst, &s, static_cast<size_t>(size));  // little-endian truncation
        }
      } else {
        const uint8_t* src = fb_.colorAt(px, py);
        uint8_t vals[4];
        int n = 0;
        switch (format) {
          case GL_RGBA: vals[0] = src[0]; vals[1] = src[1]; vals[2] = src[2]; vals[3] = src[3]; n = 4; break;
          case GL_RGB: vals[0] = src[0]; vals[1] = src[1]; vals[2] = src[2]; n = 3; break;
          case GL_BGRA: vals[0] = src[2]; vals[1] = src[1]; vals[2] = src[0]; vals[3] = src[3]; n = 4; break;
          case GL_BGR: vals[0] = src[2]; vals[1] = src[1]; vals[2] = src[0]; n = 3; break;
          case GL_RED: vals[0] = src[0]; n = 1; break;
          case GL_GREEN: vals[0] = src[1]; n = 1; break;
          case GL_BLUE: vals[0] = src[2]; n = 1; break;
          case GL_ALPHA: vals[0] = src[3]; n = 1; break;
          case GL_LUMINANCE: vals[0] = static_cast<uint8_t>(std::min(255, src[0] + src[1] + src[2])); n = 1; break;
          case GL_LUMINANCE_ALPHA:
            vals[0] = static_cast<uint8_t>(std::min(255, src[0] + src[1] + src[2]));
            vals[1] = src[3];
            n = 2;
            break;
          default: break;
        }
        if (packed) {
          const uint32_t v = packComponents(*packed, vals);
          if (size == 1) *dst = static_cast<uint8_t>(v);
          if (size == 2) { const uint16_t v16 = static_cast<uint16_t>(v); std::memcpy(dst, &v16, 2); }
          if (size == 4) std::memcpy(dst, &v, 4);
          if (pk.swapBytes && size > 1) swapBytes(dst, size);
          continue;
        }
        for (int c = 0; c < n; ++c) {
          uint8_t* d = dst + c * size;
          if (type == GL_UNSIGNED_BYTE)
            *d = vals[c];
          else
            storeNormalized(type, static_cast<float>(vals[c]) / 255.0f, d);
        }
      }
      if (pk.swapBytes && size > 1)
        for (int c = 0; c < comps; ++c) swapBytes(dst + c * size, size);
    }
  }
}

}  // namespace fgl
