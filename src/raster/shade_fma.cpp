// Pixel kernels for hosts with FMA (built with -mfma -msse4.1).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>

#define FGL_REFMATH_HW_FMA 1  // exp2 (fog) fuses as the kernels do
#include "lighting/reference_math.hpp"
#include "raster/shade_variants.hpp"
#include "texture/sampler.hpp"  // (the sampler kernels read the SamplerView)

namespace fgl::raster::fma_variant {
#define FGL_SHADE_HW_FMA 1
#include "raster/shade_kernels.inc"
#undef FGL_SHADE_HW_FMA
}  // namespace fgl::raster::fma_variant

namespace fgl::raster {
const ShadeKernelTable& shadeKernelsFma() {
  static const ShadeKernelTable table{fma_variant::kShadeKernels, &fma_variant::shadeKernel<fma_variant::kRuntime>,
                                      &fma_variant::flagsFor};
  return table;
}
}  // namespace fgl::raster
