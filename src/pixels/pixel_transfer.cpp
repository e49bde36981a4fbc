#include "pixels/pixel_transfer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "state/gl_state.hpp"

namespace fgl::pix {
namespace {

// GL 1.2 packed types: field widths from the most significant bits down; a
// `reversed` type stores the first component in the least significant bits.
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

// Where each component of a client pixel goes: 0..3 = R, G, B, A; 4 = luminance
// (R = G = B); 5 = an index, depth or stencil value.
struct FormatLayout {
  int count;
  int dest[4];
};

bool formatLayout(GLenum format, FormatLayout& out) {
  switch (format) {
    case GL_RGBA: out = {4, {0, 1, 2, 3}}; return true;
    case GL_BGRA: out = {4, {2, 1, 0, 3}}; return true;
    case GL_ABGR_EXT: out = {4, {3, 2, 1, 0}}; return true;
    case GL_RGB: out = {3, {0, 1, 2, 0}}; return true;
    case GL_BGR: out = {3, {2, 1, 0, 0}}; return true;
    case GL_RED: out = {1, {0}}; return true;
    case GL_GREEN: out = {1, {1}}; return true;
    case GL_BLUE: out = {1, {2}}; return true;
    case GL_ALPHA: out = {1, {3}}; return true;
    case GL_LUMINANCE: out = {1, {4}}; return true;
    case GL_LUMINANCE_ALPHA: out = {2, {4, 3}}; return true;
    case GL_COLOR_INDEX: case GL_STENCIL_INDEX: case GL_DEPTH_COMPONENT: out = {1, {5}}; return true;
    default: return false;
  }
}

int typeBytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_HALF_FLOAT: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: return 4;
    default: return 0;
  }
}

float halfToFloat(uint16_t h) {
  const int e = (h >> 10) & 31, m = h & 1023;
  const float sign = (h & 0x8000) ? -1.0f : 1.0f;
  if (e == 0) return sign * std::ldexp(static_cast<float>(m), -24);
  if (e == 31) return m ? NAN : sign * INFINITY;
  return sign * std::ldexp(static_cast<float>(m | 1024), e - 25);
}

uint16_t floatToHalf(float f) {  // round to nearest even
  uint32_t x;
  std::memcpy(&x, &f, 4);
  const uint16_t sign = static_cast<uint16_t>((x >> 16) & 0x8000);
  if (std::isnan(f)) return static_cast<uint16_t>(sign | 0x7e00);
  const float a = std::fabs(f);
  if (a >= 65520.0f) return static_cast<uint16_t>(sign | 0x7c00);
  if (a < 6.103515625e-05f) return static_cast<uint16_t>(sign | static_cast<uint16_t>(std::nearbyint(a * 16777216.0f)));
  int e;
  const float mant = std::frexp(a, &e);  // a = mant * 2^e, mant in [0.5, 1)
  uint32_t m = static_cast<uint32_t>(std::nearbyint(mant * 2048.0f));  // 11 bits
  if (m == 2048) { m = 1024; ++e; }
  return static_cast<uint16_t>(sign | static_cast<uint16_t>(((e + 14) << 10) | (m & 1023)));
}

template <class T>
T loadSwapped(const uint8_t* p, bool swap) {
  uint8_t b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

template <class T>
void storeSwapped(uint8_t* p, T v, bool swap) {
  uint8_t b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  std::memcpy(p, b, sizeof(T));
}

float unormToFloat(uint32_t x, int bits) {
  const uint32_t maxv = bits == 32 ? 0xffffffffu : (1u << bits) - 1u;
  return static_cast<float>(x) * (1.0f / static_cast<float>(maxv));
}

float snormToFloat(int32_t x, int bits) {
  const int32_t maxv = bits == 32 ? 0x7fffffff : (1 << (bits - 1)) - 1;
  if (x <= -maxv) return -1.0f;
  return static_cast<float>(x) * (1.0f / static_cast<float>(maxv));
}

// One component of `type` at p as a normalised float (colour) or as its value (indices, `asIndex`).
float loadComponent(const uint8_t* p, GLenum type, bool swap, bool asIndex) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return asIndex ? float(*p) : unormToFloat(*p, 8);
    case GL_BYTE: { const int8_t v = static_cast<int8_t>(*p); return asIndex ? float(v) : snormToFloat(v, 8); }
    case GL_UNSIGNED_SHORT: { const auto v = loadSwapped<uint16_t>(p, swap); return asIndex ? float(v) : unormToFloat(v, 16); }
    case GL_SHORT: { const auto v = loadSwapped<int16_t>(p, swap); return asIndex ? float(v) : snormToFloat(v, 16); }
    case GL_UNSIGNED_INT: { const auto v = loadSwapped<uint32_t>(p, swap); return asIndex ? float(v) : unormToFloat(v, 32); }
    case GL_INT: { const auto v = loadSwapped<int32_t>(p, swap); return asIndex ? float(v) : snormToFloat(v, 32); }
    case GL_HALF_FLOAT: return halfToFloat(loadSwapped<uint16_t>(p, swap));
    default: return loadSwapped<float>(p, swap);
  }
}

// The reference's float-to-normalised conversions: RNE of the float product with the
// maximum converted to float, so 32-bit types multiply by 2^32 (2^31) and 1.0 wraps.
uint32_t floatToUnorm(float x, int bits) {
  const uint32_t maxv = bits == 32 ? 0xffffffffu : (1u << bits) - 1u;
  if (x < 0.0f) return 0;
  if (x > 1.0f) return maxv;
  if (std::isnan(x)) return 0;
  return static_cast<uint32_t>(std::llrint(x * static_cast<float>(maxv)));
}

int32_t floatToSnorm(float x, int bits) {
  const int32_t maxv = bits == 32 ? 0x7fffffff : (1 << (bits - 1)) - 1;
  if (x < -1.0f) return -maxv;
  if (x > 1.0f) return maxv;
  if (std::isnan(x)) return 0;
  return static_cast<int32_t>(static_cast<uint32_t>(std::llrint(x * static_cast<float>(maxv))));
}

void storeComponent(uint8_t* p, GLenum type, float f, bool swap) {
  switch (type) {
    case GL_UNSIGNED_BYTE: *p = static_cast<uint8_t>(floatToUnorm(f, 8)); break;
    case GL_BYTE: *p = static_cast<uint8_t>(static_cast<int8_t>(floatToSnorm(f, 8))); break;
    case GL_UNSIGNED_SHORT: storeSwapped(p, static_cast<uint16_t>(floatToUnorm(f, 16)), swap); break;
    case GL_SHORT: storeSwapped(p, static_cast<int16_t>(floatToSnorm(f, 16)), swap); break;
    case GL_UNSIGNED_INT: storeSwapped(p, floatToUnorm(f, 32), swap); break;
    case GL_INT: storeSwapped(p, floatToSnorm(f, 32), swap); break;
    case GL_HALF_FLOAT: storeSwapped(p, floatToHalf(f), swap); break;
    default: storeSwapped(p, f, swap); break;
  }
}

struct Layout {
  int64_t rowBytes = 0, pixelBytes = 0;
  int64_t skip = 0;  // bytes to the first pixel
  bool bitmap = false;
  int bitOffset = 0;  // bitmap: skip pixels in bits
};

Layout imageLayout(int width, GLenum format, GLenum type, const PixelStoreModes& m) {
  Layout l;
  const int64_t rowPixels = m.rowLength > 0 ? m.rowLength : width;
  const int align = std::max(1, m.alignment);
  if (type == GL_BITMAP) {
    l.bitmap = true;
    l.rowBytes = (rowPixels + 7) / 8;
    l.bitOffset = m.skipPixels;
  } else {
    FormatLayout f{};
    formatLayout(format, f);
    const PackedType* p = packedType(type);
    l.pixelBytes = p ? p->bytes : int64_t(f.count) * typeBytes(type);
    l.rowBytes = rowPixels * l.pixelBytes;
  }
  // The reference pads every row to the alignment, whatever the component size.
  if (l.rowBytes % align) l.rowBytes += align - l.rowBytes % align;
  l.skip = int64_t(m.skipRows) * l.rowBytes + int64_t(m.skipPixels) * l.pixelBytes;
  return l;
}

// Components of pixel (i, j) in format order.
void loadPixel(const uint8_t* base, const Layout& l, int i, int j, GLenum type, int count, bool swap, bool lsbFirst,
               bool asIndex, float out[4]) {
  const uint8_t* row = base + l.skip + int64_t(j) * l.rowBytes;
  if (l.bitmap) {
    const int bit = l.bitOffset + i;
    const uint8_t byte = row[bit / 8];
    out[0] = static_cast<float>((byte >> (lsbFirst ? bit % 8 : 7 - bit % 8)) & 1u);
    return;
  }
  const uint8_t* p = row + int64_t(i) * l.pixelBytes;
  if (const PackedType* pt = packedType(type)) {
    uint32_t v = pt->bytes == 1 ? *p : pt->bytes == 2 ? loadSwapped<uint16_t>(p, swap) : loadSwapped<uint32_t>(p, swap);
    for (int c = pt->reversed ? 0 : pt->components - 1; pt->reversed ? c < pt->components : c >= 0;
         c += pt->reversed ? 1 : -1) {
      out[c] = unormToFloat(v & ((1u << pt->bits[c]) - 1u), pt->bits[c]);
      v >>= pt->bits[c];
    }
    return;
  }
  const int size = typeBytes(type);
  for (int c = 0; c < count; ++c) out[c] = loadComponent(p + c * size, type, swap, asIndex);
}

}  // namespace

int packedTypeBytes(GLenum type) {
  const PackedType* p = packedType(type);
  return p ? p->bytes : 0;
}

uint32_t packFromUnorm8(GLenum type, const uint8_t* comps) {
  const PackedType* p = packedType(type);
  if (!p) return 0;
  uint32_t v = 0;
  int shift = 0;
  for (int k = p->reversed ? 0 : p->components - 1; p->reversed ? k < p->components : k >= 0;
       k += p->reversed ? 1 : -1) {
    const int bits = p->bits[k];
    const uint32_t x = comps[k], maxv = (1u << bits) - 1u;
    uint32_t f;
    if (bits < 8)
      f = (x * maxv + 127u) / 255u;  // rounded down-scaling
    else if (bits == 8)
      f = x;
    else
      f = x * (maxv / 255u) + (x >> (8 - bits % 8));  // bit replication
    v |= f << shift;
    shift += bits;
  }
  return v;
}

GLenum checkFormatType(GLenum format, GLenum type, bool /*forDraw*/) {
  switch (type) {  // the reference checks the packed types' formats first
    case GL_BITMAP:
      if (format != GL_COLOR_INDEX && format != GL_STENCIL_INDEX) return GL_INVALID_ENUM;
      break;
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_5_6_5_REV:
      return format == GL_RGB ? GL_NO_ERROR : GL_INVALID_OPERATION;
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_INT_8_8_8_8:
    case GL_UNSIGNED_INT_8_8_8_8_REV:
      return format == GL_RGBA || format == GL_BGRA || format == GL_ABGR_EXT ? GL_NO_ERROR : GL_INVALID_OPERATION;
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV: case GL_UNSIGNED_INT_10_10_10_2:
    case GL_UNSIGNED_INT_2_10_10_10_REV:
      return format == GL_RGBA || format == GL_BGRA ? GL_NO_ERROR : GL_INVALID_OPERATION;
    default: break;
  }
  FormatLayout f{};
  if (!formatLayout(format, f)) return GL_INVALID_ENUM;
  if (type == GL_BITMAP) return GL_NO_ERROR;
  return typeBytes(type) ? GL_NO_ERROR : GL_INVALID_ENUM;
}

size_t rowStride(int width, GLenum format, GLenum type, const PixelStoreModes& modes) {
  return static_cast<size_t>(imageLayout(width, format, type, modes).rowBytes);
}

size_t imageByteSize(int width, int height, GLenum format, GLenum type, const PixelStoreModes& modes) {
  if (width <= 0 || height <= 0) return 0;
  const Layout l = imageLayout(width, format, type, modes);
  const int64_t last = l.bitmap ? (l.bitOffset + width + 7) / 8 : int64_t(width) * l.pixelBytes;
  return static_cast<size_t>(l.skip + int64_t(height - 1) * l.rowBytes + last);
}

uint32_t transferIndex(int64_t index, const PixelTransferState& t) {
  // Shift and offset in integers (the reference's unsigned arithmetic).
  uint32_t v = static_cast<uint32_t>(index);
  if (t.indexShift > 0)
    v = (v << std::min(t.indexShift, 31)) + static_cast<uint32_t>(t.indexOffset);
  else if (t.indexShift < 0)
    v = (v >> std::min(-t.indexShift, 31)) + static_cast<uint32_t>(t.indexOffset);
  else
    v += static_cast<uint32_t>(t.indexOffset);
  return v;
}

uint32_t transferStencil(int64_t index, const PixelTransferState& t) {
  uint32_t v = transferIndex(index, t);
  if (t.mapStencil) {
    const PixelMap& m = t.maps[kMapStoS];
    v = static_cast<uint32_t>(static_cast<int64_t>(m.values[v & static_cast<uint32_t>(m.size - 1)]));
  }
  return v;
}

namespace {

void applyColorTransfer(const PixelTransferState& t, float* c) {
  for (int k = 0; k < 4; ++k)
    if (t.scale[size_t(k)] != 1.0f || t.bias[size_t(k)] != 0.0f) c[k] = c[k] * t.scale[size_t(k)] + t.bias[size_t(k)];
  if (t.mapColor)
    for (int k = 0; k < 4; ++k) {
      const PixelMap& m = t.maps[size_t(kMapRtoR + k)];
      const float v = std::clamp(c[k], 0.0f, 1.0f);
      c[k] = m.values[static_cast<size_t>(std::lrint(v * static_cast<float>(m.size - 1)))];
    }
}

}  // namespace

bool unpackColor(int width, int height, GLenum format, GLenum type, const void* data, const PixelStoreModes& unpack,
                 const PixelTransferState& transfer, std::vector<float>& rgba, GLenum* error) {
  const GLenum err = checkFormatType(format, type, true);
  if (err == GL_NO_ERROR && (format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX)) {
    if (error) *error = GL_INVALID_OPERATION;
    return false;
  }
  if (err != GL_NO_ERROR) {
    if (error) *error = err;
    return false;
  }
  rgba.assign(size_t(std::max(0, width)) * size_t(std::max(0, height)) * 4, 0.0f);
  if (width <= 0 || height <= 0 || !data) return true;
  FormatLayout f{};
  formatLayout(format, f);
  const Layout l = imageLayout(width, format, type, unpack);
  const auto* base = static_cast<const uint8_t*>(data);
  const bool index = format == GL_COLOR_INDEX;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      float in[4] = {0, 0, 0, 0};
      loadPixel(base, l, i, j, type, f.count, unpack.swapBytes, unpack.lsbFirst, index, in);
      float* c = &rgba[(size_t(j) * size_t(width) + size_t(i)) * 4];
      if (index) {
        // Indices: integer shift/offset, then the I_TO_* maps (masked by their power-of-two sizes).
        const uint32_t ci = transferIndex(static_cast<int64_t>(in[0]), transfer);
        for (int k = 0; k < 4; ++k) {
          const PixelMap& m = transfer.maps[size_t(kMapItoR + k)];
          c[k] = m.values[ci & static_cast<uint32_t>(m.size - 1)];
        }
        continue;
      }
      c[3] = 1.0f;
      for (int k = 0; k < f.count; ++k) {
        if (f.dest[k] == 4)
          c[0] = c[1] = c[2] = in[k];
        else
          c[f.dest[k]] = in[k];
      }
      applyColorTransfer(transfer, c);
    }
  return true;
}

bool unpackRawValues(int width, int height, GLenum format, GLenum type, const void* data, const PixelStoreModes& unpack,
                     std::vector<double>& values) {
  if (checkFormatType(format, type, true) != GL_NO_ERROR) return false;
  FormatLayout f{};
  formatLayout(format, f);
  if (f.count != 1 || packedType(type)) return false;
  values.assign(size_t(std::max(0, width)) * size_t(std::max(0, height)), 0.0);
  if (width <= 0 || height <= 0 || !data) return true;
  const Layout l = imageLayout(width, format, type, unpack);
  const auto* base = static_cast<const uint8_t*>(data);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const uint8_t* row = base + l.skip + int64_t(j) * l.rowBytes;
      double v;
      if (l.bitmap) {
        const int bit = l.bitOffset + i;
        v = (row[bit / 8] >> (unpack.lsbFirst ? bit % 8 : 7 - bit % 8)) & 1u;
      } else {
        const uint8_t* p = row + int64_t(i) * l.pixelBytes;
        const bool sw = unpack.swapBytes;
        switch (type) {
          case GL_UNSIGNED_INT: v = loadSwapped<uint32_t>(p, sw); break;
          case GL_INT: v = loadSwapped<int32_t>(p, sw); break;
          default: v = loadComponent(p, type, sw, true); break;
        }
      }
      values[size_t(j) * size_t(width) + size_t(i)] = v;
    }
  return true;
}

bool unpackDepth(int width, int height, GLenum type, const void* data, const PixelStoreModes& unpack,
                 const PixelTransferState& transfer, std::vector<float>& depth, GLenum* error) {
  const GLenum err = checkFormatType(GL_DEPTH_COMPONENT, type, true);
  if (err != GL_NO_ERROR) {
    if (error) *error = err;
    return false;
  }
  depth.assign(size_t(std::max(0, width)) * size_t(std::max(0, height)), 0.0f);
  if (width <= 0 || height <= 0 || !data) return true;
  const Layout l = imageLayout(width, GL_DEPTH_COMPONENT, type, unpack);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      float v[4];
      loadPixel(static_cast<const uint8_t*>(data), l, i, j, type, 1, unpack.swapBytes, false, false, v);
      if (transfer.depthScale != 1.0f || transfer.depthBias != 0.0f)
        v[0] = std::clamp(v[0] * transfer.depthScale + transfer.depthBias, 0.0f, 1.0f);
      depth[size_t(j) * size_t(width) + size_t(i)] = v[0];
    }
  return true;
}

bool unpackStencil(int width, int height, GLenum type, const void* data, const PixelStoreModes& unpack,
                   const PixelTransferState& transfer, std::vector<uint32_t>& stencil, GLenum* error) {
  const GLenum err = checkFormatType(GL_STENCIL_INDEX, type, true);
  if (err != GL_NO_ERROR) {
    if (error) *error = err;
    return false;
  }
  stencil.assign(size_t(std::max(0, width)) * size_t(std::max(0, height)), 0u);
  if (width <= 0 || height <= 0 || !data) return true;
  const Layout l = imageLayout(width, GL_STENCIL_INDEX, type, unpack);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      float v[4];
      loadPixel(static_cast<const uint8_t*>(data), l, i, j, type, 1, unpack.swapBytes, unpack.lsbFirst, true, v);
      // Float indices are truncated toward zero, as the reference's float-to-uint conversion does.
      const int64_t raw = std::isfinite(v[0]) ? static_cast<int64_t>(v[0]) : 0;
      stencil[size_t(j) * size_t(width) + size_t(i)] = transferStencil(raw, transfer);
    }
  return true;
}

bool packColor(int width, int height, const float* rgba, GLenum format, GLenum type, const PixelStoreModes& pack,
               const PixelTransferState& transfer, void* out, GLenum* error) {
  GLenum err = checkFormatType(format, type, false);
  if (err == GL_NO_ERROR && (format == GL_DEPTH_COMPONENT || format == GL_STENCIL_INDEX || format == GL_COLOR_INDEX ||
                             type == GL_BITMAP))
    err = GL_INVALID_OPERATION;
  if (err != GL_NO_ERROR) {
    if (error) *error = err;
    return false;
  }
  if (width <= 0 || height <= 0 || !out) return true;
  FormatLayout f{};
  formatLayout(format, f);
  const Layout l = imageLayout(width, format, type, pack);
  const bool floatType = type == GL_FLOAT || type == GL_HALF_FLOAT;
  auto* base = static_cast<uint8_t*>(out);
  const PackedType* pt = packedType(type);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      float c[4];
      std::memcpy(c, rgba + (size_t(j) * size_t(width) + size_t(i)) * 4, sizeof c);
      applyColorTransfer(transfer, c);
      // The reference clamps what it reads for every type but the float ones.
      if (!floatType)
        for (float& v : c) v = std::clamp(v, 0.0f, 1.0f);
      float comp[4] = {0, 0, 0, 0};
      for (int k = 0; k < f.count; ++k) {
        if (f.dest[k] == 4) {
          comp[k] = std::clamp(c[0] + c[1] + c[2], 0.0f, 1.0f);  // clamped for the float types too
        } else {
          comp[k] = c[f.dest[k]];
        }
      }
      uint8_t* p = base + l.skip + int64_t(j) * l.rowBytes + int64_t(i) * l.pixelBytes;
      if (pt) {
        uint32_t v = 0;
        int shift = 0;
        for (int k = pt->reversed ? 0 : pt->components - 1; pt->reversed ? k < pt->components : k >= 0;
             k += pt->reversed ? 1 : -1) {
          v |= floatToUnorm(comp[k], pt->bits[k]) << shift;
          shift += pt->bits[k];
        }
        if (pt->bytes == 1) *p = static_cast<uint8_t>(v);
        if (pt->bytes == 2) storeSwapped(p, static_cast<uint16_t>(v), pack.swapBytes);
        if (pt->bytes == 4) storeSwapped(p, v, pack.swapBytes);
        continue;
      }
      const int size = typeBytes(type);
      for (int k = 0; k < f.count; ++k) storeComponent(p + k * size, type, comp[k], pack.swapBytes);
    }
  return true;
}

bool packDepth(int width, int height, const float* depth, GLenum type, const PixelStoreModes& pack,
               const PixelTransferState& transfer, void* out, GLenum* error) {
  const GLenum err = checkFormatType(GL_DEPTH_COMPONENT, type, false);
  if (err != GL_NO_ERROR) {
    if (error) *error = err;
    return false;
  }
  if (width <= 0 || height <= 0 || !out) return true;
  const Layout l = imageLayout(width, GL_DEPTH_COMPONENT, type, pack);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      float d = depth[size_t(j) * size_t(width) + size_t(i)];
      if (transfer.depthScale != 1.0f || transfer.depthBias != 0.0f)
        d = std::clamp(d * transfer.depthScale + transfer.depthBias, 0.0f, 1.0f);
      uint8_t* p = static_cast<uint8_t*>(out) + l.skip + int64_t(j) * l.rowBytes + int64_t(i) * l.pixelBytes;
      // The reference's legacy depth conversions (mostly truncating).
      switch (type) {
        case GL_UNSIGNED_BYTE: *p = static_cast<uint8_t>(static_cast<int32_t>(d * 255.0f)); break;
        case GL_BYTE: *p = static_cast<uint8_t>((static_cast<int32_t>(255.0f * d) - 1) / 2); break;
        case GL_UNSIGNED_SHORT: storeSwapped(p, static_cast<uint16_t>(std::lrint(d * 65535.0f)), pack.swapBytes); break;
        case GL_SHORT:
          storeSwapped(p, static_cast<int16_t>((static_cast<int32_t>(65535.0f * d) - 1) / 2), pack.swapBytes);
          break;
        case GL_UNSIGNED_INT:
          storeSwapped(p, static_cast<uint32_t>(static_cast<double>(d) * 4294967295.0), pack.swapBytes);
          break;
        case GL_INT: storeSwapped(p, static_cast<int32_t>(2147483647.0 * static_cast<double>(d)), pack.swapBytes); break;
        default: storeComponent(p, type, d, pack.swapBytes); break;
      }
    }
  return true;
}

bool packStencil(int width, int height, const uint32_t* stencil, GLenum type, const PixelStoreModes& pack,
                 const PixelTransferState& transfer, void* out, GLenum* error) {
  const GLenum err = checkFormatType(GL_STENCIL_INDEX, type, false);
  if (err != GL_NO_ERROR) {
    if (error) *error = err;
    return false;
  }
  if (width <= 0 || height <= 0 || !out) return true;
  const Layout l = imageLayout(width, GL_STENCIL_INDEX, type, pack);
  auto* base = static_cast<uint8_t*>(out);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      // The reference applies the transfer to 8-bit stencil values.
      const uint32_t s = transferStencil(stencil[size_t(j) * size_t(width) + size_t(i)], transfer) & 0xffu;
      uint8_t* row = base + l.skip + int64_t(j) * l.rowBytes;
      if (l.bitmap) {
        const int bit = l.bitOffset + i;
        const uint8_t m = static_cast<uint8_t>(1u << (pack.lsbFirst ? bit % 8 : 7 - bit % 8));
        row[bit / 8] = static_cast<uint8_t>((s & 1u) ? row[bit / 8] | m : row[bit / 8] & ~m);
        continue;
      }
      uint8_t* p = row + int64_t(i) * l.pixelBytes;
      switch (type) {
        case GL_UNSIGNED_BYTE: case GL_BYTE: *p = static_cast<uint8_t>(s); break;
        case GL_UNSIGNED_SHORT: case GL_SHORT: storeSwapped(p, static_cast<uint16_t>(s), pack.swapBytes); break;
        case GL_UNSIGNED_INT: case GL_INT: storeSwapped(p, s, pack.swapBytes); break;
        case GL_HALF_FLOAT: storeSwapped(p, floatToHalf(static_cast<float>(s)), pack.swapBytes); break;
        default: storeSwapped(p, static_cast<float>(s), pack.swapBytes); break;
      }
    }
  return true;
}

}  // namespace fgl::pix
