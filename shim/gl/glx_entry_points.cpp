// The glX* part of libGL.so.1. fixedgl has no X server connection and no GLX
// contexts (its contexts are made through OSMesa, e.g. by fixedgl's GLUT), but
// programs and libraries built against a desktop libGL import glX symbols:
// GLEW resolves every GL function through glXGetProcAddressARB and imports
// glXQueryVersion / glXGetClientString, so it cannot even be loaded without
// them. So:
//   * glXGetProcAddress[ARB] work: they answer the gl*/glX* functions this
//     library exports (the hand-written entry points, the generated stubs of
//     the commands not implemented yet, and the glX* below) and NULL for any
//     other name;
//   * the "current" queries tell the truth: no GLX context, display or drawable
//     is current;
//   * everything else of GLX 1.4 cannot work without an X display: it returns
//     the failure value the GLX spec gives for it, records no GL error (there is
//     no GLX context to record it on) and logs its name once.
// Only libGL.so.1 carries these (the reference's libOSMesa has no glX symbols).
#include <GL/glx.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <string>

namespace {

void cannotWork(const char* name) {
  static std::mutex mutex;
  static std::set<std::string> logged;
  std::lock_guard<std::mutex> lock(mutex);
  if (logged.insert(name).second)
    std::fprintf(stderr, "fixedgl: %s needs an X display and GLX, which fixedgl does not provide; it fails\n", name);
}

// The base address of this library, to tell its own symbols from those of its
// dependencies (dlsym on a handle also searches libfixedgl, libstdc++, libc...).
const void* selfBase(void** handle) {
  static void* self = nullptr;
  static const void* base = nullptr;
  static std::once_flag once;
  std::call_once(once, [] {
    Dl_info info{};
    if (!dladdr(reinterpret_cast<void*>(&glXGetProcAddressARB), &info) || !info.dli_fname) return;
    // NOLOAD: this library is loaded (we are running in it); the handle only
    // adds a reference, kept for the life of the process.
    self = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
    base = info.dli_fbase;
  });
  *handle = self;
  return base;
}

__GLXextFuncPtr lookup(const GLubyte* procName) {
  const char* name = reinterpret_cast<const char*>(procName);
  if (!name || std::strncmp(name, "gl", 2) != 0) return nullptr;
  void* self = nullptr;
  const void* base = selfBase(&self);
  if (!self) return nullptr;
  void* sym = dlsym(self, name);
  if (!sym) return nullptr;
  Dl_info info{};
  if (!dladdr(sym, &info) || info.dli_fbase != base) return nullptr;
  return reinterpret_cast<__GLXextFuncPtr>(sym);
}

}  // namespace

#define FGL_GLX_API extern "C" __attribute__((visibility("default")))

// ------------------------------------------------------------------ working
FGL_GLX_API __GLXextFuncPtr glXGetProcAddressARB(const GLubyte* procName) { return lookup(procName); }
FGL_GLX_API __GLXextFuncPtr glXGetProcAddress(const GLubyte* procName) { return lookup(procName); }

// Nothing is ever current through GLX: these answers are true, not failures.
FGL_GLX_API GLXContext glXGetCurrentContext(void) { return nullptr; }
FGL_GLX_API Display* glXGetCurrentDisplay(void) { return nullptr; }
FGL_GLX_API GLXDrawable glXGetCurrentDrawable(void) { return None; }
FGL_GLX_API GLXDrawable glXGetCurrentReadDrawable(void) { return None; }

// ------------------------------------------------------------------ GLX 1.0-1.2: fail
FGL_GLX_API Bool glXQueryExtension(Display*, int*, int*) { cannotWork("glXQueryExtension"); return False; }
FGL_GLX_API Bool glXQueryVersion(Display*, int*, int*) { cannotWork("glXQueryVersion"); return False; }
FGL_GLX_API XVisualInfo* glXChooseVisual(Display*, int, int*) { cannotWork("glXChooseVisual"); return nullptr; }
FGL_GLX_API int glXGetConfig(Display*, XVisualInfo*, int, int*) { cannotWork("glXGetConfig"); return GLX_NO_EXTENSION; }
FGL_GLX_API GLXContext glXCreateContext(Display*, XVisualInfo*, GLXContext, Bool) {
  cannotWork("glXCreateContext");
  return nullptr;
}
FGL_GLX_API void glXDestroyContext(Display*, GLXContext) { cannotWork("glXDestroyContext"); }
FGL_GLX_API Bool glXMakeCurrent(Display*, GLXDrawable, GLXContext) { cannotWork("glXMakeCurrent"); return False; }
FGL_GLX_API void glXCopyContext(Display*, GLXContext, GLXContext, unsigned long) { cannotWork("glXCopyContext"); }
FGL_GLX_API void glXSwapBuffers(Display*, GLXDrawable) { cannotWork("glXSwapBuffers"); }
FGL_GLX_API GLXPixmap glXCreateGLXPixmap(Display*, XVisualInfo*, Pixmap) { cannotWork("glXCreateGLXPixmap"); return None; }
FGL_GLX_API void glXDestroyGLXPixmap(Display*, GLXPixmap) { cannotWork("glXDestroyGLXPixmap"); }
FGL_GLX_API Bool glXIsDirect(Display*, GLXContext) { cannotWork("glXIsDirect"); return False; }
FGL_GLX_API void glXWaitGL(void) { cannotWork("glXWaitGL"); }
FGL_GLX_API void glXWaitX(void) { cannotWork("glXWaitX"); }
FGL_GLX_API void glXUseXFont(Font, int, int, int) { cannotWork("glXUseXFont"); }
FGL_GLX_API const char* glXQueryExtensionsString(Display*, int) { cannotWork("glXQueryExtensionsString"); return nullptr; }
FGL_GLX_API const char* glXQueryServerString(Display*, int, int) { cannotWork("glXQueryServerString"); return nullptr; }
FGL_GLX_API const char* glXGetClientString(Display*, int) { cannotWork("glXGetClientString"); return nullptr; }

// ------------------------------------------------------------------ GLX 1.3: fail
FGL_GLX_API GLXFBConfig* glXChooseFBConfig(Display*, int, const int*, int* nitems) {
  cannotWork("glXChooseFBConfig");
  if (nitems) *nitems = 0;
  return nullptr;
}
FGL_GLX_API GLXFBConfig* glXGetFBConfigs(Display*, int, int* nelements) {
  cannotWork("glXGetFBConfigs");
  if (nelements) *nelements = 0;
  return nullptr;
}
FGL_GLX_API int glXGetFBConfigAttrib(Display*, GLXFBConfig, int, int*) {
  cannotWork("glXGetFBConfigAttrib");
  return GLX_NO_EXTENSION;
}
FGL_GLX_API XVisualInfo* glXGetVisualFromFBConfig(Display*, GLXFBConfig) {
  cannotWork("glXGetVisualFromFBConfig");
  return nullptr;
}
FGL_GLX_API GLXWindow glXCreateWindow(Display*, GLXFBConfig, Window, const int*) { cannotWork("glXCreateWindow"); return None; }
FGL_GLX_API void glXDestroyWindow(Display*, GLXWindow) { cannotWork("glXDestroyWindow"); }
FGL_GLX_API GLXPixmap glXCreatePixmap(Display*, GLXFBConfig, Pixmap, const int*) { cannotWork("glXCreatePixmap"); return None; }
FGL_GLX_API void glXDestroyPixmap(Display*, GLXPixmap) { cannotWork("glXDestroyPixmap"); }
FGL_GLX_API GLXPbuffer glXCreatePbuffer(Display*, GLXFBConfig, const int*) { cannotWork("glXCreatePbuffer"); return None; }
FGL_GLX_API void glXDestroyPbuffer(Display*, GLXPbuffer) { cannotWork("glXDestroyPbuffer"); }
FGL_GLX_API void glXQueryDrawable(Display*, GLXDrawable, int, unsigned int*) { cannotWork("glXQueryDrawable"); }
FGL_GLX_API GLXContext glXCreateNewContext(Display*, GLXFBConfig, int, GLXContext, Bool) {
  cannotWork("glXCreateNewContext");
  return nullptr;
}
FGL_GLX_API Bool glXMakeContextCurrent(Display*, GLXDrawable, GLXDrawable, GLXContext) {
  cannotWork("glXMakeContextCurrent");
  return False;
}
// No GLX context exists, so every context handed in is a bad one.
FGL_GLX_API int glXQueryContext(Display*, GLXContext, int, int*) { cannotWork("glXQueryContext"); return GLX_BAD_CONTEXT; }
FGL_GLX_API void glXSelectEvent(Display*, GLXDrawable, unsigned long) { cannotWork("glXSelectEvent"); }
FGL_GLX_API void glXGetSelectedEvent(Display*, GLXDrawable, unsigned long*) { cannotWork("glXGetSelectedEvent"); }
