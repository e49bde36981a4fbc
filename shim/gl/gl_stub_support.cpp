#include "gl_stub_support.hpp"

#include <GL/gl.h>

#include <cstdio>
#include <mutex>
#include <set>
#include <string>

#include "core/engine.hpp"

namespace fgl::shim {

void unimplemented(const char* name) {
  static std::mutex mutex;
  static std::set<std::string> logged;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (logged.insert(name).second) std::fprintf(stderr, "fixedgl: %s is not implemented yet (GL_INVALID_OPERATION)\n", name);
  }
  if (Engine* e = currentEngine()) e->recordError(GL_INVALID_OPERATION);
}

}  // namespace fgl::shim
