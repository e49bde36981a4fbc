// Lighting kernels for hosts without FMA.
#define FGL_REFMATH_HW_FMA 0
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "lighting/lighting.hpp"
#include "lighting/lighting_variants.hpp"
#include "lighting/reference_math.hpp"

namespace fgl::nofma_lighting {
#include "lighting/lighting_kernels.inc"
}  // namespace fgl::nofma_lighting

namespace fgl {
const LightingKernelTable& lightingKernelsNoFma() {
  static const LightingKernelTable table{nofma_lighting::kKernels.data(), &nofma_lighting::lightKernel<nofma_lighting::kRuntimeFlags>,
                                         &nofma_lighting::flagsFor, &nofma_lighting::hasNoSpecular};
  return table;
}
}  // namespace fgl
