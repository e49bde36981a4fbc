// glRenderMode, glSelectBuffer, glFeedbackBuffer, the name stack and
// glPassThrough, with the reference's rules (src/mesa/main/feedback.c): the
// name-stack commands are ignored outside GL_SELECT, glPassThrough outside
// GL_FEEDBACK; a hit record is written whenever the name stack changes.
#include "core/engine.hpp"

namespace fgl {

GLint Engine::renderMode(GLenum mode) {
  if (rejectInsideBeginEnd()) return 0;
  flushVertices();
  select::SelectFeedbackState& s = selectFeedback_;
  // Leaving the old mode happens before the new one is checked: an invalid
  // enum still ends the selection (hits written, buffer restarted, names emptied).
  GLint result = 0;
  switch (s.renderMode) {
    case GL_SELECT:
      s.writeHitRecord();
      result = s.selectCount > s.selectSize ? -1 : static_cast<GLint>(s.hits);
      s.selectCount = 0;
      s.hits = 0;
      s.resetNameStack();
      break;
    case GL_FEEDBACK:
      result = s.feedbackCount > s.feedbackSize ? -1 : static_cast<GLint>(s.feedbackCount);
      s.feedbackCount = 0;
      break;
    default:
      break;
  }
  switch (mode) {
    case GL_RENDER: break;
    // Without a buffer the reference records the error and enters the mode all the same.
    case GL_SELECT:
      if (s.selectSize == 0) recordError(GL_INVALID_OPERATION);
      break;
    case GL_FEEDBACK:
      if (s.feedbackSize == 0) recordError(GL_INVALID_OPERATION);
      break;
    default: recordError(GL_INVALID_ENUM); return 0;
  }
  s.renderMode = mode;
  return result;
}

void Engine::selectBuffer(GLsizei size, GLuint* buffer) {
  if (rejectInsideBeginEnd()) return;
  select::SelectFeedbackState& s = selectFeedback_;
  if (size < 0) return recordError(GL_INVALID_VALUE);
  if (s.renderMode == GL_SELECT) return recordError(GL_INVALID_OPERATION);
  flushVertices();
  // (A null buffer is accepted, as there; fixedgl then only counts what it would write.)
  s.selectBuffer = buffer;
  s.selectSize = static_cast<uint32_t>(size);
  s.selectCount = 0;
  s.hitFlag = false;
  s.hitMinZ = 1.0f;
  s.hitMaxZ = 0.0f;
}

void Engine::feedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  if (rejectInsideBeginEnd()) return;
  select::SelectFeedbackState& s = selectFeedback_;
  if (s.renderMode == GL_FEEDBACK) return recordError(GL_INVALID_OPERATION);
  if (size < 0) return recordError(GL_INVALID_VALUE);
  if (!buffer && size > 0) {
    recordError(GL_INVALID_VALUE);
    s.feedbackSize = 0;  // (the reference forgets the old size, keeps the old pointer)
    return;
  }
  switch (type) {
    case GL_2D: case GL_3D: case GL_3D_COLOR: case GL_3D_COLOR_TEXTURE: case GL_4D_COLOR_TEXTURE: break;
    default: return recordError(GL_INVALID_ENUM);
  }
  flushVertices();
  s.feedbackType = type;
  s.feedbackSize = static_cast<uint32_t>(size);
  s.feedbackBuffer = buffer;
  s.feedbackCount = 0;
}

void Engine::initNames() {
  FGL_COMPILED(initNames());
  if (rejectInsideBeginEnd()) return;
  if (selectFeedback_.renderMode != GL_SELECT) return;
  flushVertices();  // buffered primitives still hit under the old names
  selectFeedback_.writeHitRecord();
  selectFeedback_.resetNameStack();
}

void Engine::loadName(GLuint name) {
  FGL_COMPILED(loadName(name));
  if (rejectInsideBeginEnd()) return;
  select::SelectFeedbackState& s = selectFeedback_;
  if (s.renderMode != GL_SELECT) return;
  if (s.nameDepth == 0) return recordError(GL_INVALID_OPERATION);
  flushVertices();
  s.writeHitRecord();
  s.names[static_cast<size_t>(s.nameDepth - 1)] = name;
}

void Engine::pushName(GLuint name) {
  FGL_COMPILED(pushName(name));
  if (rejectInsideBeginEnd()) return;
  select::SelectFeedbackState& s = selectFeedback_;
  if (s.renderMode != GL_SELECT) return;
  if (s.nameDepth >= select::kMaxNameStackDepth) return recordError(GL_STACK_OVERFLOW);
  flushVertices();
  s.writeHitRecord();
  s.names[static_cast<size_t>(s.nameDepth++)] = name;
}

void Engine::popName() {
  FGL_COMPILED(popName());
  if (rejectInsideBeginEnd()) return;
  select::SelectFeedbackState& s = selectFeedback_;
  if (s.renderMode != GL_SELECT) return;
  if (s.nameDepth == 0) return recordError(GL_STACK_UNDERFLOW);
  flushVertices();
  s.writeHitRecord();
  --s.nameDepth;
}

void Engine::passThrough(float token) {
  FGL_COMPILED(passThrough(token));
  if (rejectInsideBeginEnd()) return;
  if (selectFeedback_.renderMode != GL_FEEDBACK) return;
  flushVertices();
  selectFeedback_.token(static_cast<float>(GL_PASS_THROUGH_TOKEN));
  selectFeedback_.token(token);
}

bool Engine::feedbackRasterPos(GLenum token) {
  select::SelectFeedbackState& s = selectFeedback_;
  if (s.renderMode == GL_RENDER) return false;
  if (s.renderMode == GL_FEEDBACK) {
    const CurrentAttribs& cur = st_.current;
    s.token(static_cast<float>(token));
    s.vertex(cur.rasterPos.data(), cur.rasterColor.data(), cur.rasterTexCoord.data());
  }
  return true;
}

void Engine::rasterPosHit() {
  if (selectFeedback_.renderMode == GL_SELECT && st_.current.rasterPosValid)
    selectFeedback_.hit(st_.current.rasterPos[2]);
}

void Engine::drawSelectFeedback(const DerivedState& d) {
  select::SelectFeedbackPipeline pipeline(d, fb_.height, selectFeedback_);
  for (const Prim& p : prims_) pipeline.draw(p.mode, processed_.data() + p.start, p.count);
}

}  // namespace fgl
