// Pixel kernels for baseline x86-64 hosts (no FMA: multiply and add rounded separately).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>

#define FGL_REFMATH_HW_FMA 0  // exp2 (fog) fuses as the kernels do
#include "lighting/reference_math.hpp"
#include "raster/shade_variants.hpp"
#include "texture/sampler.hpp"  // (the sampler kernels read the SamplerView)

namespace fgl::raster::nofma_variant {
#define FGL_SHADE_HW_FMA 0
#include "raster/shade_kernels.inc"
#undef FGL_SHADE_HW_FMA
}  // namespace fgl::raster::nofma_variant

namespace fgl::raster {
const ShadeKernelTable& shadeKernelsNoFma() {
  static const ShadeKernelTable table{nofma_variant::kShadeKernels, &nofma_variant::shadeKernel<nofma_variant::kRuntime>,
                                      &nofma_variant::flagsFor};
  return table;
}
}  // namespace fgl::raster
