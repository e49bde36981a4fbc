// Pixel rectangles in client memory: unpacking (glDrawPixels, glTexImage,
// glPolygonStipple-like uses) and packing (glReadPixels, glGetTexImage) for every
// GL 1.x format and type under the pixel store modes, with the pixel transfer
// operations (scale/bias, index shift/offset, the pixel maps) as the reference
// applies them.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fgl {
struct PixelStoreModes;
}

namespace fgl::pix {

inline constexpr int kMaxPixelMapTable = 256;  // the reference's GL_MAX_PIXEL_MAP_TABLE

// One glPixelMap table. The reference keeps every table as floats: colour maps
// clamped to [0,1], I_TO_I as given, S_TO_S rounded (roundf).
struct PixelMap {
  int size = 1;
  std::array<float, kMaxPixelMapTable> values{};  // initially one entry, 0
  bool operator==(const PixelMap&) const = default;
};

// Index of each map in PixelTransferState::maps: GLenum - GL_PIXEL_MAP_I_TO_I.
enum PixelMapIndex : int {
  kMapItoI = 0, kMapStoS, kMapItoR, kMapItoG, kMapItoB, kMapItoA, kMapRtoR, kMapGtoG, kMapBtoB, kMapAtoA,
  kPixelMapCount
};
inline int pixelMapIndex(GLenum map) {
  return map >= GL_PIXEL_MAP_I_TO_I && map <= GL_PIXEL_MAP_A_TO_A ? static_cast<int>(map - GL_PIXEL_MAP_I_TO_I) : -1;
}

struct PixelTransferState {
  bool mapColor = false, mapStencil = false;
  int indexShift = 0, indexOffset = 0;
  std::array<float, 4> scale{1, 1, 1, 1};  // GL_RED_SCALE .. GL_ALPHA_SCALE
  std::array<float, 4> bias{0, 0, 0, 0};
  float depthScale = 1, depthBias = 0;
  std::array<PixelMap, kPixelMapCount> maps{};
  bool operator==(const PixelTransferState&) const = default;

  bool scaleBiasActive() const {
    return scale != std::array<float, 4>{1, 1, 1, 1} || bias != std::array<float, 4>{0, 0, 0, 0};
  }
  // Whether a colour image changes under the transfer operations (the reference's _ImageTransferState).
  bool colorTransferActive() const { return scaleBiasActive() || mapColor || indexShift != 0 || indexOffset != 0; }
};

// Checks a format/type pair for an unpack (draw) or pack (read) of colour data
// with the reference's error (GL_INVALID_ENUM / GL_INVALID_OPERATION); GL_NO_ERROR if valid.
// Depth, stencil and colour-index formats are accepted here; the caller checks the
// framebuffer has the buffer.
GLenum checkFormatType(GLenum format, GLenum type, bool forDraw);

// GL 1.2 packed types: bytes per pixel (0: not packed), and unorm8 components (in
// format order) packed with the reference's integer rescaling.
int packedTypeBytes(GLenum type);
uint32_t packFromUnorm8(GLenum type, const uint8_t* comps);

// Bytes from one row to the next (the reference pads every row to the alignment).
size_t rowStride(int width, GLenum format, GLenum type, const PixelStoreModes& modes);

// Bytes a width x height image occupies in memory under `modes` (what a display list copies).
size_t imageByteSize(int width, int height, GLenum format, GLenum type, const PixelStoreModes& modes);

// Float RGBA per pixel (4 floats), row 0 first, pixel transfer applied:
// colour formats get scale/bias then (GL_MAP_COLOR) the R/G/B/A maps; GL_COLOR_INDEX
// is shifted/offset and looked up in the I_TO_* maps. Values are clamped to [0,1]
// only where the reference clamps them. False (and *error set) for an invalid
// format/type combination.
bool unpackColor(int width, int height, GLenum format, GLenum type, const void* data, const PixelStoreModes& unpack,
                 const PixelTransferState& transfer, std::vector<float>& rgba, GLenum* error);

// The stored values of a one-component image (depth, stencil, index), no conversion:
// integers as integers, floats as floats. False for an invalid or multi-component format.
bool unpackRawValues(int width, int height, GLenum format, GLenum type, const void* data, const PixelStoreModes& unpack,
                     std::vector<double>& values);

// Raw components of a depth (float, unclamped, scale/bias applied) or stencil image
// (integer, shift/offset and S_TO_S applied when GL_MAP_STENCIL), one per pixel.
bool unpackDepth(int width, int height, GLenum type, const void* data, const PixelStoreModes& unpack,
                 const PixelTransferState& transfer, std::vector<float>& depth, GLenum* error);
bool unpackStencil(int width, int height, GLenum type, const void* data, const PixelStoreModes& unpack,
                   const PixelTransferState& transfer, std::vector<uint32_t>& stencil, GLenum* error);

// Writes float RGBA pixels (4 floats each, row 0 first) as `format`/`type` under the
// pack modes, pixel transfer applied (scale/bias, MAP_COLOR), then clamped to [0,1]
// for every type but GL_FLOAT / GL_HALF_FLOAT (as the reference's glReadPixels).
// Luminance is glReadPixels' R+G+B, clamped; glGetTexImage's L = R is had by
// passing G = B = 0. Conversions are the reference's float ones (RNE of x * max).
bool packColor(int width, int height, const float* rgba, GLenum format, GLenum type, const PixelStoreModes& pack,
               const PixelTransferState& transfer, void* out, GLenum* error);

// Depth values in [0,1] (scale/bias applied) and stencil indices (shift/offset, map).
bool packDepth(int width, int height, const float* depth, GLenum type, const PixelStoreModes& pack,
               const PixelTransferState& transfer, void* out, GLenum* error);
bool packStencil(int width, int height, const uint32_t* stencil, GLenum type, const PixelStoreModes& pack,
                 const PixelTransferState& transfer, void* out, GLenum* error);

// Index shift/offset; stencil transfer adds S_TO_S when GL_MAP_STENCIL.
uint32_t transferIndex(int64_t index, const PixelTransferState& transfer);
uint32_t transferStencil(int64_t index, const PixelTransferState& transfer);

}  // namespace fgl::pix
