// Texel storage: which storage format the reference (st_choose_format under
// llvmpipe) picks for an internal format and the client format/type, how a
// client image is quantised into it (Mesa's texstore / _mesa_format_convert
// paths), and reading it back for glGetTexImage.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <vector>

#include "texture/texture_object.hpp"

namespace fgl::tex {

// A storage format: the channels it keeps (as a base format) and their bits.
struct StorageFormat {
  BaseFormat base = BaseFormat::RGBA;
  std::array<uint8_t, 4> bits{8, 8, 8, 8};  // R,G,B,A (L, I: [0]; LA: [0] and [3])
  bool packed = false;                      // a packed format (not one array element per channel)
};

// The base format of an internal format glTexImage accepts here (GL 1.1's
// 1-4, the base and the sized formats); false for any other value.
bool baseFormatOf(GLint internalFormat, BaseFormat& base);
StorageFormat chooseStorage(GLint internalFormat, GLenum format, GLenum type);
// Sets the component sizes, base format and storage bits of `img`.
void describeImage(Image& img, GLint internalFormat, const StorageFormat& storage);

// Where the float RGBA the pixel library unpacked came from, which decides the
// reference's conversion path into the storage format.
struct TexelSource {
  GLenum format = GL_RGBA, type = GL_UNSIGNED_BYTE;
  bool transferApplied = false;  // scale/bias or colour maps ran (the values are float RGBA)
  bool colorBuffer = false;      // glCopyTex*: 8-bit colours written by the reference's blit
};

// Quantises w x h float RGBA pixels (row 0 first) into img at (x0, y0).
void storeTexels(Image& img, int x0, int y0, int w, int h, const float* rgba, const TexelSource& source);
// Allocates w x h texels of `img`, all zero (glTexImage with no data).
void allocateTexels(Image& img, int w, int h);

// The image as float RGBA for glGetTexImage (a base format without a channel
// reads it as the reference's get-image does: L, I -> (v,0,0,1), A -> (0,0,0,a),
// LA -> (l,0,0,a), RGB -> (r,g,b,1)). `byteExact`: the values are the texels'
// 8-bit expansion / 255 (what a pack to an 8-bit type must reproduce).
void readTexels(const Image& img, bool byteExact, std::vector<float>& rgba);

}  // namespace fgl::tex
