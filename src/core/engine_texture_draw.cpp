// The bridge between the texture state (engine_texture.cpp) and the draw
// path: which texture a draw samples and the sampler prepared for it.
#include "core/engine.hpp"

#include "texture/sampler.hpp"

namespace fgl {

tex::ActiveTexture Engine::enabledTexture() {
  return activeTexture();
}

void Engine::attachSampler() {
  sampler_.reset();
  if (derived_.texturing) {
    sampler_ = std::make_shared<const tex::SamplerView>(tex::makeSamplerView(derived_.texture, st_.texture.lodBias));
    derived_.fragment.sampler = sampler_.get();
  }
}

}  // namespace fgl
