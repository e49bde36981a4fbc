// fixedgl: a software implementation of the OpenGL 1.x fixed-function pipeline.
//
// An fgl::Context renders into an RGBA8 colour buffer (the caller's, or one it
// owns) with 24-bit depth and 8-bit stencil storage and, if asked for, an
// accumulation buffer. A context is made current per thread; the gl* entry
// points of fixedgl's libGL / libOSMesa dispatch to the calling thread's
// current context.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace fgl {

// Accuracy modes (see README "Modes").
enum class Mode : uint8_t {
  Reference,  // bit-exact with Mesa's llvmpipe, including its deviations from the spec
  Spec,       // the GL spec's equations where Mesa deviates, same float arithmetic otherwise
  Exact,      // the same equations in double precision
};

const char* modeName(Mode mode);
// FIXEDGL_MODE=default|reference|spec|exact (default when unset or unknown).
Mode modeFromEnvironment();

struct ContextOptions {
  int width = 0, height = 0;
  void* colorBuffer = nullptr;  // RGBA8; nullptr: the context allocates and owns one
  int rowLength = 0;            // pixels per row of colorBuffer (0: width)
  bool yUp = true;              // buffer row 0 is the bottom row (GL / OSMesa default)
  int depthBits = 24;           // 0 or 24 (16 and 32 are stored as 24)
  int stencilBits = 8;          // 0 or 8
  int accumBits = 0;            // 0: no accumulation buffer; > 0: 16 bits per channel (as the reference)
  std::optional<Mode> mode;     // unset: modeFromEnvironment()
  // Specialised kernels per pipeline key (default) or the generic ones, which
  // must give identical pixels. Unset: FIXEDGL_KERNELS=generic selects generic.
  std::optional<bool> specialisedKernels;
};

bool specialisedKernelsFromEnvironment();

class Engine;

class Context {
 public:
  explicit Context(const ContextOptions& options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Binds this context to the calling thread (and, the first time, sets the
  // viewport and scissor box to the buffer size as GL does).
  void makeCurrent();
  static Context* current();
  static void releaseCurrent();

  // Points the context at another colour buffer (OSMesaMakeCurrent semantics).
  void attachColorBuffer(void* buffer, int width, int height, int rowLength = 0, bool yUp = true);

  int width() const;
  int height() const;
  const uint8_t* colorBuffer() const;  // RGBA8, rows as configured
  // 24-bit depth values (low 24 bits; stencil in the high 8), GL row order.
  const uint32_t* depthStencilBuffer() const;

  Mode mode() const;
  // Printable description of the specialised pipeline the current state selects.
  std::string pipelineKey();

  Engine& engine();

 private:
  std::unique_ptr<Engine> engine_;
};

}  // namespace fgl
