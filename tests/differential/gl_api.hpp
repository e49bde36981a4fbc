// A table of GL / OSMesa entry points loaded from one libOSMesa.so.8, so a test
// can drive the real Mesa and fixedgl side by side in one process (each library
// is dlopen'ed RTLD_LOCAL: their gl* symbols never meet).
#pragma once

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <string>

#define FGL_DIFF_GL_FUNCTIONS(X)                                                          \
  X(OSMesaContext, OSMesaCreateContextExt, GLenum, GLint, GLint, GLint, OSMesaContext)   \
  X(GLboolean, OSMesaMakeCurrent, OSMesaContext, void*, GLenum, GLsizei, GLsizei)        \
  X(void, OSMesaDestroyContext, OSMesaContext)                                           \
  X(void, glBegin, GLenum)                                                               \
  X(void, glEnd)                                                                         \
  X(void, glVertex4f, GLfloat, GLfloat, GLfloat, GLfloat)                                \
  X(void, glVertex3f, GLfloat, GLfloat, GLfloat)                                         \
  X(void, glColor4f, GLfloat, GLfloat, GLfloat, GLfloat)                                 \
  X(void, glColor4ub, GLubyte, GLubyte, GLubyte, GLubyte)                                \
  X(void, glNormal3f, GLfloat, GLfloat, GLfloat)                                         \
  X(void, glEnable, GLenum)                                                              \
  X(void, glDisable, GLenum)                                                             \
  X(void, glMatrixMode, GLenum)                                                          \
  X(void, glLoadIdentity)                                                                \
  X(void, glLoadMatrixf, const GLfloat*)                                                 \
  X(void, glMultMatrixf, const GLfloat*)                                                 \
  X(void, glTranslatef, GLfloat, GLfloat, GLfloat)                                       \
  X(void, glRotatef, GLfloat, GLfloat, GLfloat, GLfloat)                                 \
  X(void, glScalef, GLfloat, GLfloat, GLfloat)                                           \
  X(void, glFrustum, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble)         \
  X(void, glOrtho, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble)           \
  X(void, glPushMatrix)                                                                  \
  X(void, glPopMatrix)                                                                   \
  X(void, glViewport, GLint, GLint, GLsizei, GLsizei)                                    \
  X(void, glDepthRange, GLclampd, GLclampd)                                              \
  X(void, glLightfv, GLenum, GLenum, const GLfloat*)                                     \
  X(void, glLightf, GLenum, GLenum, GLfloat)                                             \
  X(void, glLightModelfv, GLenum, const GLfloat*)                                        \
  X(void, glLightModeli, GLenum, GLint)                                                  \
  X(void, glMaterialfv, GLenum, GLenum, const GLfloat*)                                  \
  X(void, glMaterialf, GLenum, GLenum, GLfloat)                                          \
  X(void, glColorMaterial, GLenum, GLenum)                                               \
  X(void, glShadeModel, GLenum)                                                          \
  X(void, glCullFace, GLenum)                                                            \
  X(void, glFrontFace, GLenum)                                                           \
  X(void, glPolygonMode, GLenum, GLenum)                                                 \
  X(void, glPolygonOffset, GLfloat, GLfloat)                                             \
  X(void, glLineWidth, GLfloat)                                                          \
  X(void, glPointSize, GLfloat)                                                          \
  X(void, glLineStipple, GLint, GLushort)                                                \
  X(void, glClipPlane, GLenum, const GLdouble*)                                          \
  X(void, glDepthFunc, GLenum)                                                           \
  X(void, glDepthMask, GLboolean)                                                        \
  X(void, glClearDepth, GLclampd)                                                        \
  X(void, glClearColor, GLclampf, GLclampf, GLclampf, GLclampf)                          \
  X(void, glClear, GLbitfield)                                                           \
  X(void, glColorMask, GLboolean, GLboolean, GLboolean, GLboolean)                       \
  X(void, glAlphaFunc, GLenum, GLclampf)                                                 \
  X(void, glBlendFunc, GLenum, GLenum)                                                   \
  X(void, glScissor, GLint, GLint, GLsizei, GLsizei)                                     \
  X(void, glVertexPointer, GLint, GLenum, GLsizei, const GLvoid*)                        \
  X(void, glColorPointer, GLint, GLenum, GLsizei, const GLvoid*)                         \
  X(void, glNormalPointer, GLenum, GLsizei, const GLvoid*)                               \
  X(void, glEnableClientState, GLenum)                                                   \
  X(void, glDisableClientState, GLenum)                                                  \
  X(void, glDrawArrays, GLenum, GLint, GLsizei)                                          \
  X(void, glDrawElements, GLenum, GLsizei, GLenum, const GLvoid*)                        \
  X(void, glReadPixels, GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, GLvoid*)         \
  X(void, glFinish)                                                                      \
  X(GLenum, glGetError)                                                                  \
  X(void, glGetFloatv, GLenum, GLfloat*)                                                 \
  X(void, glGetIntegerv, GLenum, GLint*)                                                 \
  X(const GLubyte*, glGetString, GLenum)                                                 \
  X(GLboolean, glIsEnabled, GLenum)                                                      \
  X(void, glGetBooleanv, GLenum, GLboolean*)                                             \
  X(void, glGetDoublev, GLenum, GLdouble*)                                               \
  X(void, glGetLightfv, GLenum, GLenum, GLfloat*)                                        \
  X(void, glGetLightiv, GLenum, GLenum, GLint*)                                          \
  X(void, glGetMaterialfv, GLenum, GLenum, GLfloat*)                                     \
  X(void, glGetMaterialiv, GLenum, GLenum, GLint*)                                       \
  X(void, glGetClipPlane, GLenum, GLdouble*)                                             \
  X(void, glGetPointerv, GLenum, GLvoid**)                                               \
  X(void, glHint, GLenum, GLenum)                                                        \
  X(void, glPixelStorei, GLenum, GLint)                                                  \
  X(void, glPixelStoref, GLenum, GLfloat)                                                \
  X(void, glLighti, GLenum, GLenum, GLint)                                               \
  X(void, glLightiv, GLenum, GLenum, const GLint*)                                       \
  X(void, glLightModelf, GLenum, GLfloat)                                                \
  X(void, glLightModeliv, GLenum, const GLint*)                                          \
  X(void, glMateriali, GLenum, GLenum, GLint)                                            \
  X(void, glMaterialiv, GLenum, GLenum, const GLint*)                                    \
  X(void, glLoadMatrixd, const GLdouble*)                                                \
  X(void, glMultMatrixd, const GLdouble*)                                                \
  X(void, glRotated, GLdouble, GLdouble, GLdouble, GLdouble)                             \
  X(void, glTranslated, GLdouble, GLdouble, GLdouble)                                    \
  X(void, glScaled, GLdouble, GLdouble, GLdouble)                                        \
  X(void, glColor3b, GLbyte, GLbyte, GLbyte)                                             \
  X(void, glColor4b, GLbyte, GLbyte, GLbyte, GLbyte)                                     \
  X(void, glColor3ub, GLubyte, GLubyte, GLubyte)                                         \
  X(void, glColor3s, GLshort, GLshort, GLshort)                                          \
  X(void, glColor4s, GLshort, GLshort, GLshort, GLshort)                                 \
  X(void, glColor3us, GLushort, GLushort, GLushort)                                      \
  X(void, glColor4us, GLushort, GLushort, GLushort, GLushort)                            \
  X(void, glColor3i, GLint, GLint, GLint)                                                \
  X(void, glColor4i, GLint, GLint, GLint, GLint)                                         \
  X(void, glColor3ui, GLuint, GLuint, GLuint)                                            \
  X(void, glColor4ui, GLuint, GLuint, GLuint, GLuint)                                    \
  X(void, glColor3f, GLfloat, GLfloat, GLfloat)                                          \
  X(void, glColor4d, GLdouble, GLdouble, GLdouble, GLdouble)                             \
  X(void, glNormal3b, GLbyte, GLbyte, GLbyte)                                            \
  X(void, glNormal3s, GLshort, GLshort, GLshort)                                         \
  X(void, glNormal3i, GLint, GLint, GLint)                                               \
  X(void, glNormal3d, GLdouble, GLdouble, GLdouble)                                      \
  X(void, glTexCoord4f, GLfloat, GLfloat, GLfloat, GLfloat)                              \
  X(void, glGenTextures, GLsizei, GLuint*)                                               \
  X(void, glDeleteTextures, GLsizei, const GLuint*)                                      \
  X(void, glBindTexture, GLenum, GLuint)                                                 \
  X(GLboolean, glIsTexture, GLuint)                                                      \
  X(void, glPrioritizeTextures, GLsizei, const GLuint*, const GLclampf*)                 \
  X(GLboolean, glAreTexturesResident, GLsizei, const GLuint*, GLboolean*)                \
  X(void, glTexParameterf, GLenum, GLenum, GLfloat)                                      \
  X(void, glTexParameterfv, GLenum, GLenum, const GLfloat*)                              \
  X(void, glTexParameteri, GLenum, GLenum, GLint)                                        \
  X(void, glTexParameteriv, GLenum, GLenum, const GLint*)                                \
  X(void, glGetTexParameterfv, GLenum, GLenum, GLfloat*)                                 \
  X(void, glGetTexParameteriv, GLenum, GLenum, GLint*)                                   \
  X(void, glGetTexLevelParameterfv, GLenum, GLint, GLenum, GLfloat*)                     \
  X(void, glGetTexLevelParameteriv, GLenum, GLint, GLenum, GLint*)                       \
  X(void, glTexEnvf, GLenum, GLenum, GLfloat)                                            \
  X(void, glTexEnvi, GLenum, GLenum, GLint)                                              \
  X(void, glTexEnvfv, GLenum, GLenum, const GLfloat*)                                    \
  X(void, glTexEnviv, GLenum, GLenum, const GLint*)                                      \
  X(void, glGetTexEnvfv, GLenum, GLenum, GLfloat*)                                       \
  X(void, glGetTexEnviv, GLenum, GLenum, GLint*)                                         \
  X(void, glTexGeni, GLenum, GLenum, GLint)                                              \
  X(void, glTexGenf, GLenum, GLenum, GLfloat)                                            \
  X(void, glTexGenfv, GLenum, GLenum, const GLfloat*)                                    \
  X(void, glTexGendv, GLenum, GLenum, const GLdouble*)                                   \
  X(void, glGetTexGendv, GLenum, GLenum, GLdouble*)                                      \
  X(void, glGetTexGenfv, GLenum, GLenum, GLfloat*)                                       \
  X(void, glGetTexGeniv, GLenum, GLenum, GLint*)                                         \
  X(void, glTexImage1D, GLenum, GLint, GLint, GLsizei, GLint, GLenum, GLenum, const GLvoid*) \
  X(void, glTexImage2D, GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, const GLvoid*) \
  X(void, glTexSubImage1D, GLenum, GLint, GLint, GLsizei, GLenum, GLenum, const GLvoid*) \
  X(void, glTexSubImage2D, GLenum, GLint, GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, const GLvoid*) \
  X(void, glCopyTexImage1D, GLenum, GLint, GLenum, GLint, GLint, GLsizei, GLint)        \
  X(void, glCopyTexImage2D, GLenum, GLint, GLenum, GLint, GLint, GLsizei, GLsizei, GLint) \
  X(void, glCopyTexSubImage1D, GLenum, GLint, GLint, GLint, GLint, GLsizei)             \
  X(void, glCopyTexSubImage2D, GLenum, GLint, GLint, GLint, GLint, GLint, GLsizei, GLsizei) \
  X(void, glGetTexImage, GLenum, GLint, GLenum, GLenum, GLvoid*)                         \
  X(void, glEdgeFlag, GLboolean)                                                         \
  X(void, glVertex2f, GLfloat, GLfloat)                                                  \
  X(void, glRectf, GLfloat, GLfloat, GLfloat, GLfloat)                                   \
  X(void, glTexCoordPointer, GLint, GLenum, GLsizei, const GLvoid*)                      \
  X(void, glEdgeFlagPointer, GLsizei, const GLvoid*)                                     \
  X(void, glIndexPointer, GLenum, GLsizei, const GLvoid*)                                \
  X(void, glInterleavedArrays, GLenum, GLsizei, const GLvoid*)                           \
  X(void, glArrayElement, GLint)                                                         \
  X(void, glStencilFunc, GLenum, GLint, GLuint)                                          \
  X(void, glStencilOp, GLenum, GLenum, GLenum)                                           \
  X(void, glStencilMask, GLuint)                                                         \
  X(void, glClearStencil, GLint)                                                         \
  X(void, glFlush)                                                                       \
  X(void, glNewList, GLuint, GLenum)                                                     \
  X(void, glEndList)                                                                     \
  X(void, glCallList, GLuint)                                                            \
  X(void, glCallLists, GLsizei, GLenum, const GLvoid*)                                   \
  X(void, glListBase, GLuint)                                                            \
  X(GLuint, glGenLists, GLsizei)                                                         \
  X(void, glDeleteLists, GLuint, GLsizei)                                                \
  X(GLboolean, glIsList, GLuint)                                                         \
  X(void, glPushAttrib, GLbitfield)                                                      \
  X(void, glPopAttrib)                                                                   \
  X(void, glPushClientAttrib, GLbitfield)                                                \
  X(void, glPopClientAttrib)                                                             \
  X(void, glRasterPos3f, GLfloat, GLfloat, GLfloat)                                      \
  X(void, glRasterPos4f, GLfloat, GLfloat, GLfloat, GLfloat)                             \
  X(void, glRasterPos2i, GLint, GLint)                                                   \
  X(void, glWindowPos2i, GLint, GLint)                                                   \
  X(void, glWindowPos3f, GLfloat, GLfloat, GLfloat)                                      \
  X(void, glBitmap, GLsizei, GLsizei, GLfloat, GLfloat, GLfloat, GLfloat, const GLubyte*) \
  X(GLint, glRenderMode, GLenum)                                                         \
  X(void, glSelectBuffer, GLsizei, GLuint*)                                              \
  X(void, glFeedbackBuffer, GLsizei, GLenum, GLfloat*)                                   \
  X(void, glInitNames)                                                                   \
  X(void, glLoadName, GLuint)                                                            \
  X(void, glPushName, GLuint)                                                            \
  X(void, glPopName)                                                                     \
  X(void, glPassThrough, GLfloat)                                                        \
  X(void, glLogicOp, GLenum)                                                             \
  X(void, glPolygonStipple, const GLubyte*)                                              \
  X(void, glGetPolygonStipple, GLubyte*)                                                 \
  X(void, glFogf, GLenum, GLfloat)                                                       \
  X(void, glFogi, GLenum, GLint)                                                         \
  X(void, glFogfv, GLenum, const GLfloat*)                                               \
  X(void, glIndexf, GLfloat)                                                             \
  X(void, glIndexi, GLint)                                                               \
  X(void, glIndexub, GLubyte)                                                            \
  X(void, glIndexd, GLdouble)                                                            \
  X(void, glClearIndex, GLfloat)                                                         \
  X(void, glIndexMask, GLuint)                                                           \
  X(void, glMap1f, GLenum, GLfloat, GLfloat, GLint, GLint, const GLfloat*)               \
  X(void, glMap1d, GLenum, GLdouble, GLdouble, GLint, GLint, const GLdouble*)            \
  X(void, glMap2f, GLenum, GLfloat, GLfloat, GLint, GLint, GLfloat, GLfloat, GLint, GLint, const GLfloat*)\
  X(void, glMap2d, GLenum, GLdouble, GLdouble, GLint, GLint, GLdouble, GLdouble, GLint, GLint, const GLdouble*)\
  X(void, glGetMapfv, GLenum, GLenum, GLfloat*)                                          \
  X(void, glGetMapdv, GLenum, GLenum, GLdouble*)                                         \
  X(void, glGetMapiv, GLenum, GLenum, GLint*)                                            \
  X(void, glMapGrid1f, GLint, GLfloat, GLfloat)                                          \
  X(void, glMapGrid1d, GLint, GLdouble, GLdouble)                                        \
  X(void, glMapGrid2f, GLint, GLfloat, GLfloat, GLint, GLfloat, GLfloat)                 \
  X(void, glMapGrid2d, GLint, GLdouble, GLdouble, GLint, GLdouble, GLdouble)             \
  X(void, glEvalCoord1f, GLfloat)                                                        \
  X(void, glEvalCoord1d, GLdouble)                                                       \
  X(void, glEvalCoord1fv, const GLfloat*)                                                \
  X(void, glEvalCoord2f, GLfloat, GLfloat)                                               \
  X(void, glEvalCoord2dv, const GLdouble*)                                               \
  X(void, glEvalPoint1, GLint)                                                           \
  X(void, glEvalPoint2, GLint, GLint)                                                    \
  X(void, glEvalMesh1, GLenum, GLint, GLint)                                             \
  X(void, glEvalMesh2, GLenum, GLint, GLint, GLint, GLint)

namespace fgl::diff {

struct GlApi {
#define FGL_DIFF_MEMBER(ret, name, ...) ret (*name)(__VA_ARGS__) = nullptr;
  FGL_DIFF_GL_FUNCTIONS(FGL_DIFF_MEMBER)
#undef FGL_DIFF_MEMBER
  void* handle = nullptr;
  std::string error;
  // Loads every entry point from the libOSMesa at `path`; false (with error) on failure.
  bool load(const std::string& path);
};

// Path of fixedgl's libOSMesa in this build and of the system (Mesa) one.
const char* fixedglOsmesaPath();
const char* mesaOsmesaPath();

// One offscreen RGBA8 + Z24S8 context of either implementation.
class Surface {
 public:
  Surface(GlApi& api, int width, int height);
  ~Surface();
  bool ok() const { return ctx_ != nullptr; }
  void makeCurrent();
  // Colour (RGBA8, GL row order) and depth (glReadPixels GL_UNSIGNED_INT).
  const unsigned char* color() const { return color_.data(); }
  std::basic_string<unsigned char> readColor();
  std::basic_string<GLuint> readDepth();
  GlApi& gl;
  int width, height;

 private:
  OSMesaContext ctx_ = nullptr;
  std::basic_string<unsigned char> color_;
};

}  // namespace fgl::diff
