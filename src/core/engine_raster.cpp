// glRasterPos, glWindowPos and glBitmap.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "core/engine.hpp"
#include "pixels/bitmap.hpp"
#include "pixels/raster_pos.hpp"

namespace fgl {

void Engine::rasterPos(float x, float y, float z, float w) {
  FGL_COMPILED(rasterPos(x, y, z, w));
  if (rejectInsideBeginEnd()) return;
  flushVertices();
  touchAttribGroups(GL_CURRENT_BIT);
  const float obj[4] = {x, y, z, w};
  // (The reference validates its state here too: texgen's needs come from it.)
  computeRasterPos(st_, mode_, obj, validate().texcoords.needEye);
  rasterPosHit();  // selection (engine_select.cpp)
}

void Engine::windowPos(float x, float y, float z) {
  FGL_COMPILED(windowPos(x, y, z));
  if (rejectInsideBeginEnd()) return;
  flushVertices();
  touchAttribGroups(GL_CURRENT_BIT);
  windowRasterPos(st_, x, y, z);
  rasterPosHit();  // selection (engine_select.cpp)
}

void Engine::bitmap(GLsizei width, GLsizei height, float xorig, float yorig, float xmove, float ymove,
                    const GLubyte* bits) {
  if (compile_.active) {
    // The image is unpacked now, under the current unpack modes (a copy).
    const PixelStoreModes unpack = st_.unpack;
    std::shared_ptr<std::vector<uint8_t>> copy;
    if (width > 0 && height > 0 && bits) {
      const BitmapImage image(bits, width, height, unpack);
      copy = std::make_shared<std::vector<uint8_t>>(bits, bits + image.byteSize());
    }
    if (!recordCompiled([=](Engine& e) {
          e.bitmapUnpacked(width, height, xorig, yorig, xmove, ymove, copy ? copy->data() : nullptr, unpack);
        }))
      return;
  }
  bitmapUnpacked(width, height, xorig, yorig, xmove, ymove, bits, st_.unpack);
}

void Engine::bitmapUnpacked(GLsizei width, GLsizei height, float xorig, float yorig, float xmove, float ymove,
                            const GLubyte* bits, const PixelStoreModes& unpack) {
  if (rejectInsideBeginEnd()) return;
  flushVertices();
  if (width < 0 || height < 0) return recordError(GL_INVALID_VALUE);
  CurrentAttribs& cur = st_.current;
  if (!cur.rasterPosValid) return;
  // GL_SELECT / GL_FEEDBACK: a GL_BITMAP_TOKEN or nothing instead of drawing (engine_select.cpp).
  const bool rendering = !feedbackRasterPos(GL_BITMAP_TOKEN);
  if (rendering && width > 0 && height > 0 && bits && fb_.valid()) {
    // The reference truncates after a small bias (SGI's behaviour, for its conformance tests).
    const float epsilon = 0.0001f;
    const float fx = std::floor(cur.rasterPos[0] + epsilon - xorig);
    const float fy = std::floor(cur.rasterPos[1] + epsilon - yorig);
    if (std::isfinite(fx) && std::isfinite(fy) && std::fabs(fx) < 1e9f && std::fabs(fy) < 1e9f) {
      const BitmapImage image(bits, width, height, unpack);
      const int x = static_cast<int>(fx), y = static_cast<int>(fy);
      bitmapCache_.validated(validate());
      if (!bitmapCache_.add(image, width, height, x, y, cur.rasterColor, cur.rasterPos[2])) {
        flushBitmapCache();
        if (!bitmapCache_.add(image, width, height, x, y, cur.rasterColor, cur.rasterPos[2])) {
          const DerivedState& d = validate();  // too big for the cache: drawn at once
          if (!d.drawsNothing) drawBitmap(image, width, height, x, y, cur.rasterColor, cur.rasterPos[2], d, fb_);
        }
      }
    }
  }
  cur.rasterPos[0] = cur.rasterPos[0] + xmove;
  cur.rasterPos[1] = cur.rasterPos[1] + ymove;
  touchAttribGroups(GL_CURRENT_BIT);
}

namespace {

// A 32x32 GL_BITMAP pattern as stipple rows (bit 31 = x 0) under the unpack modes.
std::array<uint32_t, 32> unpackStipple(const GLubyte* mask, const PixelStoreModes& unpack) {
  const BitmapImage image(mask, 32, 32, unpack);
  std::array<uint32_t, 32> rows{};
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i)
      if (image.bit(i, j)) rows[static_cast<size_t>(j)] |= 0x80000000u >> i;
  return rows;
}

}  // namespace

void Engine::polygonStipple(const GLubyte* mask) {
  if (!mask) {
    if (compile_.active)
      recordCompiled([](Engine&) {});  // a no-op that still ends the node
    else
      rejectInsideBeginEnd();
    return;
  }
  // Unpacked now (a list keeps the rows), under the current unpack modes.
  setPolygonStippleRows(unpackStipple(mask, st_.unpack));
}

void Engine::setPolygonStippleRows(const std::array<uint32_t, 32>& rows) {
  if (compile_.active && !recordCompiled([rows](Engine& e) { e.setPolygonStippleRows(rows); })) return;
  if (rejectInsideBeginEnd()) return;
  beforeStateChange();
  touchAttribGroups(GL_POLYGON_STIPPLE_BIT);
  st_.raster.polygonStipple = rows;
}

void Engine::getPolygonStipple(GLubyte* mask) {
  if (rejectInsideBeginEnd() || !mask) return;
  // Packed as a 32x32 GL_BITMAP image under the pack modes.
  const PixelStoreModes& p = st_.pack;
  const int rowBits = p.rowLength > 0 ? p.rowLength : 32;
  const int align = std::max(1, p.alignment);
  const int stride = ((rowBits + 7) / 8 + align - 1) / align * align;
  for (int j = 0; j < 32; ++j) {
    for (int i = 0; i < 32; ++i) {
      const int bitIndex = p.skipPixels + i;
      GLubyte& byte = mask[static_cast<size_t>(j + p.skipRows) * static_cast<size_t>(stride) + static_cast<size_t>(bitIndex / 8)];
      const int shift = p.lsbFirst ? bitIndex % 8 : 7 - bitIndex % 8;
      const bool on = (st_.raster.polygonStipple[static_cast<size_t>(j)] << i) & 0x80000000u;
      byte = static_cast<GLubyte>(on ? byte | (1u << shift) : byte & ~(1u << shift));
    }
  }
}

void Engine::updatePolygonStipple() {
  const bool reference = mode_ == Mode::Reference;
  if (!stippleUploaded_ || st_.raster.polygonStipple != uploadedStipple_ || !reference) {
    uploadedStipple_ = st_.raster.polygonStipple;
    stippleUploaded_ = true;
    const int height = fb_.height;
    for (int i = 0; i < 32; ++i)
      stippleRows_[static_cast<size_t>(i)] = uploadedStipple_[static_cast<size_t>((height - 1 - i) & 31)];
  }
  const bool on = st_.trackedCaps.enabled[static_cast<size_t>(TrackedCaps::indexOf(GL_POLYGON_STIPPLE))];
  derived_.polygonStipple = on ? stippleRows_.data() : nullptr;
}

void Engine::flushBitmapCache() {
  if (bitmapCache_.empty()) return;
  bitmapCache_.flush(fb_);
}

}  // namespace fgl
