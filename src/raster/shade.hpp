// The per-pixel stage shared by triangles, lines and points: walk the
// primitive's bounding box clipped to the drawable region, test coverage with
// the integer edge functions, evaluate the plane equations exactly as llvmpipe
// does, and run the fragment operations. Specialised on the fragment state
// (depth test, blend, alpha test, colour sum) so unused stages cost nothing.
#pragma once

#include <string>

#include "fragment/fragment_state.hpp"
#include "framebuffer/framebuffer.hpp"
#include "raster/raster_prim.hpp"

namespace fgl::raster {

void shadePrimitive(const RasterPrim& prim, const FragmentState& fs, Framebuffer& fb, bool useSpecialised = true);

// Name of the kernel shadePrimitive picks for this state (for the pipeline key).
std::string describeFragmentKernel(const FragmentState& fs);

}  // namespace fgl::raster
