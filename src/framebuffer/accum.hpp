// The accumulation buffer, stored as the reference stores it: signed-normalised
// RGBA16 (value v ↔ v / 32767), one int16 per channel, GL row order, kept beside
// the colour buffer it accumulates. The operations work on a window rectangle
// (the scissored drawable) in the reference's float arithmetic and truncating,
// wrapping conversions (no saturation: sums past ±1 wrap around 16 bits).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fgl {

struct Framebuffer;

struct AccumRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // GL window coordinates, half-open [x0, x1) x [y0, y1)
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

struct AccumBuffer {
  int bits = 0;  // per channel: 16 when the context has one, else 0
  int width = 0, height = 0;
  std::vector<int16_t> data;  // RGBA16 signed normalised, GL row order

  bool present() const { return bits > 0; }
  // Follows the drawable's size (the contents are undefined after a resize).
  void fit(int w, int h);
  int16_t* at(int x, int glRow) {
    return data.data() + (std::size_t(glRow) * std::size_t(width) + std::size_t(x)) * 4;
  }
};

namespace accum {

// glClear(GL_ACCUM_BUFFER_BIT) with the (already clamped to [-1, 1]) clear value.
void clear(AccumBuffer& acc, const AccumRect& r, const std::array<float, 4>& value);
// GL_ADD (bias) or GL_MULT (scale) by `value`.
void addOrMultiply(AccumBuffer& acc, const AccumRect& r, float value, bool add);
// GL_LOAD (replace) or GL_ACCUM (add) the colour buffer times `value`.
void loadOrAccumulate(AccumBuffer& acc, Framebuffer& fb, const AccumRect& r, float value, bool load);
// GL_RETURN: the colour buffer = accumulation buffer times `value`, clamped, with
// the colour write mask (masked channels keep the colour buffer's value).
void returnToColor(AccumBuffer& acc, Framebuffer& fb, const AccumRect& r, float value,
                   const std::array<bool, 4>& writeMask);

}  // namespace accum
}  // namespace fgl
