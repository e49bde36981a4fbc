// gl* entry points of selection and feedback.
#include <GL/gl.h>

#include "gl_current.hpp"

extern "C" {

GLAPI GLint GLAPIENTRY glRenderMode(GLenum mode) {
  FGL_CTX_RET(glRenderMode, 0);
  return ctx->renderMode(mode);
}

GLAPI void GLAPIENTRY glSelectBuffer(GLsizei size, GLuint* buffer) {
  FGL_CTX(glSelectBuffer);
  ctx->selectBuffer(size, buffer);
}

GLAPI void GLAPIENTRY glFeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  FGL_CTX(glFeedbackBuffer);
  ctx->feedbackBuffer(size, type, buffer);
}

GLAPI void GLAPIENTRY glInitNames(void) {
  FGL_CTX(glInitNames);
  ctx->initNames();
}

GLAPI void GLAPIENTRY glLoadName(GLuint name) {
  FGL_CTX(glLoadName);
  ctx->loadName(name);
}

GLAPI void GLAPIENTRY glPushName(GLuint name) {
  FGL_CTX(glPushName);
  ctx->pushName(name);
}

GLAPI void GLAPIENTRY glPopName(void) {
  FGL_CTX(glPopName);
  ctx->popName();
}

GLAPI void GLAPIENTRY glPassThrough(GLfloat token) {
  FGL_CTX(glPassThrough);
  ctx->passThrough(token);
}

}  // extern "C"
