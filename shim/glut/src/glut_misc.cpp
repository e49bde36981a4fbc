// glutGetProcAddress: GLUT's own functions by name, then the GL of the back end.
#include <dlfcn.h>

#include <cstring>

#include "glut_internal.hpp"

extern "C" GLUTproc glutGetProcAddress(const char* name) {
  if (!name) return nullptr;
  if (std::strncmp(name, "glut", 4) == 0) {
    Dl_info info;
    if (!dladdr(reinterpret_cast<void*>(&glutGetProcAddress), &info) || !info.dli_fname) return nullptr;
    void* self = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD);
    if (!self) return nullptr;
    void* sym = dlsym(self, name);
    dlclose(self);
    return reinterpret_cast<GLUTproc>(sym);
  }
  return reinterpret_cast<GLUTproc>(OSMesaGetProcAddress(name));
}
