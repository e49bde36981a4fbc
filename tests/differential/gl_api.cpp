#include "gl_api.hpp"

#include <dlfcn.h>

namespace fgl::diff {

bool GlApi::load(const std::string& path) {
  handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    error = dlerror();
    return false;
  }
#define FGL_DIFF_LOAD(ret, name, ...)                                    \
  name = reinterpret_cast<ret (*)(__VA_ARGS__)>(dlsym(handle, #name));   \
  if (!name) {                                                          \
    error = "missing entry point " #name " in " + path;                 \
    return false;                                                       \
  }
  FGL_DIFF_GL_FUNCTIONS(FGL_DIFF_LOAD)
#undef FGL_DIFF_LOAD
  return true;
}

const char* fixedglOsmesaPath() { return FIXEDGL_OSMESA_PATH; }
const char* mesaOsmesaPath() { return MESA_OSMESA_PATH; }

Surface::Surface(GlApi& api, int w, int h) : gl(api), width(w), height(h) {
  ctx_ = gl.OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  color_.assign(static_cast<size_t>(w) * static_cast<size_t>(h) * 4, 0);
  if (ctx_) makeCurrent();
}

Surface::~Surface() {
  if (ctx_) gl.OSMesaDestroyContext(ctx_);
}

void Surface::makeCurrent() { gl.OSMesaMakeCurrent(ctx_, color_.data(), GL_UNSIGNED_BYTE, width, height); }

std::basic_string<unsigned char> Surface::readColor() {
  gl.glFinish();
  return color_;
}

std::basic_string<GLuint> Surface::readDepth() {
  std::basic_string<GLuint> d(static_cast<size_t>(width) * static_cast<size_t>(height), 0);
  gl.glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, d.data());
  return d;
}

}  // namespace fgl::diff
