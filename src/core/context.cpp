#include "fixedgl/context.hpp"

#include <cstdlib>
#include <cstring>

#include "core/engine.hpp"

namespace fgl {
namespace {
thread_local Context* tlsCurrentContext = nullptr;
}

const char* modeName(Mode mode) {
  switch (mode) {
    case Mode::Spec: return "spec";
    case Mode::Exact: return "exact";
    default: return "default";
  }
}

Mode modeFromEnvironment() {
  const char* env = std::getenv("FIXEDGL_MODE");
  if (!env) return Mode::Reference;
  if (std::strcmp(env, "spec") == 0) return Mode::Spec;
  if (std::strcmp(env, "exact") == 0) return Mode::Exact;
  return Mode::Reference;
}

bool specialisedKernelsFromEnvironment() {
  const char* env = std::getenv("FIXEDGL_KERNELS");
  return !(env && std::strcmp(env, "generic") == 0);
}

Context::Context(const ContextOptions& options) : engine_(std::make_unique<Engine>(options)) {}

Context::~Context() {
  if (tlsCurrentContext == this) releaseCurrent();
}

void Context::makeCurrent() {
  tlsCurrentContext = this;
  setCurrentEngine(engine_.get());
  engine_->onMakeCurrent();
}

Context* Context::current() { return tlsCurrentContext; }

void Context::releaseCurrent() {
  if (Engine* e = currentEngine()) e->flushVertices();
  tlsCurrentContext = nullptr;
  setCurrentEngine(nullptr);
}

void Context::attachColorBuffer(void* buffer, int width, int height, int rowLength, bool yUp) {
  engine_->attachColorBuffer(buffer, width, height, rowLength, yUp);
}

int Context::width() const { return engine_->framebuffer().width; }
int Context::height() const { return engine_->framebuffer().height; }
const uint8_t* Context::colorBuffer() const { return engine_->framebuffer().color; }
const uint32_t* Context::depthStencilBuffer() const { return engine_->framebuffer().depthStencil.data(); }
Mode Context::mode() const { return engine_->mode(); }
std::string Context::pipelineKey() { return engine_->pipelineKey(); }
Engine& Context::engine() { return *engine_; }

}  // namespace fgl
