// gl* entry points of texture objects, parameters, environment, texgen and
// images, with the reference's argument conversions (Mesa texenv.c, texgen.c,
// texparam.c entry points).
#include <GL/gl.h>
#include <GL/glext.h>

#include "gl_convert.hpp"
#include "gl_current.hpp"

namespace {

using Call = fgl::Engine::ParamCall;

// glTexEnv*: scalar pnames pass params[0] and zeros; the colour its 4 values.
void texEnvFloats(fgl::Engine* ctx, GLenum target, GLenum pname, const GLfloat* v) {
  if (!v) return;
  GLfloat p[4] = {v[0], 0, 0, 0};
  if (pname == GL_TEXTURE_ENV_COLOR)
    for (int k = 1; k < 4; ++k) p[k] = v[k];
  ctx->texEnv(target, pname, p);
}

// glTexGen*: the mode passes one value, the planes four.
template <class T>
void texGenVector(fgl::Engine* ctx, GLenum coord, GLenum pname, const T* v) {
  if (!v) return;
  GLfloat p[4] = {static_cast<GLfloat>(v[0]), 0, 0, 0};
  if (pname != GL_TEXTURE_GEN_MODE)
    for (int k = 1; k < 4; ++k) p[k] = static_cast<GLfloat>(v[k]);
  ctx->texGen(coord, pname, p);
}

}  // namespace

extern "C" {

// ------------------------------------------------------------------ objects
GLAPI void GLAPIENTRY glGenTextures(GLsizei n, GLuint* textures) { FGL_CTX(glGenTextures); ctx->genTextures(n, textures); }
GLAPI void GLAPIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
  FGL_CTX(glDeleteTextures);
  ctx->deleteTextures(n, textures);
}
GLAPI void GLAPIENTRY glBindTexture(GLenum target, GLuint texture) { FGL_CTX(glBindTexture); ctx->bindTexture(target, texture); }
GLAPI GLboolean GLAPIENTRY glIsTexture(GLuint texture) {
  FGL_CTX_RET(glIsTexture, GL_FALSE);
  return ctx->isTexture(texture);
}
GLAPI void GLAPIENTRY glPrioritizeTextures(GLsizei n, const GLuint* textures, const GLclampf* priorities) {
  FGL_CTX(glPrioritizeTextures);
  ctx->prioritizeTextures(n, textures, priorities);
}
GLAPI GLboolean GLAPIENTRY glAreTexturesResident(GLsizei n, const GLuint* textures, GLboolean* residences) {
  FGL_CTX_RET(glAreTexturesResident, GL_FALSE);
  return ctx->areTexturesResident(n, textures, residences);
}

// ------------------------------------------------------------------ parameters
GLAPI void GLAPIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  FGL_CTX(glTexParameterf);
  ctx->texParameter(target, pname, Call::F, &param, nullptr);
}
GLAPI void GLAPIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  FGL_CTX(glTexParameterfv);
  if (params) ctx->texParameter(target, pname, Call::Fv, params, nullptr);
}
GLAPI void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
  FGL_CTX(glTexParameteri);
  ctx->texParameter(target, pname, Call::I, nullptr, &param);
}
GLAPI void GLAPIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  FGL_CTX(glTexParameteriv);
  if (params) ctx->texParameter(target, pname, Call::Iv, nullptr, params);
}
GLAPI void GLAPIENTRY glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  FGL_CTX(glGetTexParameterfv);
  if (params) ctx->getTexParameter(target, pname, params, nullptr);
}
GLAPI void GLAPIENTRY glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  FGL_CTX(glGetTexParameteriv);
  if (params) ctx->getTexParameter(target, pname, nullptr, params);
}
GLAPI void GLAPIENTRY glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* params) {
  FGL_CTX(glGetTexLevelParameterfv);
  if (params) ctx->getTexLevelParameter(target, level, pname, params, nullptr);
}
GLAPI void GLAPIENTRY glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
  FGL_CTX(glGetTexLevelParameteriv);
  if (params) ctx->getTexLevelParameter(target, level, pname, nullptr, params);
}

// ------------------------------------------------------------------ environment
GLAPI void GLAPIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  FGL_CTX(glTexEnvf);
  const GLfloat p[4] = {param, 0, 0, 0};
  ctx->texEnv(target, pname, p);
}
GLAPI void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
  FGL_CTX(glTexEnvi);
  const GLfloat p[4] = {static_cast<GLfloat>(param), 0, 0, 0};
  ctx->texEnv(target, pname, p);
}
GLAPI void GLAPIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  FGL_CTX(glTexEnvfv);
  texEnvFloats(ctx, target, pname, params);
}
GLAPI void GLAPIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  FGL_CTX(glTexEnviv);
  if (!params) return;
  GLfloat p[4] = {static_cast<GLfloat>(params[0]), 0, 0, 0};
  if (pname == GL_TEXTURE_ENV_COLOR)
    for (int k = 0; k < 4; ++k) p[k] = fgl::shim::intToFloat(params[k]);
  ctx->texEnv(target, pname, p);
}
GLAPI void GLAPIENTRY glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  FGL_CTX(glGetTexEnvfv);
  if (params) ctx->getTexEnv(target, pname, params, nullptr);
}
GLAPI void GLAPIENTRY glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  FGL_CTX(glGetTexEnviv);
  if (params) ctx->getTexEnv(target, pname, nullptr, params);
}

// ------------------------------------------------------------------ texgen
GLAPI void GLAPIENTRY glTexGenf(GLenum coord, GLenum pname, GLfloat param) {
  FGL_CTX(glTexGenf);
  const GLfloat p[4] = {param, 0, 0, 0};
  ctx->texGen(coord, pname, p);
}
GLAPI void GLAPIENTRY glTexGend(GLenum coord, GLenum pname, GLdouble param) {
  FGL_CTX(glTexGend);
  const GLfloat p[4] = {static_cast<GLfloat>(param), 0, 0, 0};
  ctx->texGen(coord, pname, p);
}
GLAPI void GLAPIENTRY glTexGeni(GLenum coord, GLenum pname, GLint param) {
  FGL_CTX(glTexGeni);
  const GLfloat p[4] = {static_cast<GLfloat>(param), 0, 0, 0};
  ctx->texGen(coord, pname, p);
}
GLAPI void GLAPIENTRY glTexGenfv(GLenum coord, GLenum pname, const GLfloat* params) {
  FGL_CTX(glTexGenfv);
  texGenVector(ctx, coord, pname, params);
}
GLAPI void GLAPIENTRY glTexGendv(GLenum coord, GLenum pname, const GLdouble* params) {
  FGL_CTX(glTexGendv);
  texGenVector(ctx, coord, pname, params);
}
GLAPI void GLAPIENTRY glTexGeniv(GLenum coord, GLenum pname, const GLint* params) {
  FGL_CTX(glTexGeniv);
  texGenVector(ctx, coord, pname, params);
}
GLAPI void GLAPIENTRY glGetTexGendv(GLenum coord, GLenum pname, GLdouble* params) {
  FGL_CTX(glGetTexGendv);
  if (params) ctx->getTexGen(coord, pname, params, nullptr, nullptr);
}
GLAPI void GLAPIENTRY glGetTexGenfv(GLenum coord, GLenum pname, GLfloat* params) {
  FGL_CTX(glGetTexGenfv);
  if (params) ctx->getTexGen(coord, pname, nullptr, params, nullptr);
}
GLAPI void GLAPIENTRY glGetTexGeniv(GLenum coord, GLenum pname, GLint* params) {
  FGL_CTX(glGetTexGeniv);
  if (params) ctx->getTexGen(coord, pname, nullptr, nullptr, params);
}

// ------------------------------------------------------------------ images
GLAPI void GLAPIENTRY glTexImage1D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLint border,
                                   GLenum format, GLenum type, const GLvoid* pixels) {
  FGL_CTX(glTexImage1D);
  ctx->texImage(1, target, level, internalFormat, width, 1, border, format, type, pixels);
}
GLAPI void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
                                   GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  FGL_CTX(glTexImage2D);
  ctx->texImage(2, target, level, internalFormat, width, height, border, format, type, pixels);
}
GLAPI void GLAPIENTRY glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format,
                                      GLenum type, const GLvoid* pixels) {
  FGL_CTX(glTexSubImage1D);
  ctx->texSubImage(1, target, level, xoffset, 0, width, 1, format, type, pixels);
}
GLAPI void GLAPIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                                      GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
  FGL_CTX(glTexSubImage2D);
  ctx->texSubImage(2, target, level, xoffset, yoffset, width, height, format, type, pixels);
}
GLAPI void GLAPIENTRY glCopyTexImage1D(GLenum target, GLint level, GLenum internalFormat, GLint x, GLint y,
                                       GLsizei width, GLint border) {
  FGL_CTX(glCopyTexImage1D);
  ctx->copyTexImage(1, target, level, internalFormat, x, y, width, 1, border);
}
GLAPI void GLAPIENTRY glCopyTexImage2D(GLenum target, GLint level, GLenum internalFormat, GLint x, GLint y,
                                       GLsizei width, GLsizei height, GLint border) {
  FGL_CTX(glCopyTexImage2D);
  ctx->copyTexImage(2, target, level, internalFormat, x, y, width, height, border);
}
GLAPI void GLAPIENTRY glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y,
                                          GLsizei width) {
  FGL_CTX(glCopyTexSubImage1D);
  ctx->copyTexSubImage(1, target, level, xoffset, 0, x, y, width, 1);
}
GLAPI void GLAPIENTRY glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                                          GLsizei width, GLsizei height) {
  FGL_CTX(glCopyTexSubImage2D);
  ctx->copyTexSubImage(2, target, level, xoffset, yoffset, x, y, width, height);
}
GLAPI void GLAPIENTRY glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, GLvoid* pixels) {
  FGL_CTX(glGetTexImage);
  ctx->getTexImage(target, level, format, type, pixels);
}

}  // extern "C"
