// gl* entry points of the accumulation buffer and of the draw and read buffers.
#include <GL/gl.h>

#include "gl_current.hpp"

extern "C" {

GLAPI void GLAPIENTRY glAccum(GLenum op, GLfloat value) {
  FGL_CTX(glAccum);
  ctx->accum(op, value);
}

GLAPI void GLAPIENTRY glClearAccum(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  FGL_CTX(glClearAccum);
  ctx->clearAccum(red, green, blue, alpha);
}

GLAPI void GLAPIENTRY glDrawBuffer(GLenum mode) {
  FGL_CTX(glDrawBuffer);
  ctx->drawBuffer(mode);
}

GLAPI void GLAPIENTRY glReadBuffer(GLenum mode) {
  FGL_CTX(glReadBuffer);
  ctx->readBuffer(mode);
}

}  // extern "C"
