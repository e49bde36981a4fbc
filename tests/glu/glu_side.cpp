#include "glu_side.hpp"

#include <dlfcn.h>
#include <link.h>

namespace fgl::glutest {

void* GluSide::lookup(const char* symbol) const {
  for (void* h : {glHandle, osmesaHandle, gluHandle})
    if (h)
      if (void* s = dlsym(h, symbol)) return s;
  return nullptr;
}

bool GluSide::load(const char* sideName, const char* first, const char* osmesa, bool ownNamespace) {
  name = sideName;
  glHandle = ownNamespace ? dlmopen(LM_ID_NEWLM, first, RTLD_NOW | RTLD_LOCAL) : dlopen(first, RTLD_NOW | RTLD_GLOBAL);
  if (!glHandle) {
    error = std::string("loading ") + first + ": " + dlerror();
    return false;
  }
  Lmid_t ns = LM_ID_BASE;
  if (ownNamespace && dlinfo(glHandle, RTLD_DI_LMID, &ns) != 0) {
    error = std::string("dlinfo: ") + dlerror();
    return false;
  }
  auto open = [&](const char* path) {
    return ownNamespace ? dlmopen(ns, path, RTLD_NOW | RTLD_LOCAL) : dlopen(path, RTLD_NOW | RTLD_LOCAL);
  };
  osmesaHandle = osmesa ? open(osmesa) : glHandle;
  if (!osmesaHandle) {
    error = std::string("loading ") + osmesa + ": " + dlerror();
    return false;
  }
  gluHandle = open("libGLU.so.1");
  if (!gluHandle) {
    error = std::string("loading libGLU.so.1: ") + dlerror();
    return false;
  }
  // gl* from the GL loaded first (the one GLU binds to), OSMesa* from wherever they are.
  gl.handle = glHandle;
#define FGL_GLU_LOAD_GL(ret, fn, ...)                                          \
  gl.fn = reinterpret_cast<ret (*)(__VA_ARGS__)>(lookup(#fn));                  \
  if (!gl.fn) {                                                                 \
    error = std::string("missing ") + #fn + " in " + first;                     \
    return false;                                                               \
  }
  FGL_DIFF_GL_FUNCTIONS(FGL_GLU_LOAD_GL)
#undef FGL_GLU_LOAD_GL
#define FGL_GLU_LOAD(fn)                                                       \
  fn = reinterpret_cast<decltype(fn)>(dlsym(gluHandle, #fn));                   \
  if (!fn) {                                                                    \
    error = std::string("missing ") + #fn + " in libGLU.so.1";                  \
    return false;                                                               \
  }
  FGL_GLU_FUNCTIONS(FGL_GLU_LOAD)
#undef FGL_GLU_LOAD
  glOrtho = reinterpret_cast<decltype(glOrtho)>(lookup("glOrtho"));
  glBindTexture = reinterpret_cast<decltype(glBindTexture)>(lookup("glBindTexture"));
  glGenTextures = reinterpret_cast<decltype(glGenTextures)>(lookup("glGenTextures"));
  glTexParameteri = reinterpret_cast<decltype(glTexParameteri)>(lookup("glTexParameteri"));
  glTexCoord2f = reinterpret_cast<decltype(glTexCoord2f)>(lookup("glTexCoord2f"));
  glVertex3d = reinterpret_cast<decltype(glVertex3d)>(lookup("glVertex3d"));
  if (!glOrtho || !glBindTexture || !glGenTextures || !glTexParameteri || !glTexCoord2f || !glVertex3d) {
    error = std::string("missing a texture or vertex entry point in ") + first;
    return false;
  }
  return true;
}

GluSide& fixedglSide() {
  static GluSide side = [] {
    GluSide s;
    s.load("fixedgl", FIXEDGL_GL_PATH, FIXEDGL_OSMESA_PATH, false);
    return s;
  }();
  return side;
}

GluSide& mesaSide() {
  static GluSide side = [] {
    GluSide s;
    s.load("mesa", MESA_OSMESA_PATH, nullptr, true);
    return s;
  }();
  return side;
}

}  // namespace fgl::glutest
