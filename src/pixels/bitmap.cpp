#include "pixels/bitmap.hpp"

#include <algorithm>
#include <cmath>

#include "raster/shade.hpp"

namespace fgl {

BitmapImage::BitmapImage(const uint8_t* data, int width, int height, const PixelStoreModes& unpack)
    : data_(data), height_(height), skipRows_(unpack.skipRows), skipPixels_(unpack.skipPixels), lsbFirst_(unpack.lsbFirst) {
  // A row holds row-length (or width) bits, padded to the alignment in bytes.
  const int rowBits = unpack.rowLength > 0 ? unpack.rowLength : width;
  const int align = std::max(1, unpack.alignment);
  const int bytes = (rowBits + 7) / 8;
  stride_ = (bytes + align - 1) / align * align;
}

bool BitmapImage::bit(int i, int j) const {
  const int bitIndex = skipPixels_ + i;
  const uint8_t byte = data_[static_cast<size_t>(j + skipRows_) * static_cast<size_t>(stride_) + static_cast<size_t>(bitIndex / 8)];
  const int shift = lsbFirst_ ? bitIndex % 8 : 7 - bitIndex % 8;
  return (byte >> shift) & 1u;
}

void drawBitmap(const BitmapImage& image, int width, int height, int x, int y, const Vec4& color, float z,
                const DerivedState& d, Framebuffer& fb) {
  // The reference's quad takes z through [-1,1] and its viewport back to [0,1].
  const float windowZ = (z * 2.0f - 1.0f) * 0.5f + 0.5f;
  FragmentState fs = d.fragment;
  fs.colorSum = false;  // the bitmap quad carries no secondary colour
  raster::RasterPrim prim;
  prim.numEdges = 0;
  prim.frontFacing = true;
  prim.z = raster::Plane{windowZ, 0.0f, 0.0f};
  prim.w = raster::Plane{1.0f, 0.0f, 0.0f};
  prim.numVaryings = 4;
  prim.perspectiveMask = 0;
  for (size_t c = 0; c < 4; ++c) prim.planes[c] = raster::Plane{color[c], 0.0f, 0.0f};
  // Runs of set bits, one row at a time (rows clipped to the framebuffer first).
  const int j0 = std::max(0, -y), j1 = std::min(height, fb.height - y);
  const int i0 = std::max(0, -x), i1 = std::min(width, fb.width - x);
  for (int j = j0; j < j1; ++j) {
    const int row = fb.height - 1 - (y + j);  // the pixel stage's y-down row
    for (int i = i0; i < i1;) {
      if (!image.bit(i, j)) {
        ++i;
        continue;
      }
      int end = i;
      while (end < i1 && image.bit(end, j)) ++end;
      prim.xmin = x + i;
      prim.xmax = x + end - 1;
      prim.ymin = prim.ymax = row;
      raster::shadePrimitive(prim, fs, fb, d.specialisedKernels);
      i = end;
    }
  }
}

void BitmapCache::validated(const DerivedState& d) {
  state_.fragment = d.fragment;
  state_.drawsNothing = d.drawsNothing;
  state_.specialisedKernels = d.specialisedKernels;
}

bool BitmapCache::add(const BitmapImage& image, int width, int height, int x, int y, const Vec4& color, float z) {
  if (width > kWidth || height > kHeight) return false;
  if (!empty_) {
    const int px = x - xpos_, py = y - ypos_;
    if (px < 0 || px + width > kWidth || py < 0 || py + height > kHeight || !(color == color_) ||
        !(std::fabs(z - zpos_) <= 1e-6f))
      return false;
  } else {
    // The first bitmap sits at the left, centred vertically.
    xpos_ = x;
    ypos_ = y - (kHeight - height) / 2;
    zpos_ = z;
    color_ = color;
    bits_.assign(static_cast<size_t>(kWidth) * kHeight, 0);
    empty_ = false;
  }
  const int px = x - xpos_, py = y - ypos_;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      if (image.bit(i, j)) bits_[static_cast<size_t>(py + j) * kWidth + static_cast<size_t>(px + i)] = 1;
  return true;
}

namespace {

// The cache's pixels as a bitmap image (one bit per byte, MSB first).
std::vector<uint8_t> packBits(const std::vector<uint8_t>& bytes, int width, int height) {
  const int stride = (width + 7) / 8;
  std::vector<uint8_t> packed(static_cast<size_t>(stride) * static_cast<size_t>(height), 0);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      if (bytes[static_cast<size_t>(j) * static_cast<size_t>(width) + static_cast<size_t>(i)])
        packed[static_cast<size_t>(j) * stride + static_cast<size_t>(i / 8)] |= static_cast<uint8_t>(0x80u >> (i % 8));
  return packed;
}

}  // namespace

void BitmapCache::flush(Framebuffer& fb) {
  if (empty_) return;
  empty_ = true;
  const DerivedState& d = state_;
  if (d.drawsNothing || !fb.valid()) return;
  const std::vector<uint8_t> packed = packBits(bits_, kWidth, kHeight);
  PixelStoreModes tight;
  tight.alignment = 1;
  const BitmapImage image(packed.data(), kWidth, kHeight, tight);
  drawBitmap(image, kWidth, kHeight, xpos_, ypos_, color_, zpos_, d, fb);
}

}  // namespace fgl
