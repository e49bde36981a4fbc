// The two builds of the per-pixel kernels and the host check that picks one.
#pragma once

#include <array>

#include "fragment/fragment_state.hpp"
#include "framebuffer/framebuffer.hpp"
#include "raster/raster_prim.hpp"

namespace fgl::raster {

using ShadeFn = void (*)(const RasterPrim&, const FragmentState&, Framebuffer&);

struct ShadeKernelTable {
  std::array<ShadeFn, 128> specialised;  // indexed by the flags of flagsFor
  ShadeFn generic;
  int (*flagsFor)(const RasterPrim&, const FragmentState&);
};

const ShadeKernelTable& shadeKernelsFma();
const ShadeKernelTable& shadeKernelsNoFma();

// True when the CPU executes fused multiply-add (and so does llvmpipe's code).
bool hostHasFma();

}  // namespace fgl::raster
