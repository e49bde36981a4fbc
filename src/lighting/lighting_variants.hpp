// The two builds of the lighting kernels (see lighting_kernels.inc).
#pragma once

#include "lighting/lighting.hpp"

namespace fgl {

using LightKernelFn = void (*)(const LightingUniforms&, const LightUniforms&, const LightingBatch&);

struct LightingKernelTable {
  const LightKernelFn* specialised;  // indexed by flagsFor
  LightKernelFn generic;
  int (*flagsFor)(const LightingUniforms&, const LightUniforms&);
  bool (*hasNoSpecular)(const LightingUniforms&, const LightUniforms&);
};

const LightingKernelTable& lightingKernelsFma();
const LightingKernelTable& lightingKernelsNoFma();

}  // namespace fgl
