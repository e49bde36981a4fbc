// The calling thread's current engine for the gl* entry points: with no
// current context a call is ignored, with one line on stderr the first time.
#pragma once

#include <atomic>
#include <cstdio>

#include "core/engine.hpp"

namespace fgl::shim {

inline Engine* currentFor(const char* name) {
  Engine* e = currentEngine();
  if (!e) {
    static std::atomic<bool> warned{false};  // threads without a context may call at once
    if (!warned.exchange(true))
      std::fprintf(stderr, "fixedgl: %s called with no current GL context; ignored\n", name);
  }
  return e;
}

}  // namespace fgl::shim

#define FGL_CTX(name)                                \
  ::fgl::Engine* ctx = ::fgl::shim::currentFor(#name); \
  if (!ctx) return

#define FGL_CTX_RET(name, value)                     \
  ::fgl::Engine* ctx = ::fgl::shim::currentFor(#name); \
  if (!ctx) return value
