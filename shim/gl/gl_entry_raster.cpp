// gl* entry points of the raster position and bitmaps.
#include <GL/gl.h>
#include <GL/glext.h>

#include "gl_convert.hpp"
#include "gl_current.hpp"

extern "C" {

#define FGL_RASTERPOS_FAMILY(suffix, T)                                                                   \
  GLAPI void GLAPIENTRY glRasterPos2##suffix(T x, T y) {                                                \
    FGL_CTX(glRasterPos2##suffix);                                                                      \
    ctx->rasterPos(float(x), float(y), 0.0f, 1.0f);                                                     \
  }                                                                                                     \
  GLAPI void GLAPIENTRY glRasterPos3##suffix(T x, T y, T z) {                                           \
    FGL_CTX(glRasterPos3##suffix);                                                                      \
    ctx->rasterPos(float(x), float(y), float(z), 1.0f);                                                 \
  }                                                                                                     \
  GLAPI void GLAPIENTRY glRasterPos4##suffix(T x, T y, T z, T w) {                                      \
    FGL_CTX(glRasterPos4##suffix);                                                                      \
    ctx->rasterPos(float(x), float(y), float(z), float(w));                                             \
  }                                                                                                     \
  GLAPI void GLAPIENTRY glRasterPos2##suffix##v(const T* v) {                                           \
    FGL_CTX(glRasterPos2##suffix##v);                                                                   \
    ctx->rasterPos(float(v[0]), float(v[1]), 0.0f, 1.0f);                                               \
  }                                                                                                     \
  GLAPI void GLAPIENTRY glRasterPos3##suffix##v(const T* v) {                                           \
    FGL_CTX(glRasterPos3##suffix##v);                                                                   \
    ctx->rasterPos(float(v[0]), float(v[1]), float(v[2]), 1.0f);                                        \
  }                                                                                                     \
  GLAPI void GLAPIENTRY glRasterPos4##suffix##v(const T* v) {                                           \
    FGL_CTX(glRasterPos4##suffix##v);                                                                   \
    ctx->rasterPos(float(v[0]), float(v[1]), float(v[2]), float(v[3]));                                 \
  }                                                                                                     \
  GLAPI void GLAPIENTRY glWindowPos2##suffix(T x, T y) {                                                \
    FGL_CTX(glWindowPos2##suffix);                                                                      \
    ctx->windowPos(float(x), float(y), 0.0f);                                                           \
  }                                                                                                     \
  GLAPI void GLAPIENTRY glWindowPos3##suffix(T x, T y, T z) {                                           \
    FGL_CTX(glWindowPos3##suffix);                                                                      \
    ctx->windowPos(float(x), float(y), float(z));                                                       \
  }                                                                                                     \
  GLAPI void GLAPIENTRY glWindowPos2##suffix##v(const T* v) {                                           \
    FGL_CTX(glWindowPos2##suffix##v);                                                                   \
    ctx->windowPos(float(v[0]), float(v[1]), 0.0f);                                                     \
  }                                                                                                     \
  GLAPI void GLAPIENTRY glWindowPos3##suffix##v(const T* v) {                                           \
    FGL_CTX(glWindowPos3##suffix##v);                                                                   \
    ctx->windowPos(float(v[0]), float(v[1]), float(v[2]));                                              \
  }
FGL_RASTERPOS_FAMILY(s, GLshort)
FGL_RASTERPOS_FAMILY(i, GLint)
FGL_RASTERPOS_FAMILY(f, GLfloat)
FGL_RASTERPOS_FAMILY(d, GLdouble)

GLAPI void GLAPIENTRY glBitmap(GLsizei width, GLsizei height, GLfloat xorig, GLfloat yorig, GLfloat xmove,
                               GLfloat ymove, const GLubyte* bitmap) {
  FGL_CTX(glBitmap);
  ctx->bitmap(width, height, xorig, yorig, xmove, ymove, bitmap);
}

GLAPI void GLAPIENTRY glPolygonStipple(const GLubyte* mask) { FGL_CTX(glPolygonStipple); ctx->polygonStipple(mask); }
GLAPI void GLAPIENTRY glGetPolygonStipple(GLubyte* mask) { FGL_CTX(glGetPolygonStipple); ctx->getPolygonStipple(mask); }

// ------------------------------------------------------------------ colour index (kept, no effect in RGBA)
#define FGL_INDEX_FAMILY(suffix, T)                                                             \
  GLAPI void GLAPIENTRY glIndex##suffix(T c) { FGL_CTX(glIndex##suffix); ctx->index(float(c)); } \
  GLAPI void GLAPIENTRY glIndex##suffix##v(const T* c) {                                        \
    FGL_CTX(glIndex##suffix##v);                                                                \
    if (c) ctx->index(float(*c));                                                               \
  }
FGL_INDEX_FAMILY(s, GLshort)
FGL_INDEX_FAMILY(i, GLint)
FGL_INDEX_FAMILY(f, GLfloat)
FGL_INDEX_FAMILY(d, GLdouble)
FGL_INDEX_FAMILY(ub, GLubyte)
GLAPI void GLAPIENTRY glClearIndex(GLfloat c) { FGL_CTX(glClearIndex); ctx->clearIndex(c); }
GLAPI void GLAPIENTRY glIndexMask(GLuint mask) { FGL_CTX(glIndexMask); ctx->indexMask(mask); }

// ------------------------------------------------------------------ fog
GLAPI void GLAPIENTRY glFogf(GLenum pname, GLfloat param) {
  FGL_CTX(glFogf);
  const float p[4] = {param, 0, 0, 0};
  ctx->fog(pname, p);
}
GLAPI void GLAPIENTRY glFogfv(GLenum pname, const GLfloat* params) {
  FGL_CTX(glFogfv);
  if (!params) return;
  float p[4] = {params[0], 0, 0, 0};
  if (pname == GL_FOG_COLOR)
    for (int c = 1; c < 4; ++c) p[c] = params[c];
  ctx->fog(pname, p);
}
GLAPI void GLAPIENTRY glFogi(GLenum pname, GLint param) {
  FGL_CTX(glFogi);
  const float p[4] = {static_cast<float>(param), 0, 0, 0};
  ctx->fog(pname, p);
}
GLAPI void GLAPIENTRY glFogiv(GLenum pname, const GLint* params) {
  FGL_CTX(glFogiv);
  if (!params) return;
  float p[4] = {static_cast<float>(params[0]), 0, 0, 0};
  if (pname == GL_FOG_COLOR)  // colours map the integer range to [-1, 1], as glColor4i does
    for (int c = 0; c < 4; ++c) p[c] = fgl::shim::intToFloat(params[c]);
  ctx->fog(pname, p);
}

}  // extern "C"
