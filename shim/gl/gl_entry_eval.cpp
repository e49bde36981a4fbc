// gl* entry points of evaluators. The double forms convert their parameters to
// float first, as the reference does (its evaluator state is float).
#include <GL/gl.h>

#include "gl_current.hpp"

namespace {
float f(GLdouble x) { return static_cast<float>(x); }
}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) {
  FGL_CTX(glMap1f);
  ctx->map1(target, u1, u2, stride, order, points);
}
GLAPI void GLAPIENTRY glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble* points) {
  FGL_CTX(glMap1d);
  ctx->map1(target, f(u1), f(u2), stride, order, points);
}
GLAPI void GLAPIENTRY glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2,
                              GLint vstride, GLint vorder, const GLfloat* points) {
  FGL_CTX(glMap2f);
  ctx->map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}
GLAPI void GLAPIENTRY glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1,
                              GLdouble v2, GLint vstride, GLint vorder, const GLdouble* points) {
  FGL_CTX(glMap2d);
  ctx->map2(target, f(u1), f(u2), ustride, uorder, f(v1), f(v2), vstride, vorder, points);
}

GLAPI void GLAPIENTRY glGetMapfv(GLenum target, GLenum query, GLfloat* v) { FGL_CTX(glGetMapfv); ctx->getMap(target, query, v); }
GLAPI void GLAPIENTRY glGetMapdv(GLenum target, GLenum query, GLdouble* v) { FGL_CTX(glGetMapdv); ctx->getMap(target, query, v); }
GLAPI void GLAPIENTRY glGetMapiv(GLenum target, GLenum query, GLint* v) { FGL_CTX(glGetMapiv); ctx->getMap(target, query, v); }

GLAPI void GLAPIENTRY glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) { FGL_CTX(glMapGrid1f); ctx->mapGrid1(un, u1, u2); }
GLAPI void GLAPIENTRY glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) { FGL_CTX(glMapGrid1d); ctx->mapGrid1(un, f(u1), f(u2)); }
GLAPI void GLAPIENTRY glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  FGL_CTX(glMapGrid2f);
  ctx->mapGrid2(un, u1, u2, vn, v1, v2);
}
GLAPI void GLAPIENTRY glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2) {
  FGL_CTX(glMapGrid2d);
  ctx->mapGrid2(un, f(u1), f(u2), vn, f(v1), f(v2));
}

GLAPI void GLAPIENTRY glEvalCoord1f(GLfloat u) { FGL_CTX(glEvalCoord1f); ctx->evalCoord1(u); }
GLAPI void GLAPIENTRY glEvalCoord1d(GLdouble u) { FGL_CTX(glEvalCoord1d); ctx->evalCoord1(f(u)); }
// A null vector is ignored (the reference would crash).
GLAPI void GLAPIENTRY glEvalCoord1fv(const GLfloat* u) {
  FGL_CTX(glEvalCoord1fv);
  if (u) ctx->evalCoord1(u[0]);
}
GLAPI void GLAPIENTRY glEvalCoord1dv(const GLdouble* u) {
  FGL_CTX(glEvalCoord1dv);
  if (u) ctx->evalCoord1(f(u[0]));
}
GLAPI void GLAPIENTRY glEvalCoord2f(GLfloat u, GLfloat v) { FGL_CTX(glEvalCoord2f); ctx->evalCoord2(u, v); }
GLAPI void GLAPIENTRY glEvalCoord2d(GLdouble u, GLdouble v) { FGL_CTX(glEvalCoord2d); ctx->evalCoord2(f(u), f(v)); }
GLAPI void GLAPIENTRY glEvalCoord2fv(const GLfloat* u) {
  FGL_CTX(glEvalCoord2fv);
  if (u) ctx->evalCoord2(u[0], u[1]);
}
GLAPI void GLAPIENTRY glEvalCoord2dv(const GLdouble* u) {
  FGL_CTX(glEvalCoord2dv);
  if (u) ctx->evalCoord2(f(u[0]), f(u[1]));
}

GLAPI void GLAPIENTRY glEvalPoint1(GLint i) { FGL_CTX(glEvalPoint1); ctx->evalPoint1(i); }
GLAPI void GLAPIENTRY glEvalPoint2(GLint i, GLint j) { FGL_CTX(glEvalPoint2); ctx->evalPoint2(i, j); }
GLAPI void GLAPIENTRY glEvalMesh1(GLenum mode, GLint i1, GLint i2) { FGL_CTX(glEvalMesh1); ctx->evalMesh1(mode, i1, i2); }
GLAPI void GLAPIENTRY glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  FGL_CTX(glEvalMesh2);
  ctx->evalMesh2(mode, i1, i2, j1, j2);
}

}  // extern "C"
