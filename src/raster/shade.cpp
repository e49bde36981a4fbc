#include "raster/shade.hpp"

#include "lighting/reference_math.hpp"
#include "raster/shade_variants.hpp"

namespace fgl::raster {

bool hostHasFma() { return refmath::hostHasFma(); }

namespace {
const ShadeKernelTable& kernels() {
  static const ShadeKernelTable& table = hostHasFma() ? shadeKernelsFma() : shadeKernelsNoFma();
  return table;
}
}  // namespace

void shadePrimitive(const RasterPrim& prim, const FragmentState& fs, Framebuffer& fb, bool useSpecialised) {
  const ShadeKernelTable& k = kernels();
  if (useSpecialised)
    k.specialised[static_cast<size_t>(k.flagsFor(prim, fs))](prim, fs, fb);
  else
    k.generic(prim, fs, fb);
}

std::string describeFragmentKernel(const FragmentState& fs) {
  std::string s;
  s += fs.depthTest ? "depth" : "nodepth";
  if (fs.alphaTest) s += "+alpha";
  if (fs.blend) s += "+blend";
  if (fs.colorSum) s += "+colorsum";
  if (fs.stencilTest) s += "+stencil";
  s += hostHasFma() ? ",fma" : ",nofma";
  return s;
}

}  // namespace fgl::raster
