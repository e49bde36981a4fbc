// Lighting kernels for hosts with FMA (built with -mfma).
#define FGL_REFMATH_HW_FMA 1
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "lighting/lighting.hpp"
#include "lighting/lighting_variants.hpp"
#include "lighting/reference_math.hpp"

namespace fgl::fma_lighting {
#include "lighting/lighting_kernels.inc"
}  // namespace fgl::fma_lighting

namespace fgl {
const LightingKernelTable& lightingKernelsFma() {
  static const LightingKernelTable table{fma_lighting::kKernels.data(), &fma_lighting::lightKernel<fma_lighting::kRuntimeFlags>,
                                         &fma_lighting::flagsFor, &fma_lighting::hasNoSpecular};
  return table;
}
}  // namespace fgl
