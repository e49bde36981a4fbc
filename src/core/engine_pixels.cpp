// Framebuffer operations and pixel rectangles: glClear, glReadPixels,
// glPixelStore, glDrawPixels, glCopyPixels, glPixelTransfer, glPixelMap,
// glPixelZoom (the image conversions are in pixels/pixel_transfer.cpp, the
// reference's textured-quad rasterisation in pixels/draw_pixels.cpp).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/engine.hpp"
#include "lighting/reference_math.hpp"
#include "pixels/draw_pixels.hpp"
#include "pixels/pixel_transfer.hpp"

namespace fgl {
namespace {

bool isPackedType(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV: case GL_UNSIGNED_INT_8_8_8_8:
    case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
      return true;
    default: return false;
  }
}

int typeBytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_HALF_FLOAT: return 2;
    default: return 4;
  }
}

int componentCount(GLenum format) {
  switch (format) {
    case GL_RGBA: case GL_BGRA: case GL_ABGR_EXT: return 4;
    case GL_RGB: case GL_BGR: return 3;
    case GL_LUMINANCE_ALPHA: return 2;
    default: return 1;
  }
}

// One unorm8 colour component as the reference converts it without transfer
// operations (integer rescaling for the integer types; x / 255 in float otherwise).
void storeByteComponent(GLenum type, uint8_t x, uint8_t* dst, bool swap) {
  auto put = [&](auto v) {
    uint8_t b[sizeof(v)];
    std::memcpy(b, &v, sizeof(v));
    if (swap) std::reverse(b, b + sizeof(v));
    std::memcpy(dst, b, sizeof(v));
  };
  const uint32_t u = x;
  switch (type) {
    case GL_UNSIGNED_BYTE: *dst = x; break;
    case GL_BYTE: *dst = static_cast<uint8_t>((u * 127u + 127u) / 255u); break;
    case GL_UNSIGNED_SHORT: put(static_cast<uint16_t>(u * 257u)); break;
    case GL_SHORT: put(static_cast<int16_t>(u * 128u + (u >> 1))); break;
    case GL_UNSIGNED_INT: put(static_cast<uint32_t>(u * 16843009u)); break;
    case GL_INT: put(static_cast<int32_t>(u * 8421504u + (u >> 1))); break;
    default: put(static_cast<float>(x) * (1.0f / 255.0f)); break;
  }
}

// Reads the framebuffer's colour at (x, y) as float RGBA (unorm8 / 255).
void colorAsFloat(Framebuffer& fb, int x, int y, float* out) {
  const uint8_t* p = fb.colorAt(x, y);
  for (int c = 0; c < 4; ++c) out[c] = static_cast<float>(p[c]) * (1.0f / 255.0f);
}

bool colorFormat(GLenum format) { return format != GL_DEPTH_COMPONENT && format != GL_STENCIL_INDEX; }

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
  if (selectFeedback_.renderMode != GL_RENDER) return;  // selection and feedback: the reference clears only in GL_RENDER
  int x0 = 0, y0 = 0, x1 = fb_.width - 1, y1 = fb_.height - 1;  // GL rows
  if (st_.scissor.enabled) {
    x0 = std::max(x0, st_.scissor.x);
    y0 = std::max(y0, st_.scissor.y);
    // Clamped at -1 before narrowing: x = INT_MIN with width 0 must not wrap to INT_MAX.
    x1 = static_cast<int>(std::max<int64_t>(std::min<int64_t>(x1, int64_t(st_.scissor.x) + st_.scissor.width - 1), -1));
    y1 = static_cast<int>(std::max<int64_t>(std::min<int64_t>(y1, int64_t(st_.scissor.y) + st_.scissor.height - 1), -1));
  }
  if (x0 > x1 || y0 > y1) return;
  if (mask & GL_ACCUM_BUFFER_BIT) clearAccumBuffer({x0, y0, x1 + 1, y1 + 1});  // accumulation buffer (engine_accum.cpp)
  if ((mask & GL_COLOR_BUFFER_BIT) && fb_.drawsColor()) {  // not glDrawBuffer(GL_NONE)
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
  if (w < 0 || h < 0) return recordError(GL_INVALID_VALUE);
  // The reference's order: the buffer to read, the format/type pair, then whether the source exists.
  if ((colorFormat(format) && fb_.readBuffer == 0) || (format == GL_DEPTH_COMPONENT && !fb_.hasDepth) ||
      (format == GL_STENCIL_INDEX && !fb_.hasStencil))
    return recordError(GL_INVALID_OPERATION);
  if (const GLenum err = pix::checkFormatType(format, type, false); err != GL_NO_ERROR) return recordError(err);
  if (format == GL_COLOR_INDEX) return recordError(GL_INVALID_OPERATION);  // no index buffer in an RGBA context
  if (!pixels || w == 0 || h == 0 || !fb_.valid()) return;
  // Clip to the framebuffer; the pixels outside stay untouched in client memory.
  const int64_t cx0 = std::max<int64_t>(x, 0), cy0 = std::max<int64_t>(y, 0);
  const int64_t cx1 = std::min<int64_t>(int64_t(x) + w, fb_.width), cy1 = std::min<int64_t>(int64_t(y) + h, fb_.height);
  if (cx0 >= cx1 || cy0 >= cy1) return;
  const int cw = static_cast<int>(cx1 - cx0), ch = static_cast<int>(cy1 - cy0);
  PixelStoreModes pk = st_.pack;
  if (pk.rowLength == 0) pk.rowLength = w;
  pk.skipPixels += static_cast<int>(cx0 - x);
  pk.skipRows += static_cast<int>(cy0 - y);
  const pix::PixelTransferState& tr = st_.pixelTransfer;
  const int px0 = static_cast<int>(cx0), py0 = static_cast<int>(cy0);

  if (format == GL_DEPTH_COMPONENT) {
    const bool scaleBias = tr.depthScale != 1.0f || tr.depthBias != 0.0f;
    if (type == GL_UNSIGNED_INT && !scaleBias && !pk.swapBytes) {  // the reference's integer fast path
      std::vector<uint32_t> z(size_t(cw) * size_t(ch));
      for (int j = 0; j < ch; ++j)
        for (int i = 0; i < cw; ++i) {
          const uint32_t z24 = *fb_.depthAt(px0 + i, py0 + j) & 0x00ffffffu;
          z[size_t(j) * size_t(cw) + size_t(i)] = (z24 << 8) | (z24 >> 16);
        }
      const size_t rowBytes = pix::rowStride(w, format, type, pk);
      auto* base = static_cast<uint8_t*>(pixels) + size_t(pk.skipRows) * rowBytes + size_t(pk.skipPixels) * 4;
      for (int j = 0; j < ch; ++j) std::memcpy(base + size_t(j) * rowBytes, &z[size_t(j) * size_t(cw)], size_t(cw) * 4);
      return;
    }
    // The general path: z24 to float in double, then scale/bias and the type's (truncating) conversion.
    std::vector<float> d(size_t(cw) * size_t(ch));
    for (int j = 0; j < ch; ++j)
      for (int i = 0; i < cw; ++i)
        d[size_t(j) * size_t(cw) + size_t(i)] =
            static_cast<float>((*fb_.depthAt(px0 + i, py0 + j) & 0x00ffffffu) * (1.0 / 16777215.0));
    GLenum err;
    pix::packDepth(cw, ch, d.data(), type, pk, tr, pixels, &err);
    return;
  }
  if (format == GL_STENCIL_INDEX) {
    std::vector<uint32_t> s(size_t(cw) * size_t(ch));
    for (int j = 0; j < ch; ++j)
      for (int i = 0; i < cw; ++i) s[size_t(j) * size_t(cw) + size_t(i)] = *fb_.depthAt(px0 + i, py0 + j) >> 24;
    GLenum err;
    pix::packStencil(cw, ch, s.data(), type, pk, tr, pixels, &err);
    return;
  }
  const bool luminance = format == GL_LUMINANCE || format == GL_LUMINANCE_ALPHA;
  if (tr.colorTransferActive() || luminance || type == GL_HALF_FLOAT) {
    // Through float RGBA, as the reference does with transfer operations or luminance.
    std::vector<float> rgba(size_t(cw) * size_t(ch) * 4);
    for (int j = 0; j < ch; ++j)
      for (int i = 0; i < cw; ++i) colorAsFloat(fb_, px0 + i, py0 + j, &rgba[(size_t(j) * size_t(cw) + size_t(i)) * 4]);
    GLenum err;
    pix::packColor(cw, ch, rgba.data(), format, type, pk, tr, pixels, &err);
    return;
  }
  // Direct conversion from unorm8, the reference's integer rescaling.
  static const int kOrder[][4] = {{0, 1, 2, 3}, {2, 1, 0, 3}, {3, 2, 1, 0}};
  const int* order = format == GL_BGRA || format == GL_BGR ? kOrder[1] : format == GL_ABGR_EXT ? kOrder[2] : kOrder[0];
  int single = -1;
  if (format == GL_RED) single = 0;
  if (format == GL_GREEN) single = 1;
  if (format == GL_BLUE) single = 2;
  if (format == GL_ALPHA) single = 3;
  const int comps = componentCount(format);
  const size_t rowBytes = pix::rowStride(w, format, type, pk);
  const size_t pixelBytes =
      isPackedType(type) ? size_t(pix::packedTypeBytes(type)) : size_t(comps) * size_t(typeBytes(type));
  auto* base = static_cast<uint8_t*>(pixels) + size_t(pk.skipRows) * rowBytes + size_t(pk.skipPixels) * pixelBytes;
  for (int j = 0; j < ch; ++j)
    for (int i = 0; i < cw; ++i) {
      const uint8_t* src = fb_.colorAt(px0 + i, py0 + j);
      uint8_t* dst = base + size_t(j) * rowBytes + size_t(i) * pixelBytes;
      if (isPackedType(type)) {
        uint8_t v[4];
        for (int c = 0; c < comps; ++c) v[c] = src[order[c]];
        uint32_t packed = pix::packFromUnorm8(type, v);
        if (pixelBytes == 1) {
          *dst = static_cast<uint8_t>(packed);
        } else if (pixelBytes == 2) {
          uint16_t p16 = static_cast<uint16_t>(packed);
          if (pk.swapBytes) p16 = __builtin_bswap16(p16);
          std::memcpy(dst, &p16, 2);
        } else {
          if (pk.swapBytes) packed = __builtin_bswap32(packed);
          std::memcpy(dst, &packed, 4);
        }
        continue;
      }
      for (int c = 0; c < comps; ++c) {
        const uint8_t v = single >= 0 ? src[single] : src[order[c]];
        storeByteComponent(type, v, dst + size_t(c) * size_t(typeBytes(type)), pk.swapBytes);
      }
    }
}

// --- glDrawPixels / glCopyPixels -----------------------------------------------------------

void Engine::drawBounds(int& x0, int& y0, int& x1, int& y1) const {
  x0 = 0;
  y0 = 0;
  x1 = fb_.width;
  y1 = fb_.height;
  if (st_.scissor.enabled) {
    x0 = static_cast<int>(std::clamp<int64_t>(st_.scissor.x, 0, fb_.width));
    y0 = static_cast<int>(std::clamp<int64_t>(st_.scissor.y, 0, fb_.height));
    x1 = static_cast<int>(std::clamp<int64_t>(int64_t(st_.scissor.x) + st_.scissor.width, x0, fb_.width));
    y1 = static_cast<int>(std::clamp<int64_t>(int64_t(st_.scissor.y) + st_.scissor.height, y0, fb_.height));
  }
}

void Engine::drawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const void* pixels) {
  if (compile_.active) {
    // The reference copies the image out of client memory at compile time, with the unpack modes of that moment.
    std::vector<uint8_t> copy;
    if (pixels && width > 0 && height > 0 && pix::checkFormatType(format, type, true) == GL_NO_ERROR) {
      const size_t bytes = pix::imageByteSize(width, height, format, type, st_.unpack);
      copy.assign(static_cast<const uint8_t*>(pixels), static_cast<const uint8_t*>(pixels) + bytes);
    }
    const PixelStoreModes unpack = st_.unpack;
    const bool hadPixels = pixels != nullptr;
    if (!recordCompiled([=](Engine& e) {
          e.drawPixelsUnpacked(width, height, format, type, hadPixels ? copy.data() : nullptr, unpack);
        }))
      return;
  }
  drawPixelsUnpacked(width, height, format, type, pixels, st_.unpack);
}

void Engine::drawPixelsUnpacked(GLsizei width, GLsizei height, GLenum format, GLenum type, const void* pixels,
                                const PixelStoreModes& unpackIn) {
  if (rejectInsideBeginEnd()) return;
  flushVertices();
  if (width < 0 || height < 0) return recordError(GL_INVALID_VALUE);
  if (const GLenum err = pix::checkFormatType(format, type, true); err != GL_NO_ERROR) return recordError(err);
  if ((format == GL_DEPTH_COMPONENT && !fb_.hasDepth) || (format == GL_STENCIL_INDEX && !fb_.hasStencil))
    return recordError(GL_INVALID_OPERATION);
  const CurrentAttribs& cur = st_.current;
  if (!cur.rasterPosValid || width == 0 || height == 0) return;
  flushBitmapCache();
  if (!fb_.valid() || !pixels) return;
  // The reference rounds the raster position (lroundf: halves away from zero).
  int x = static_cast<int>(std::lround(cur.rasterPos[0]));
  int y = static_cast<int>(std::lround(cur.rasterPos[1]));
  PixelStoreModes unpack = unpackIn;
  int w = width, h = height;
  if (st_.zoomX == 1.0f && st_.zoomY == 1.0f) {
    // Unzoomed images are clipped to the drawable region first (skipping the clipped texels).
    int bx0, by0, bx1, by1;
    drawBounds(bx0, by0, bx1, by1);
    if (unpack.rowLength == 0) unpack.rowLength = w;
    if (x < bx0) {
      unpack.skipPixels += bx0 - x;
      w -= bx0 - x;
      x = bx0;
    }
    if (int64_t(x) + w > bx1) w -= static_cast<int>(int64_t(x) + w - bx1);
    if (y < by0) {
      unpack.skipRows += by0 - y;
      h -= by0 - y;
      y = by0;
    }
    if (int64_t(y) + h > by1) h -= static_cast<int>(int64_t(y) + h - by1);
    if (w <= 0 || h <= 0) return;
  }
  const DerivedState& d = validate();
  if (d.drawsNothing && format != GL_STENCIL_INDEX) return;
  pix::ImageQuad quad;
  quad.x = x;
  quad.y = y;
  quad.width = w;
  quad.height = h;
  quad.zoomX = st_.zoomX;
  quad.zoomY = st_.zoomY;
  quad.z = cur.rasterPos[2];
  const pix::PixelTransferState& tr = st_.pixelTransfer;
  if (format == GL_DEPTH_COMPONENT) {
    std::vector<float> depth;
    if (!pix::depthTexelsFromImage(w, h, type, pixels, unpack, tr, depth)) return;
    pix::drawDepthImage(quad, depth, d.fragment, cur.rasterColor, fb_, d.specialisedKernels);
    return;
  }
  if (format == GL_STENCIL_INDEX) {
    std::vector<uint32_t> stencil;
    if (!pix::stencilTexelsFromImage(w, h, type, pixels, unpack, tr, stencil)) return;
    pix::drawStencilImage(quad, stencil, d.fragment, st_.stencil.writeMask, fb_);
    return;
  }
  std::vector<float> texels;
  GLenum err = GL_NO_ERROR;
  if (!pix::colorTexelsFromImage(w, h, format, type, pixels, unpack, tr, texels, &err)) return;
  if (format != GL_COLOR_INDEX) pix::shaderColorTransfer(tr, texels, w, h);  // indices skip scale/bias and maps
  const Vec4 texCoord{cur.texCoord[0], cur.texCoord[1], cur.texCoord[2], cur.texCoord[3]};
  pix::drawColorImage(quad, texels, d.fragment, texCoord, fb_, d.specialisedKernels);
}

bool Engine::blitCopyPixels(GLint srcX, GLint srcY, GLsizei width, GLsizei height, GLint dstX, GLint dstY,
                            GLenum type) {
  // The reference copies with a plain blit (no fragment operations, not even the write masks)
  // when nothing could change the pixels on the way, and the regions do not overlap.
  if (st_.zoomX != 1.0f || st_.zoomY != 1.0f) return false;
  // The blit also needs the destination format to be renderable as a colour
  // target (st_cb_drawpixels.c blit_copy_pixels): llvmpipe's depth/stencil
  // formats are not, so depth and stencil copies always take the quad path.
  if (type != GL_COLOR) return false;
  {
    const bool stencilChanges = st_.stencil.testEnabled && (st_.stencil.failOp != GL_KEEP ||
                                                            st_.stencil.depthFailOp != GL_KEEP ||
                                                            st_.stencil.passOp != GL_KEEP);
    if (st_.pixelTransfer.colorTransferActive() || st_.color.blendEnabled || st_.color.alphaTestEnabled ||
        (isEnabled(GL_COLOR_LOGIC_OP) && st_.color.logicOp != GL_COPY) ||
        (st_.depth.testEnabled && !(st_.depth.func == GL_ALWAYS && !st_.depth.writeMask)) || isEnabled(GL_FOG) ||
        stencilChanges)
      return false;
  }
  // Clip the source to the framebuffer, then the destination to the drawable region.
  int64_t rx = srcX, ry = srcY, rw = width, rh = height, skipX = 0, skipY = 0;
  if (rx < 0) { skipX = -rx; rw += rx; rx = 0; }
  if (rx + rw > fb_.width) rw -= rx + rw - fb_.width;
  if (ry < 0) { skipY = -ry; rh += ry; ry = 0; }
  if (ry + rh > fb_.height) rh -= ry + rh - fb_.height;
  if (rw <= 0 || rh <= 0) return true;
  int64_t dx = int64_t(dstX) + skipX, dy = int64_t(dstY) + skipY, dskipX = skipX, dskipY = skipY;
  int bx0, by0, bx1, by1;
  drawBounds(bx0, by0, bx1, by1);
  if (dx < bx0) { dskipX += bx0 - dx; rw -= bx0 - dx; dx = bx0; }
  if (dx + rw > bx1) rw -= dx + rw - bx1;
  if (dy < by0) { dskipY += by0 - dy; rh -= by0 - dy; dy = by0; }
  if (dy + rh > by1) rh -= dy + rh - by1;
  if (rw <= 0 || rh <= 0) return true;
  rx = rx - skipX + dskipX;
  ry = ry - skipY + dskipY;
  const bool overlap = rx < dx + rw && dx < rx + rw && ry < dy + rh && dy < ry + rh;
  if (overlap) return false;
  for (int64_t j = 0; j < rh; ++j)
    for (int64_t i = 0; i < rw; ++i) {
      const int sx = int(rx + i), sy = int(ry + j), tx = int(dx + i), ty = int(dy + j);
      if (type == GL_COLOR) {
        std::memcpy(fb_.colorAt(tx, ty), fb_.colorAt(sx, sy), 4);
      } else {
        const uint32_t keep = type == GL_DEPTH ? 0xff000000u : type == GL_STENCIL ? 0x00ffffffu : 0u;
        uint32_t* t = fb_.depthAt(tx, ty);
        *t = (*t & keep) | (*fb_.depthAt(sx, sy) & ~keep);
      }
    }
  return true;
}

void Engine::copyPixels(GLint srcX, GLint srcY, GLsizei width, GLsizei height, GLenum type) {
  FGL_COMPILED(copyPixels(srcX, srcY, width, height, type));
  if (rejectInsideBeginEnd()) return;
  flushVertices();
  if (width < 0 || height < 0) return recordError(GL_INVALID_VALUE);
  if (type != GL_COLOR && type != GL_DEPTH && type != GL_STENCIL && type != GL_DEPTH_STENCIL)
    return recordError(GL_INVALID_ENUM);
  const bool needsDepth = type == GL_DEPTH || type == GL_DEPTH_STENCIL;
  const bool needsStencil = type == GL_STENCIL || type == GL_DEPTH_STENCIL;
  if ((needsDepth && !fb_.hasDepth) || (needsStencil && !fb_.hasStencil) ||
      (type == GL_COLOR && (fb_.readBuffer == 0 || !fb_.drawsColor())))
    return recordError(GL_INVALID_OPERATION);
  const CurrentAttribs& cur = st_.current;
  if (!cur.rasterPosValid || width == 0 || height == 0) return;
  flushBitmapCache();
  if (!fb_.valid()) return;
  const int dstX = static_cast<int>(std::lround(cur.rasterPos[0]));
  const int dstY = static_cast<int>(std::lround(cur.rasterPos[1]));
  if (type == GL_DEPTH_STENCIL && !(st_.zoomX == 1.0f && st_.zoomY == 1.0f)) {
    // Not taken apart by the reference either when it can export stencil; drawn as two passes here.
    copyPixels(srcX, srcY, width, height, GL_STENCIL);
    copyPixels(srcX, srcY, width, height, GL_DEPTH);
    return;
  }
  const DerivedState& d = validate();
  if (blitCopyPixels(srcX, srcY, width, height, dstX, dstY, type)) return;
  // Otherwise the source goes into a texture (top row first) and is drawn as glDrawPixels draws.
  const int64_t rx0 = std::max<int64_t>(srcX, 0), ry0 = std::max<int64_t>(srcY, 0);
  const int64_t rx1 = std::min<int64_t>(int64_t(srcX) + width, fb_.width);
  const int64_t ry1 = std::min<int64_t>(int64_t(srcY) + height, fb_.height);
  if (rx0 >= rx1 || ry0 >= ry1) return;
  pix::ImageQuad quad;
  quad.x = dstX;
  quad.y = dstY;
  quad.width = width;
  quad.height = height;
  quad.zoomX = st_.zoomX;
  quad.zoomY = st_.zoomY;
  quad.z = cur.rasterPos[2];
  quad.invertTex = true;
  const size_t n = size_t(width) * size_t(height);
  // Texel (i, r) of the copy is source pixel (srcX + i, srcY + height - 1 - r); unread texels stay 0.
  auto forEachSource = [&](auto&& fn) {
    for (int64_t sy = ry0; sy < ry1; ++sy)
      for (int64_t sx = rx0; sx < rx1; ++sx)
        fn(size_t(int64_t(srcY) + height - 1 - sy) * size_t(width) + size_t(sx - srcX), int(sx), int(sy));
  };
  if (type == GL_COLOR) {
    if (d.drawsNothing) return;
    std::vector<float> texels(n * 4, 0.0f);
    forEachSource([&](size_t k, int sx, int sy) { colorAsFloat(fb_, sx, sy, &texels[k * 4]); });
    pix::shaderColorTransfer(st_.pixelTransfer, texels, width, height);
    const Vec4 texCoord{cur.texCoord[0], cur.texCoord[1], cur.texCoord[2], cur.texCoord[3]};
    pix::drawColorImage(quad, texels, d.fragment, texCoord, fb_, d.specialisedKernels);
    return;
  }
  if (type == GL_DEPTH) {
    if (d.drawsNothing) return;
    std::vector<float> depth(n, 0.0f);
    forEachSource([&](size_t k, int sx, int sy) {
      depth[k] = static_cast<float>(*fb_.depthAt(sx, sy) & 0x00ffffffu) * (1.0f / 16777215.0f);
    });
    // The quad's colour is the current colour, not the raster colour.
    const Vec4 color{cur.color[0], cur.color[1], cur.color[2], cur.color[3]};
    pix::drawDepthImage(quad, depth, d.fragment, color, fb_, d.specialisedKernels);
    return;
  }
  std::vector<uint32_t> stencil(n, 0u);
  forEachSource([&](size_t k, int sx, int sy) { stencil[k] = *fb_.depthAt(sx, sy) >> 24; });
  pix::drawStencilImage(quad, stencil, d.fragment, st_.stencil.writeMask, fb_);
}

// --- pixel transfer state --------------------------------------------------------------------

void Engine::pixelTransfer(GLenum pname, float param) {
  FGL_COMPILED(pixelTransfer(pname, param));
  if (rejectInsideBeginEnd()) return;
  pix::PixelTransferState& t = st_.pixelTransfer;
  // The reference converts integer parameters with a C cast and ignores a call that changes nothing.
  auto setFlag = [&](bool& field) {
    if (field == (param != 0.0f)) return;
    beforeStateChange();
    touchAttribGroups(GL_PIXEL_MODE_BIT);
    field = param != 0.0f;
  };
  auto setInt = [&](int& field) {
    const int v = param >= -2147483648.0f && param < 2147483648.0f ? static_cast<int>(param) : INT32_MIN;
    if (field == v) return;
    beforeStateChange();
    touchAttribGroups(GL_PIXEL_MODE_BIT);
    field = v;
  };
  auto setFloat = [&](float& field) {
    if (field == param) return;
    beforeStateChange();
    touchAttribGroups(GL_PIXEL_MODE_BIT);
    field = param;
  };
  switch (pname) {
    case GL_MAP_COLOR: return setFlag(t.mapColor);
    case GL_MAP_STENCIL: return setFlag(t.mapStencil);
    case GL_INDEX_SHIFT: return setInt(t.indexShift);
    case GL_INDEX_OFFSET: return setInt(t.indexOffset);
    case GL_RED_SCALE: return setFloat(t.scale[0]);
    case GL_GREEN_SCALE: return setFloat(t.scale[1]);
    case GL_BLUE_SCALE: return setFloat(t.scale[2]);
    case GL_ALPHA_SCALE: return setFloat(t.scale[3]);
    case GL_RED_BIAS: return setFloat(t.bias[0]);
    case GL_GREEN_BIAS: return setFloat(t.bias[1]);
    case GL_BLUE_BIAS: return setFloat(t.bias[2]);
    case GL_ALPHA_BIAS: return setFloat(t.bias[3]);
    case GL_DEPTH_SCALE: return setFloat(t.depthScale);
    case GL_DEPTH_BIAS: return setFloat(t.depthBias);
    default: return recordError(GL_INVALID_ENUM);
  }
}

void Engine::pixelZoom(float x, float y) {
  FGL_COMPILED(pixelZoom(x, y));
  if (rejectInsideBeginEnd()) return;
  if (st_.zoomX == x && st_.zoomY == y) return;
  beforeStateChange();
  touchAttribGroups(GL_PIXEL_MODE_BIT);
  st_.zoomX = x;
  st_.zoomY = y;
}

void Engine::pixelMap(GLenum map, GLsizei size, const float* values) {
  if (compile_.active) {
    std::vector<float> copy;
    if (values && size > 0) copy.assign(values, values + std::min(size, pix::kMaxPixelMapTable));
    if (!recordCompiled([map, size, copy](Engine& e) { e.pixelMapConverted(map, size, copy.data()); })) return;
  }
  pixelMapConverted(map, size, values);
}

void Engine::pixelMap(GLenum map, GLsizei size, const GLuint* values) {
  // Converted before the size check, as the reference's display-list path does (at most a full table).
  std::vector<float> f;
  if (values && size > 0) {
    const bool plain = map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S;
    for (int i = 0; i < std::min(size, pix::kMaxPixelMapTable); ++i)
      f.push_back(plain ? static_cast<float>(values[i]) : static_cast<float>(values[i] * (1.0f / 4294967295.0)));
  }
  pixelMap(map, size, values ? f.data() : nullptr);
}

void Engine::pixelMap(GLenum map, GLsizei size, const GLushort* values) {
  std::vector<float> f;
  if (values && size > 0) {
    const bool plain = map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S;
    for (int i = 0; i < std::min(size, pix::kMaxPixelMapTable); ++i)
      f.push_back(plain ? static_cast<float>(values[i]) : static_cast<float>(values[i]) * (1.0f / 65535.0f));
  }
  pixelMap(map, size, values ? f.data() : nullptr);
}

void Engine::pixelMapConverted(GLenum map, GLsizei size, const float* values) {
  if (rejectInsideBeginEnd()) return;
  if (size < 1 || size > pix::kMaxPixelMapTable) return recordError(GL_INVALID_VALUE);
  // The reference's power-of-two rule covers S_TO_S and the I_TO_R/G/B/A maps, not I_TO_I.
  if (map >= GL_PIXEL_MAP_S_TO_S && map <= GL_PIXEL_MAP_I_TO_A && (size & (size - 1)) != 0)
    return recordError(GL_INVALID_VALUE);
  const int index = pix::pixelMapIndex(map);
  if (index < 0) return recordError(GL_INVALID_ENUM);
  beforeStateChange();
  if (!values) return;
  pix::PixelMap& m = st_.pixelTransfer.maps[size_t(index)];
  m.size = size;
  for (int i = 0; i < size; ++i) {
    const float v = values[i];
    m.values[size_t(i)] = map == GL_PIXEL_MAP_S_TO_S ? std::round(v) : map == GL_PIXEL_MAP_I_TO_I ? v : std::clamp(v, 0.0f, 1.0f);
  }
}

void Engine::getPixelMap(GLenum map, GLfloat* values) {
  if (rejectInsideBeginEnd()) return;
  const int index = pix::pixelMapIndex(map);
  if (index < 0) return recordError(GL_INVALID_ENUM);
  if (!values) return;
  const pix::PixelMap& m = st_.pixelTransfer.maps[size_t(index)];
  std::copy_n(m.values.begin(), m.size, values);
}

void Engine::getPixelMap(GLenum map, GLuint* values) {
  if (rejectInsideBeginEnd()) return;
  const int index = pix::pixelMapIndex(map);
  if (index < 0) return recordError(GL_INVALID_ENUM);
  if (!values) return;
  const pix::PixelMap& m = st_.pixelTransfer.maps[size_t(index)];
  for (int i = 0; i < m.size; ++i) {
    const float v = m.values[size_t(i)];
    if (map == GL_PIXEL_MAP_S_TO_S) {
      std::memcpy(&values[i], &v, 4);  // the reference copies the stored floats' bits here
      continue;
    }
    // (GLuint)(v * 4294967295.0) as x86-64 converts: through a 64-bit integer, keeping the low bits.
    const double dv = static_cast<double>(v) * 4294967295.0;
    const int64_t wide = dv >= -9.2e18 && dv < 9.2e18 ? static_cast<int64_t>(dv) : INT64_MIN;
    values[i] = static_cast<GLuint>(static_cast<uint64_t>(wide));
  }
}

void Engine::getPixelMap(GLenum map, GLushort* values) {
  if (rejectInsideBeginEnd()) return;
  const int index = pix::pixelMapIndex(map);
  if (index < 0) return recordError(GL_INVALID_ENUM);
  if (!values) return;
  const pix::PixelMap& m = st_.pixelTransfer.maps[size_t(index)];
  for (int i = 0; i < m.size; ++i) {
    const float v = m.values[size_t(i)];
    if (map == GL_PIXEL_MAP_I_TO_I || map == GL_PIXEL_MAP_S_TO_S)
      values[i] = static_cast<GLushort>(std::clamp(v, 0.0f, 65535.0f));
    else
      values[i] = static_cast<GLushort>(std::lrint(v * 65535.0f));
  }
}

}  // namespace fgl
