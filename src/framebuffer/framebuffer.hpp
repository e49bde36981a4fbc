// Colour (RGBA8), depth (24 bit, packed with 8-bit stencil) storage. The colour
// buffer may belong to the caller (OSMesa-style), with rows stored bottom-up by
// default (GL window row 0 first) or top-down, and a row length >= width.
#pragma once

#include <cstdint>
#include <vector>

#include "framebuffer/accum.hpp"

namespace fgl {

struct Framebuffer {
  int width = 0, height = 0;
  uint8_t* color = nullptr;  // RGBA8
  int colorRowLength = 0;    // pixels per row in the colour buffer
  bool yUp = true;           // row 0 of the buffer is GL row 0 (bottom)
  std::vector<uint8_t> ownedColor;
  std::vector<uint32_t> depthStencil;  // depth in the low 24 bits, stencil in the high 8; GL row order
  bool hasDepth = true, hasStencil = true;
  int depthBits = 24, stencilBits = 8;
  // Accumulation buffer and the colour buffers drawn to / read from (src/core/engine_accum.cpp).
  // The context has one colour buffer (front left); GL_NONE turns colour writes / reads off.
  AccumBuffer accum;
  uint32_t drawBuffer = 0x0404, readBuffer = 0x0404;  // GL_FRONT as given to glDrawBuffer / glReadBuffer
  bool drawsColor() const { return drawBuffer != 0; }  // not GL_NONE

  // Address of pixel (x, glRow) in the colour buffer.
  uint8_t* colorAt(int x, int glRow) {
    const int row = yUp ? glRow : (height - 1 - glRow);
    return color + (static_cast<size_t>(row) * static_cast<size_t>(colorRowLength) + static_cast<size_t>(x)) * 4;
  }
  uint32_t* depthAt(int x, int glRow) {
    return depthStencil.data() + static_cast<size_t>(glRow) * static_cast<size_t>(width) + static_cast<size_t>(x);
  }
  bool valid() const { return color != nullptr && width > 0 && height > 0; }
};

}  // namespace fgl
