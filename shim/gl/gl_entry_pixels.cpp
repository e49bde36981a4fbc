// gl* entry points of pixel rectangles: glDrawPixels, glCopyPixels, pixel
// transfer, pixel maps and zoom (glReadPixels and glPixelStore are in gl_entry_points.cpp).
#include <GL/gl.h>
#include <GL/glext.h>

#include "gl_current.hpp"

extern "C" {

GLAPI void GLAPIENTRY glDrawPixels(GLsizei width, GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
  FGL_CTX(glDrawPixels);
  ctx->drawPixels(width, height, format, type, pixels);
}

GLAPI void GLAPIENTRY glCopyPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum type) {
  FGL_CTX(glCopyPixels);
  ctx->copyPixels(x, y, width, height, type);
}

GLAPI void GLAPIENTRY glPixelTransferf(GLenum pname, GLfloat param) {
  FGL_CTX(glPixelTransferf);
  ctx->pixelTransfer(pname, param);
}

GLAPI void GLAPIENTRY glPixelTransferi(GLenum pname, GLint param) {
  FGL_CTX(glPixelTransferi);
  ctx->pixelTransfer(pname, static_cast<GLfloat>(param));
}

GLAPI void GLAPIENTRY glPixelZoom(GLfloat xfactor, GLfloat yfactor) {
  FGL_CTX(glPixelZoom);
  ctx->pixelZoom(xfactor, yfactor);
}

GLAPI void GLAPIENTRY glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat* values) {
  FGL_CTX(glPixelMapfv);
  ctx->pixelMap(map, mapsize, values);
}

GLAPI void GLAPIENTRY glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint* values) {
  FGL_CTX(glPixelMapuiv);
  ctx->pixelMap(map, mapsize, values);
}

GLAPI void GLAPIENTRY glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort* values) {
  FGL_CTX(glPixelMapusv);
  ctx->pixelMap(map, mapsize, values);
}

GLAPI void GLAPIENTRY glGetPixelMapfv(GLenum map, GLfloat* values) {
  FGL_CTX(glGetPixelMapfv);
  ctx->getPixelMap(map, values);
}

GLAPI void GLAPIENTRY glGetPixelMapuiv(GLenum map, GLuint* values) {
  FGL_CTX(glGetPixelMapuiv);
  ctx->getPixelMap(map, values);
}

GLAPI void GLAPIENTRY glGetPixelMapusv(GLenum map, GLushort* values) {
  FGL_CTX(glGetPixelMapusv);
  ctx->getPixelMap(map, values);
}

}  // extern "C"
