// glBitmap: the set bits of a bitmap become fragments of the raster colour at
// the raster depth, through the fragment operations (as the reference draws
// them: a quad on whole pixels whose fragment shader discards the clear bits).
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <vector>

#include "core/derived_state.hpp"
#include "framebuffer/framebuffer.hpp"
#include "state/gl_state.hpp"

namespace fgl {

// Bit (i, j) of a GL_BITMAP image under the unpack modes (j = 0: the first row
// in memory, drawn at the bottom).
class BitmapImage {
 public:
  BitmapImage(const uint8_t* data, int width, int height, const PixelStoreModes& unpack);
  bool bit(int i, int j) const;
  // Bytes the image occupies in memory (what a display list copies).
  size_t byteSize() const { return static_cast<size_t>(stride_) * static_cast<size_t>(height_ + skipRows_); }

 private:
  const uint8_t* data_;
  int height_;
  int stride_, skipRows_, skipPixels_;
  bool lsbFirst_;
};

// Draws `image` with its lower-left pixel at window pixel (x, y), y up.
void drawBitmap(const BitmapImage& image, int width, int height, int x, int y, const Vec4& color, float z,
                const DerivedState& d, Framebuffer& fb);

// The reference collects consecutive bitmaps of one colour and depth that fit
// in a 512x32 window region and draws them as one (overlapping bits once), at
// the next draw, clear, read, flush or scissor-enable change — with the
// fragment state it had validated at the last glBitmap, not the state of that
// moment. Fonts drawn with blending depend on it.
class BitmapCache {
 public:
  static constexpr int kWidth = 512, kHeight = 32;
  bool empty() const { return empty_; }
  // Adds the bitmap if it fits; false: the caller must flush() and add again.
  // Each glBitmap first validates the state; a group drawn from then on (also
  // the one this bitmap's colour or position ends) is drawn with it.
  void validated(const DerivedState& d);
  bool add(const BitmapImage& image, int width, int height, int x, int y, const Vec4& color, float z);
  void flush(Framebuffer& fb);
  void discard() { empty_ = true; }

 private:
  bool empty_ = true;
  int xpos_ = 0, ypos_ = 0;
  float zpos_ = 0;
  Vec4 color_{};
  std::vector<uint8_t> bits_;  // kWidth x kHeight, one byte per pixel, row 0 at the bottom
  DerivedState state_;         // as validated at the last glBitmap
};

}  // namespace fgl
