// glAccum, glClearAccum, glDrawBuffer, glReadBuffer with the reference's errors.
//
// The context is what the reference's OSMesa context is: one single-buffered,
// mono colour buffer (front left), no aux buffers, and an accumulation buffer
// only when one was asked for. So GL_BACK names the front buffer (a
// single-buffered drawable has no other), and names of buffers the drawable
// lacks (right, aux, colour attachments) are GL_INVALID_OPERATION.
#include <algorithm>

#include "core/engine.hpp"

namespace fgl {
namespace {

constexpr GLenum kColorAttachment0 = 0x8CE0, kColorAttachment31 = 0x8CFF;

// Buffer names of a window-system drawable, by the colour buffers they name.
enum BufferBits : unsigned { kFrontLeft = 1, kBackLeft = 2, kFrontRight = 4, kBackRight = 8, kNonexistent = 16 };
constexpr unsigned kNotABuffer = ~0u;
constexpr unsigned kSupported = kFrontLeft;  // single-buffered, mono

// A single-buffered drawable's GL_BACK* names are its front buffers.
GLenum backToFront(GLenum buffer) {
  switch (buffer) {
    case GL_BACK: return GL_FRONT;
    case GL_BACK_LEFT: return GL_FRONT_LEFT;
    case GL_BACK_RIGHT: return GL_FRONT_RIGHT;
    default: return buffer;
  }
}

bool isAuxOrAttachment(GLenum buffer) {
  return (buffer >= GL_AUX0 && buffer <= GL_AUX3) || (buffer >= kColorAttachment0 && buffer <= kColorAttachment31);
}

// glDrawBuffer: the set of buffers a name draws to.
unsigned drawBufferBits(GLenum buffer) {
  if (isAuxOrAttachment(buffer)) return kNonexistent;
  switch (backToFront(buffer)) {
    case GL_FRONT: return kFrontLeft | kFrontRight;
    case GL_RIGHT: return kFrontRight | kBackRight;
    case GL_FRONT_RIGHT: return kFrontRight;
    case GL_FRONT_AND_BACK: return kFrontLeft | kBackLeft | kFrontRight | kBackRight;
    case GL_LEFT: return kFrontLeft | kBackLeft;
    case GL_FRONT_LEFT: return kFrontLeft;
    default: return kNotABuffer;
  }
}

// glReadBuffer: the one buffer a name reads (a name of several reads its first).
unsigned readBufferBit(GLenum buffer) {
  if (isAuxOrAttachment(buffer)) return kNonexistent;
  switch (backToFront(buffer)) {
    case GL_FRONT: case GL_LEFT: case GL_FRONT_LEFT: case GL_FRONT_AND_BACK: return kFrontLeft;
    case GL_RIGHT: case GL_FRONT_RIGHT: return kFrontRight;
    default: return kNotABuffer;
  }
}

}  // namespace

void Engine::accum(GLenum op, float value) {
  FGL_COMPILED(accum(op, value));
  if (rejectInsideBeginEnd()) return;
  flushVertices();
  flushBitmapCache();
  if (op != GL_ACCUM && op != GL_LOAD && op != GL_RETURN && op != GL_MULT && op != GL_ADD)
    return recordError(GL_INVALID_ENUM);
  if (!fb_.accum.present()) return recordError(GL_INVALID_OPERATION);
  if (!fb_.valid()) return;
  fb_.accum.fit(fb_.width, fb_.height);
  AccumRect box{0, 0, fb_.width, fb_.height};
  if (st_.scissor.enabled) {
    // In 64 bits: x + width may pass INT_MAX.
    box.x0 = static_cast<int>(std::clamp<int64_t>(st_.scissor.x, 0, fb_.width));
    box.y0 = static_cast<int>(std::clamp<int64_t>(st_.scissor.y, 0, fb_.height));
    box.x1 = static_cast<int>(std::clamp<int64_t>(int64_t(st_.scissor.x) + st_.scissor.width, 0, fb_.width));
    box.y1 = static_cast<int>(std::clamp<int64_t>(int64_t(st_.scissor.y) + st_.scissor.height, 0, fb_.height));
  }
  if (box.empty()) return;
  // The reference skips the operations that leave the buffer as it is; it reads the
  // colour buffer named by glReadBuffer and writes the one named by glDrawBuffer.
  switch (op) {
    case GL_ADD:
      if (value != 0.0f) accum::addOrMultiply(fb_.accum, box, value, true);
      return;
    case GL_MULT:
      if (value != 1.0f) accum::addOrMultiply(fb_.accum, box, value, false);
      return;
    case GL_ACCUM:
      if (value != 0.0f && fb_.readBuffer != GL_NONE) accum::loadOrAccumulate(fb_.accum, fb_, box, value, false);
      return;
    case GL_LOAD:
      if (fb_.readBuffer != GL_NONE) accum::loadOrAccumulate(fb_.accum, fb_, box, value, true);
      return;
    default:  // GL_RETURN
      if (fb_.drawsColor()) accum::returnToColor(fb_.accum, fb_, box, value, st_.color.writeMask);
      return;
  }
}

void Engine::clearAccum(float r, float g, float b, float a) {
  FGL_COMPILED(clearAccum(r, g, b, a));
  FGL_TOUCH(accumClear_, GL_ACCUM_BUFFER_BIT);
  if (rejectInsideBeginEnd()) return;
  // No flush of buffered vertices: the reference does none here (a flush would
  // split merged glBegin/glEnd blocks), and only glClear reads the value.
  const float c[4] = {r, g, b, a};
  for (size_t i = 0; i < 4; ++i) {
    // The reference's CLAMP (x > min ? (x > max ? max : x) : min): a NaN becomes -1.
    const float v = c[i] > -1.0f ? (c[i] > 1.0f ? 1.0f : c[i]) : -1.0f;
    accumClear_[i] = v;
  }
}

void Engine::clearAccumBuffer(const AccumRect& box) {
  if (!fb_.accum.present() || box.empty()) return;
  fb_.accum.fit(fb_.width, fb_.height);
  accum::clear(fb_.accum, box, accumClear_);
}

void Engine::drawBuffer(GLenum buffer) {
  FGL_COMPILED(drawBuffer(buffer));
  if (rejectInsideBeginEnd()) return;
  // The reference flushes and counts the colour group as changed before it checks the name.
  flushVertices();
  touchAttribGroups(GL_COLOR_BUFFER_BIT);
  if (buffer != GL_NONE) {
    const unsigned bits = drawBufferBits(buffer);
    if (bits == kNotABuffer) return recordError(GL_INVALID_ENUM);
    if (!(bits & kSupported)) return recordError(GL_INVALID_OPERATION);
  }
  beforeStateChange();
  fb_.drawBuffer = buffer;  // kept as given (GL_BACK reads back as GL_BACK)
}

void Engine::readBuffer(GLenum buffer) {
  FGL_COMPILED(readBuffer(buffer));
  if (rejectInsideBeginEnd()) return;
  flushVertices();
  touchAttribGroups(GL_PIXEL_MODE_BIT);
  if (buffer != GL_NONE) {
    const unsigned bit = readBufferBit(buffer);
    if (bit == kNotABuffer) return recordError(GL_INVALID_ENUM);
    if (!(bit & kSupported)) return recordError(GL_INVALID_OPERATION);
  }
  fb_.readBuffer = buffer;
}

void Engine::pushBufferAttrib() { bufferAttribStack_.push_back({accumClear_, fb_.drawBuffer, fb_.readBuffer}); }

void Engine::popBufferAttrib(GLbitfield restoredGroups) {
  if (bufferAttribStack_.empty()) return;
  const BufferAttrib saved = bufferAttribStack_.back();
  bufferAttribStack_.pop_back();
  // The reference restores these through the GL calls themselves.
  if (restoredGroups & GL_ACCUM_BUFFER_BIT)
    clearAccum(saved.accumClear[0], saved.accumClear[1], saved.accumClear[2], saved.accumClear[3]);
  if ((restoredGroups & GL_COLOR_BUFFER_BIT) && saved.drawBuffer != fb_.drawBuffer) drawBuffer(saved.drawBuffer);
  if (restoredGroups & GL_PIXEL_MODE_BIT) readBuffer(saved.readBuffer);
}

}  // namespace fgl
