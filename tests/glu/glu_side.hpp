// One GL implementation with Debian's libGLU on top, loaded so that GLU's gl*
// calls bind to that GL and to nothing else; both sides live in one process.
//
// fixedgl: loaded into the process's own namespace the way a program linked
// -lGL -lGLU gets it: fixedgl's libGL.so.1 with RTLD_GLOBAL (so it is in the
// global scope, searched before GLU's own dependencies), then libGLU.so.1.
// GLU's dependency libOpenGL.so.0 (glvnd's) is loaded too, but comes later in
// the search order and never receives a call.
// Mesa: its libOSMesa.so.8, then libGLU.so.1, in a new link-map namespace
// (dlmopen). There the first object loaded plays the executable's part: its
// dependency list is the namespace's global scope, so that GLU binds to Mesa.
// (fixedgl stays in the base namespace because the sanitizer build's
// instrumented libraries need the one ASan runtime of the process; Mesa is
// not instrumented and may live in a namespace of its own.)
#pragma once

#include <GL/glu.h>

#include <string>

#include "gl_api.hpp"

namespace fgl::glutest {

struct GluSide {
  const char* name = "";
  fgl::diff::GlApi gl;  // gl* and OSMesa* of this side
  void* glHandle = nullptr;
  void* osmesaHandle = nullptr;
  void* gluHandle = nullptr;
  std::string error;

#define FGL_GLU_FUNCTIONS(X)                                                                          \
  X(gluNewQuadric) X(gluDeleteQuadric) X(gluQuadricDrawStyle) X(gluQuadricNormals)                     \
  X(gluQuadricOrientation) X(gluQuadricTexture) X(gluSphere) X(gluCylinder) X(gluDisk) X(gluPartialDisk) \
  X(gluNewTess) X(gluDeleteTess) X(gluTessProperty) X(gluTessCallback) X(gluTessNormal)                \
  X(gluTessBeginPolygon) X(gluTessBeginContour) X(gluTessVertex) X(gluTessEndContour)                  \
  X(gluTessEndPolygon) X(gluLookAt) X(gluPerspective) X(gluOrtho2D) X(gluPickMatrix) X(gluProject)     \
  X(gluUnProject) X(gluNewNurbsRenderer) X(gluDeleteNurbsRenderer) X(gluNurbsProperty)                 \
  X(gluBeginSurface) X(gluNurbsSurface) X(gluEndSurface) X(gluBuild2DMipmaps) X(gluErrorString)
#define FGL_GLU_MEMBER(fn) decltype(&::fn) fn = nullptr;
  FGL_GLU_FUNCTIONS(FGL_GLU_MEMBER)
#undef FGL_GLU_MEMBER

  // GL entry points the shared table lacks, looked up in this side's GL.
  void (*glOrtho)(GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble) = nullptr;
  void (*glBindTexture)(GLenum, GLuint) = nullptr;
  void (*glGenTextures)(GLsizei, GLuint*) = nullptr;
  void (*glTexParameteri)(GLenum, GLenum, GLint) = nullptr;
  void (*glTexCoord2f)(GLfloat, GLfloat) = nullptr;
  void (*glVertex3d)(GLdouble, GLdouble, GLdouble) = nullptr;

  // first: the GL whose exports serve GLU; osmesa: the library with the OSMesa
  // API if it is another one (nullptr: the same); ownNamespace: load into a new
  // link-map namespace instead of the global scope of this one.
  bool load(const char* sideName, const char* first, const char* osmesa, bool ownNamespace);
  void* lookup(const char* symbol) const;
};

// The two sides, loaded once per process; a failure is reported by the tests.
GluSide& fixedglSide();
GluSide& mesaSide();

}  // namespace fgl::glutest
