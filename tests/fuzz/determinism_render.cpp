// Helper of determinism_test: renders one scene (named on the command line)
// in a fresh process and prints the FNV-1a hash of its colour and
// depth/stencil bytes. FIXEDGL_KERNELS / FIXEDGL_MODE apply as for any program.
#include <cstdio>
#include <cstring>

#include "determinism_scenes.hpp"
#include "fixedgl/context.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SCENE\n", argv[0]);
    return 2;
  }
  for (const fgldet::Scene& scene : fgldet::scenes()) {
    if (std::strcmp(scene.name, argv[1]) != 0) continue;
    fgl::ContextOptions o;
    o.width = 64;
    o.height = 64;
    o.mode = fgl::Mode::Reference;
    fgl::Context ctx(o);
    ctx.makeCurrent();
    scene.draw();
    const size_t pixels = size_t(o.width) * size_t(o.height);
    uint64_t h = fgldet::fnv1a(ctx.colorBuffer(), pixels * 4);
    h = fgldet::fnv1a(reinterpret_cast<const uint8_t*>(ctx.depthStencilBuffer()), pixels * 4, h);
    std::printf("%016llx\n", static_cast<unsigned long long>(h));
    fgl::Context::releaseCurrent();
    return 0;
  }
  std::fprintf(stderr, "%s: no scene named %s\n", argv[0], argv[1]);
  return 2;
}
