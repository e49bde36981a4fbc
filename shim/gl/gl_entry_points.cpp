// The gl* C ABI: each entry point converts its arguments the way the reference
// does and dispatches to the calling thread's current engine. Linked into both
// libGL.so.1 and libOSMesa.so.8 (the engine itself lives in libfixedgl.so, so
// both share one current context).
#include <GL/gl.h>

#include <cstdio>

#include "core/engine.hpp"
#include "core/query_convert.hpp"
#include "gl_convert.hpp"
#include "gl_current.hpp"

using fgl::Engine;
using namespace fgl::shim;

extern "C" {

// ------------------------------------------------------------------ vertices
#define FGL_VERTEX_FAMILY(suffix, T)                                                                        \
  GLAPI void GLAPIENTRY glVertex2##suffix(T x, T y) {                                                       \
    FGL_CTX(glVertex2##suffix);                                                                            \
    ctx->vertex(float(x), float(y), 0.0f, 1.0f);                                                            \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glVertex3##suffix(T x, T y, T z) {                                                  \
    FGL_CTX(glVertex3##suffix);                                                                            \
    ctx->vertex(float(x), float(y), float(z), 1.0f);                                                        \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glVertex4##suffix(T x, T y, T z, T w) {                                             \
    FGL_CTX(glVertex4##suffix);                                                                            \
    ctx->vertex(float(x), float(y), float(z), float(w));                                                    \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glVertex2##suffix##v(const T* v) {                                                  \
    FGL_CTX(glVertex2##suffix##v);                                                                         \
    ctx->vertex(float(v[0]), float(v[1]), 0.0f, 1.0f);                                                      \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glVertex3##suffix##v(const T* v) {                                                  \
    FGL_CTX(glVertex3##suffix##v);                                                                         \
    ctx->vertex(float(v[0]), float(v[1]), float(v[2]), 1.0f);                                               \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glVertex4##suffix##v(const T* v) {                                                  \
    FGL_CTX(glVertex4##suffix##v);                                                                         \
    ctx->vertex(float(v[0]), float(v[1]), float(v[2]), float(v[3]));                                        \
  }
FGL_VERTEX_FAMILY(s, GLshort)
FGL_VERTEX_FAMILY(i, GLint)
FGL_VERTEX_FAMILY(f, GLfloat)
FGL_VERTEX_FAMILY(d, GLdouble)

#define FGL_TEXCOORD_FAMILY(suffix, T)                                                                       \
  GLAPI void GLAPIENTRY glTexCoord1##suffix(T s) {                                                          \
    FGL_CTX(glTexCoord1##suffix);                                                                          \
    ctx->texCoord(float(s), 0.0f, 0.0f, 1.0f);                                                              \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glTexCoord2##suffix(T s, T t) {                                                     \
    FGL_CTX(glTexCoord2##suffix);                                                                          \
    ctx->texCoord(float(s), float(t), 0.0f, 1.0f);                                                          \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glTexCoord3##suffix(T s, T t, T r) {                                                \
    FGL_CTX(glTexCoord3##suffix);                                                                          \
    ctx->texCoord(float(s), float(t), float(r), 1.0f);                                                      \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glTexCoord4##suffix(T s, T t, T r, T q) {                                           \
    FGL_CTX(glTexCoord4##suffix);                                                                          \
    ctx->texCoord(float(s), float(t), float(r), float(q));                                                  \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glTexCoord1##suffix##v(const T* v) {                                                \
    FGL_CTX(glTexCoord1##suffix##v);                                                                       \
    ctx->texCoord(float(v[0]), 0.0f, 0.0f, 1.0f);                                                           \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glTexCoord2##suffix##v(const T* v) {                                                \
    FGL_CTX(glTexCoord2##suffix##v);                                                                       \
    ctx->texCoord(float(v[0]), float(v[1]), 0.0f, 1.0f);                                                    \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glTexCoord3##suffix##v(const T* v) {                                                \
    FGL_CTX(glTexCoord3##suffix##v);                                                                       \
    ctx->texCoord(float(v[0]), float(v[1]), float(v[2]), 1.0f);                                             \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glTexCoord4##suffix##v(const T* v) {                                                \
    FGL_CTX(glTexCoord4##suffix##v);                                                                       \
    ctx->texCoord(float(v[0]), float(v[1]), float(v[2]), float(v[3]));                                      \
  }
FGL_TEXCOORD_FAMILY(s, GLshort)
FGL_TEXCOORD_FAMILY(i, GLint)
FGL_TEXCOORD_FAMILY(f, GLfloat)
FGL_TEXCOORD_FAMILY(d, GLdouble)

// ------------------------------------------------------------------ colours
#define FGL_COLOR_FAMILY(suffix, T, CONV, ONE)                                                               \
  GLAPI void GLAPIENTRY glColor3##suffix(T r, T g, T b) {                                                   \
    FGL_CTX(glColor3##suffix);                                                                             \
    ctx->color(CONV(r), CONV(g), CONV(b), 1.0f);                                                            \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glColor4##suffix(T r, T g, T b, T a) {                                              \
    FGL_CTX(glColor4##suffix);                                                                             \
    ctx->color(CONV(r), CONV(g), CONV(b), CONV(a));                                                         \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glColor3##suffix##v(const T* v) {                                                   \
    FGL_CTX(glColor3##suffix##v);                                                                          \
    ctx->color(CONV(v[0]), CONV(v[1]), CONV(v[2]), 1.0f);                                                   \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glColor4##suffix##v(const T* v) {                                                   \
    FGL_CTX(glColor4##suffix##v);                                                                          \
    ctx->color(CONV(v[0]), CONV(v[1]), CONV(v[2]), CONV(v[3]));                                             \
  }
#define FGL_ASFLOAT(x) static_cast<float>(x)
FGL_COLOR_FAMILY(b, GLbyte, byteToFloat, 1)
FGL_COLOR_FAMILY(ub, GLubyte, ubyteToFloat, 1)
FGL_COLOR_FAMILY(s, GLshort, shortToFloat, 1)
FGL_COLOR_FAMILY(us, GLushort, ushortToFloat, 1)
FGL_COLOR_FAMILY(i, GLint, intToFloat, 1)
FGL_COLOR_FAMILY(ui, GLuint, uintToFloat, 1)
FGL_COLOR_FAMILY(f, GLfloat, FGL_ASFLOAT, 1)
FGL_COLOR_FAMILY(d, GLdouble, FGL_ASFLOAT, 1)

// ------------------------------------------------------------------ normals
#define FGL_NORMAL_FAMILY(suffix, T, CONV)                                                                   \
  GLAPI void GLAPIENTRY glNormal3##suffix(T x, T y, T z) {                                                  \
    FGL_CTX(glNormal3##suffix);                                                                            \
    ctx->normal(CONV(x), CONV(y), CONV(z));                                                                 \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glNormal3##suffix##v(const T* v) {                                                  \
    FGL_CTX(glNormal3##suffix##v);                                                                         \
    ctx->normal(CONV(v[0]), CONV(v[1]), CONV(v[2]));                                                        \
  }
FGL_NORMAL_FAMILY(b, GLbyte, byteToFloat)
FGL_NORMAL_FAMILY(s, GLshort, shortToFloat)
FGL_NORMAL_FAMILY(i, GLint, intToFloat)
FGL_NORMAL_FAMILY(f, GLfloat, FGL_ASFLOAT)
FGL_NORMAL_FAMILY(d, GLdouble, FGL_ASFLOAT)

#define FGL_RECT_FAMILY(suffix, T)                                                                           \
  GLAPI void GLAPIENTRY glRect##suffix(T x1, T y1, T x2, T y2) {                                            \
    FGL_CTX(glRect##suffix);                                                                               \
    ctx->rect(float(x1), float(y1), float(x2), float(y2));                                                  \
  }                                                                                                        \
  GLAPI void GLAPIENTRY glRect##suffix##v(const T* a, const T* b) {                                         \
    FGL_CTX(glRect##suffix##v);                                                                            \
    ctx->rect(float(a[0]), float(a[1]), float(b[0]), float(b[1]));                                          \
  }
FGL_RECT_FAMILY(s, GLshort)
FGL_RECT_FAMILY(i, GLint)
FGL_RECT_FAMILY(f, GLfloat)
FGL_RECT_FAMILY(d, GLdouble)

// The reference stores the flag as a float and treats only 1.0 as true.
GLAPI void GLAPIENTRY glEdgeFlag(GLboolean flag) { FGL_CTX(glEdgeFlag); ctx->edgeFlag(flag == 1); }
GLAPI void GLAPIENTRY glEdgeFlagv(const GLboolean* flag) { FGL_CTX(glEdgeFlagv); if (flag) ctx->edgeFlag(*flag == 1); }
GLAPI void GLAPIENTRY glBegin(GLenum mode) { FGL_CTX(glBegin); ctx->begin(mode); }
GLAPI void GLAPIENTRY glEnd(void) { FGL_CTX(glEnd); ctx->end(); }

// ------------------------------------------------------------------ arrays
GLAPI void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) { FGL_CTX(glVertexPointer); ctx->vertexPointer(size, type, stride, ptr); }
GLAPI void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const GLvoid* ptr) { FGL_CTX(glNormalPointer); ctx->normalPointer(type, stride, ptr); }
GLAPI void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) { FGL_CTX(glColorPointer); ctx->colorPointer(size, type, stride, ptr); }
GLAPI void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) { FGL_CTX(glTexCoordPointer); ctx->texCoordPointer(size, type, stride, ptr); }
GLAPI void GLAPIENTRY glEdgeFlagPointer(GLsizei stride, const GLvoid* ptr) { FGL_CTX(glEdgeFlagPointer); ctx->edgeFlagPointer(stride, ptr); }
GLAPI void GLAPIENTRY glIndexPointer(GLenum type, GLsizei stride, const GLvoid* ptr) { FGL_CTX(glIndexPointer); ctx->indexPointer(type, stride, ptr); }
GLAPI void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const GLvoid* ptr) { FGL_CTX(glInterleavedArrays); ctx->interleavedArrays(format, stride, ptr); }
GLAPI void GLAPIENTRY glEnableClientState(GLenum cap) { FGL_CTX(glEnableClientState); ctx->enableClientState(cap, true); }
GLAPI void GLAPIENTRY glDisableClientState(GLenum cap) { FGL_CTX(glDisableClientState); ctx->enableClientState(cap, false); }
GLAPI void GLAPIENTRY glArrayElement(GLint i) { FGL_CTX(glArrayElement); ctx->arrayElement(i); }
GLAPI void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) { FGL_CTX(glDrawArrays); ctx->drawArrays(mode, first, count); }
GLAPI void GLAPIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid* indices) { FGL_CTX(glDrawElements); ctx->drawElements(mode, count, type, indices); }
GLAPI void GLAPIENTRY glGetPointerv(GLenum pname, GLvoid** params) { FGL_CTX(glGetPointerv); ctx->getPointerv(pname, params); }

// ------------------------------------------------------------------ enables
GLAPI void GLAPIENTRY glEnable(GLenum cap) { FGL_CTX(glEnable); ctx->setEnabled(cap, true); }
GLAPI void GLAPIENTRY glDisable(GLenum cap) { FGL_CTX(glDisable); ctx->setEnabled(cap, false); }
GLAPI GLboolean GLAPIENTRY glIsEnabled(GLenum cap) { FGL_CTX_RET(glIsEnabled, GL_FALSE); return ctx->isEnabled(cap); }

// ------------------------------------------------------------------ transform
GLAPI void GLAPIENTRY glMatrixMode(GLenum mode) { FGL_CTX(glMatrixMode); ctx->matrixMode(mode); }
GLAPI void GLAPIENTRY glLoadIdentity(void) { FGL_CTX(glLoadIdentity); ctx->loadIdentity(); }
GLAPI void GLAPIENTRY glLoadMatrixf(const GLfloat* m) { FGL_CTX(glLoadMatrixf); ctx->loadMatrix(m); }
GLAPI void GLAPIENTRY glLoadMatrixd(const GLdouble* m) {
  FGL_CTX(glLoadMatrixd);
  if (!m) return;
  float f[16];
  for (int i = 0; i < 16; ++i) f[i] = static_cast<float>(m[i]);
  ctx->loadMatrix(f);
}
GLAPI void GLAPIENTRY glMultMatrixf(const GLfloat* m) { FGL_CTX(glMultMatrixf); ctx->multMatrix(m); }
GLAPI void GLAPIENTRY glMultMatrixd(const GLdouble* m) {
  FGL_CTX(glMultMatrixd);
  if (!m) return;
  float f[16];
  for (int i = 0; i < 16; ++i) f[i] = static_cast<float>(m[i]);
  ctx->multMatrix(f);
}
GLAPI void GLAPIENTRY glTranslatef(GLfloat x, GLfloat y, GLfloat z) { FGL_CTX(glTranslatef); ctx->translate(x, y, z); }
GLAPI void GLAPIENTRY glTranslated(GLdouble x, GLdouble y, GLdouble z) { FGL_CTX(glTranslated); ctx->translate(float(x), float(y), float(z)); }
GLAPI void GLAPIENTRY glRotatef(GLfloat a, GLfloat x, GLfloat y, GLfloat z) { FGL_CTX(glRotatef); ctx->rotate(a, x, y, z); }
GLAPI void GLAPIENTRY glRotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) { FGL_CTX(glRotated); ctx->rotate(float(a), float(x), float(y), float(z)); }
GLAPI void GLAPIENTRY glScalef(GLfloat x, GLfloat y, GLfloat z) { FGL_CTX(glScalef); ctx->scale(x, y, z); }
GLAPI void GLAPIENTRY glScaled(GLdouble x, GLdouble y, GLdouble z) { FGL_CTX(glScaled); ctx->scale(float(x), float(y), float(z)); }
GLAPI void GLAPIENTRY glFrustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) { FGL_CTX(glFrustum); ctx->frustum(l, r, b, t, n, f); }
GLAPI void GLAPIENTRY glOrtho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) { FGL_CTX(glOrtho); ctx->ortho(l, r, b, t, n, f); }
GLAPI void GLAPIENTRY glPushMatrix(void) { FGL_CTX(glPushMatrix); ctx->pushMatrix(); }
GLAPI void GLAPIENTRY glPopMatrix(void) { FGL_CTX(glPopMatrix); ctx->popMatrix(); }
GLAPI void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei w, GLsizei h) { FGL_CTX(glViewport); ctx->viewport(x, y, w, h); }
GLAPI void GLAPIENTRY glDepthRange(GLclampd n, GLclampd f) { FGL_CTX(glDepthRange); ctx->depthRange(n, f); }
GLAPI void GLAPIENTRY glClipPlane(GLenum plane, const GLdouble* eq) { FGL_CTX(glClipPlane); if (eq) ctx->clipPlane(plane, eq); }
GLAPI void GLAPIENTRY glGetClipPlane(GLenum plane, GLdouble* eq) { FGL_CTX(glGetClipPlane); if (eq) ctx->getClipPlane(plane, eq); }

// ------------------------------------------------------------------ lighting
GLAPI void GLAPIENTRY glLightf(GLenum l, GLenum p, GLfloat v) { FGL_CTX(glLightf); ctx->light(l, p, &v, false); }
GLAPI void GLAPIENTRY glLighti(GLenum l, GLenum p, GLint v) { FGL_CTX(glLighti); const float f = float(v); ctx->light(l, p, &f, false); }
GLAPI void GLAPIENTRY glLightfv(GLenum l, GLenum p, const GLfloat* v) { FGL_CTX(glLightfv); ctx->light(l, p, v, true); }
GLAPI void GLAPIENTRY glLightiv(GLenum l, GLenum p, const GLint* v) {
  FGL_CTX(glLightiv);
  if (!v) return;
  float f[4];
  const bool color = p == GL_AMBIENT || p == GL_DIFFUSE || p == GL_SPECULAR;
  const int n = (p == GL_POSITION || color) ? 4 : p == GL_SPOT_DIRECTION ? 3 : 1;
  for (int i = 0; i < n; ++i) f[i] = color ? intToFloat(v[i]) : float(v[i]);
  ctx->light(l, p, f, true);
}
GLAPI void GLAPIENTRY glLightModelf(GLenum p, GLfloat v) { FGL_CTX(glLightModelf); ctx->lightModel(p, &v, false); }
GLAPI void GLAPIENTRY glLightModeli(GLenum p, GLint v) { FGL_CTX(glLightModeli); const float f = float(v); ctx->lightModel(p, &f, false); }
GLAPI void GLAPIENTRY glLightModelfv(GLenum p, const GLfloat* v) { FGL_CTX(glLightModelfv); ctx->lightModel(p, v, true); }
GLAPI void GLAPIENTRY glLightModeliv(GLenum p, const GLint* v) {
  FGL_CTX(glLightModeliv);
  if (!v) return;
  float f[4] = {float(v[0]), 0, 0, 0};
  if (p == GL_LIGHT_MODEL_AMBIENT)
    for (int i = 0; i < 4; ++i) f[i] = intToFloat(v[i]);
  ctx->lightModel(p, f, true);
}
GLAPI void GLAPIENTRY glMaterialf(GLenum face, GLenum p, GLfloat v) { FGL_CTX(glMaterialf); ctx->material(face, p, &v, false); }
GLAPI void GLAPIENTRY glMateriali(GLenum face, GLenum p, GLint v) { FGL_CTX(glMateriali); const float f = float(v); ctx->material(face, p, &f, false); }
GLAPI void GLAPIENTRY glMaterialfv(GLenum face, GLenum p, const GLfloat* v) { FGL_CTX(glMaterialfv); ctx->material(face, p, v, true); }
GLAPI void GLAPIENTRY glMaterialiv(GLenum face, GLenum p, const GLint* v) {
  FGL_CTX(glMaterialiv);
  if (!v) return;
  // Reads only what the pname takes, as the reference does: an invalid pname
  // reads nothing (it used to read 4 ints) and the engine reports GL_INVALID_ENUM.
  float f[4] = {0, 0, 0, 0};
  switch (p) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION: case GL_AMBIENT_AND_DIFFUSE:
      for (int i = 0; i < 4; ++i) f[i] = intToFloat(v[i]);
      break;
    case GL_SHININESS: f[0] = float(v[0]); break;
    case GL_COLOR_INDEXES: for (int i = 0; i < 3; ++i) f[i] = float(v[i]); break;
    default: break;
  }
  ctx->material(face, p, f, true);
}
GLAPI void GLAPIENTRY glColorMaterial(GLenum face, GLenum mode) { FGL_CTX(glColorMaterial); ctx->colorMaterial(face, mode); }
GLAPI void GLAPIENTRY glShadeModel(GLenum mode) { FGL_CTX(glShadeModel); ctx->shadeModel(mode); }
GLAPI void GLAPIENTRY glGetLightfv(GLenum l, GLenum p, GLfloat* v) { FGL_CTX(glGetLightfv); if (v) ctx->getLight(l, p, v); }
GLAPI void GLAPIENTRY glGetLightiv(GLenum l, GLenum p, GLint* v) {
  FGL_CTX(glGetLightiv);
  if (!v) return;
  float f[4] = {0, 0, 0, 0};
  if (!ctx->getLight(l, p, f)) return;  // an error writes nothing
  const bool color = p == GL_AMBIENT || p == GL_DIFFUSE || p == GL_SPECULAR;
  const int n = (color || p == GL_POSITION) ? 4 : p == GL_SPOT_DIRECTION ? 3 : 1;
  for (int i = 0; i < n; ++i)
    v[i] = color ? fgl::queryconv::normalizedToInt(f[i]) : fgl::queryconv::truncateToInt(f[i]);
}
GLAPI void GLAPIENTRY glGetMaterialfv(GLenum face, GLenum p, GLfloat* v) { FGL_CTX(glGetMaterialfv); if (v) ctx->getMaterial(face, p, v); }
GLAPI void GLAPIENTRY glGetMaterialiv(GLenum face, GLenum p, GLint* v) {
  FGL_CTX(glGetMaterialiv);
  if (!v) return;
  float f[4] = {0, 0, 0, 0};
  if (!ctx->getMaterial(face, p, f)) return;  // an error writes nothing (an invalid pname wrote 4 ints)
  const int n = p == GL_SHININESS ? 1 : p == GL_COLOR_INDEXES ? 3 : 4;
  for (int i = 0; i < n; ++i)
    v[i] = n == 4 ? fgl::queryconv::normalizedToInt(f[i]) : fgl::queryconv::roundToInt(f[i]);
}

// ------------------------------------------------------------------ raster state
GLAPI void GLAPIENTRY glCullFace(GLenum mode) { FGL_CTX(glCullFace); ctx->cullFace(mode); }
GLAPI void GLAPIENTRY glFrontFace(GLenum mode) { FGL_CTX(glFrontFace); ctx->frontFace(mode); }
GLAPI void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode) { FGL_CTX(glPolygonMode); ctx->polygonMode(face, mode); }
GLAPI void GLAPIENTRY glPolygonOffset(GLfloat factor, GLfloat units) { FGL_CTX(glPolygonOffset); ctx->polygonOffset(factor, units); }
GLAPI void GLAPIENTRY glLineWidth(GLfloat w) { FGL_CTX(glLineWidth); ctx->lineWidth(w); }
GLAPI void GLAPIENTRY glLineStipple(GLint factor, GLushort pattern) { FGL_CTX(glLineStipple); ctx->lineStipple(factor, pattern); }
GLAPI void GLAPIENTRY glPointSize(GLfloat size) { FGL_CTX(glPointSize); ctx->pointSize(size); }
GLAPI void GLAPIENTRY glHint(GLenum target, GLenum mode) { FGL_CTX(glHint); ctx->hint(target, mode); }

// ------------------------------------------------------------------ fragments / framebuffer
GLAPI void GLAPIENTRY glScissor(GLint x, GLint y, GLsizei w, GLsizei h) { FGL_CTX(glScissor); ctx->scissor(x, y, w, h); }
GLAPI void GLAPIENTRY glDepthFunc(GLenum f) { FGL_CTX(glDepthFunc); ctx->depthFunc(f); }
GLAPI void GLAPIENTRY glDepthMask(GLboolean flag) { FGL_CTX(glDepthMask); ctx->depthMask(flag != GL_FALSE); }
GLAPI void GLAPIENTRY glClearDepth(GLclampd d) { FGL_CTX(glClearDepth); ctx->clearDepth(d); }
GLAPI void GLAPIENTRY glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) { FGL_CTX(glClearColor); ctx->clearColor(r, g, b, a); }
GLAPI void GLAPIENTRY glClearStencil(GLint s) { FGL_CTX(glClearStencil); ctx->clearStencil(s); }
GLAPI void GLAPIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) { FGL_CTX(glColorMask); ctx->colorMask(r != 0, g != 0, b != 0, a != 0); }
GLAPI void GLAPIENTRY glAlphaFunc(GLenum func, GLclampf ref) { FGL_CTX(glAlphaFunc); ctx->alphaFunc(func, ref); }
GLAPI void GLAPIENTRY glBlendFunc(GLenum s, GLenum d) { FGL_CTX(glBlendFunc); ctx->blendFunc(s, d); }
GLAPI void GLAPIENTRY glLogicOp(GLenum opcode) { FGL_CTX(glLogicOp); ctx->logicOp(opcode); }
GLAPI void GLAPIENTRY glStencilFunc(GLenum func, GLint ref, GLuint mask) { FGL_CTX(glStencilFunc); ctx->stencilFunc(func, ref, mask); }
GLAPI void GLAPIENTRY glStencilOp(GLenum f, GLenum zf, GLenum zp) { FGL_CTX(glStencilOp); ctx->stencilOp(f, zf, zp); }
GLAPI void GLAPIENTRY glStencilMask(GLuint mask) { FGL_CTX(glStencilMask); ctx->stencilMask(mask); }
GLAPI void GLAPIENTRY glClear(GLbitfield mask) { FGL_CTX(glClear); ctx->clear(mask); }
GLAPI void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum format, GLenum type, GLvoid* pixels) { FGL_CTX(glReadPixels); ctx->readPixels(x, y, w, h, format, type, pixels); }
GLAPI void GLAPIENTRY glPixelStorei(GLenum pname, GLint v) { FGL_CTX(glPixelStorei); ctx->pixelStore(pname, v); }
GLAPI void GLAPIENTRY glPixelStoref(GLenum pname, GLfloat v) { FGL_CTX(glPixelStoref); ctx->pixelStore(pname, fgl::queryconv::roundToInt(v)); }
GLAPI void GLAPIENTRY glFlush(void) { FGL_CTX(glFlush); ctx->flush(); }
GLAPI void GLAPIENTRY glFinish(void) { FGL_CTX(glFinish); ctx->finish(); }

// ------------------------------------------------------------------ queries
GLAPI GLenum GLAPIENTRY glGetError(void) { FGL_CTX_RET(glGetError, GL_NO_ERROR); return ctx->getError(); }
GLAPI void GLAPIENTRY glGetBooleanv(GLenum p, GLboolean* v) { FGL_CTX(glGetBooleanv); ctx->getBooleanv(p, v); }
GLAPI void GLAPIENTRY glGetIntegerv(GLenum p, GLint* v) { FGL_CTX(glGetIntegerv); ctx->getIntegerv(p, v); }
GLAPI void GLAPIENTRY glGetFloatv(GLenum p, GLfloat* v) { FGL_CTX(glGetFloatv); ctx->getFloatv(p, v); }
GLAPI void GLAPIENTRY glGetDoublev(GLenum p, GLdouble* v) { FGL_CTX(glGetDoublev); ctx->getDoublev(p, v); }
GLAPI const GLubyte* GLAPIENTRY glGetString(GLenum name) { FGL_CTX_RET(glGetString, nullptr); return ctx->getString(name); }

}  // extern "C"
