// Accumulation buffer operations with the reference's arithmetic (Mesa's
// software accumulation on an RGBA16 signed-normalised buffer): every product
// is a float, every store a C cast to a 16-bit integer (truncation toward zero
// through a 32-bit integer, then the low 16 bits), so values wrap instead of
// saturating.
#include "framebuffer/accum.hpp"

#include <cstring>

#include "framebuffer/framebuffer.hpp"
#include "lighting/reference_math.hpp"

namespace fgl {

void AccumBuffer::fit(int w, int h) {
  if (w == width && h == height && !data.empty()) return;
  width = w;
  height = h;
  data.assign(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 0);
}

namespace accum {
namespace {

// (GLshort)f on x86-64: cvttss2si to 32 bits (out of range or NaN gives
// INT32_MIN), then the low 16 bits.
int16_t truncateToShort(float f) {
  const int32_t i = (f >= -2147483648.0f && f < 2147483648.0f) ? static_cast<int32_t>(f) : INT32_MIN;
  return static_cast<int16_t>(static_cast<uint16_t>(static_cast<uint32_t>(i) & 0xffffu));
}

int16_t wrappingAdd(int16_t a, int16_t b) {
  return static_cast<int16_t>(static_cast<uint16_t>(static_cast<uint32_t>(int32_t(a) + int32_t(b)) & 0xffffu));
}

// The colour buffer's unorm8 read back as float (x * (1/255) in float).
float unormToFloat(uint8_t v) { return static_cast<float>(v) * (1.0f / 255.0f); }

// ((GLint)(65535 * x) - 1) / 2, C division: the clear value's conversion (x in [-1, 1]).
int16_t clearValueToShort(float x) { return static_cast<int16_t>((static_cast<int32_t>(65535.0f * x) - 1) / 2); }

}  // namespace

void clear(AccumBuffer& acc, const AccumRect& r, const std::array<float, 4>& value) {
  int16_t v[4];
  for (size_t c = 0; c < 4; ++c) v[c] = clearValueToShort(value[c]);
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) std::memcpy(acc.at(x, y), v, sizeof v);
}

void addOrMultiply(AccumBuffer& acc, const AccumRect& r, float value, bool add) {
  const int16_t increment = truncateToShort(value * 32767.0f);
  for (int y = r.y0; y < r.y1; ++y) {
    int16_t* p = acc.at(r.x0, y);
    const int n = (r.x1 - r.x0) * 4;
    for (int i = 0; i < n; ++i) p[i] = add ? wrappingAdd(p[i], increment) : truncateToShort(float(p[i]) * value);
  }
}

void loadOrAccumulate(AccumBuffer& acc, Framebuffer& fb, const AccumRect& r, float value, bool load) {
  const float scale = value * 32767.0f;
  for (int y = r.y0; y < r.y1; ++y) {
    int16_t* p = acc.at(r.x0, y);
    const uint8_t* src = fb.colorAt(r.x0, y);
    const int n = (r.x1 - r.x0) * 4;
    for (int i = 0; i < n; ++i) {
      const int16_t term = truncateToShort(unormToFloat(src[i]) * scale);
      p[i] = load ? term : wrappingAdd(p[i], term);
    }
  }
}

void returnToColor(AccumBuffer& acc, Framebuffer& fb, const AccumRect& r, float value,
                   const std::array<bool, 4>& writeMask) {
  const float scale = value / 32767.0f;
  for (int y = r.y0; y < r.y1; ++y) {
    const int16_t* p = acc.at(r.x0, y);
    uint8_t* dst = fb.colorAt(r.x0, y);
    const int n = (r.x1 - r.x0) * 4;
    for (int i = 0; i < n; ++i) {
      // A masked channel is the colour buffer's value, unpacked to float and packed
      // again (which gives the same byte back).
      const float f = writeMask[static_cast<size_t>(i & 3)] ? float(p[i]) * scale : unormToFloat(dst[i]);
      dst[i] = refmath::floatToUnorm8(f);
    }
  }
}

}  // namespace accum
}  // namespace fgl
