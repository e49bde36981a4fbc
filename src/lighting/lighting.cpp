#include "lighting/lighting.hpp"

#include <cmath>

#include "lighting/lighting_variants.hpp"
#include "lighting/reference_math.hpp"

namespace fgl {
namespace {

// Scene colour per face (per vertex when colour material changes it).
void initAccumulators(const LightingUniforms& u, const LightingBatch& b) {
  for (int face = 0; face < (u.twoSide ? 2 : 1); ++face) {
    const uint8_t cm = u.colorMaterial[face];
    const bool perVertex = (cm & (kCmAmbient | kCmEmission | kCmDiffuse)) != 0;
    float (*acc0)[4] = face == 0 ? b.front0 : b.back0;
    float (*acc1)[4] = face == 0 ? b.front1 : b.back1;
    for (int v = 0; v < b.count; ++v) {
      if (perVertex) {
        const float* col = b.color[v];
        const float* matAmb = (cm & kCmAmbient) ? col : u.materialAmbient[face];
        const float* matEmi = (cm & kCmEmission) ? col : u.materialEmission[face];
        for (int c = 0; c < 3; ++c) acc0[v][c] = u.modelAmbient[c] * matAmb[c] + matEmi[c];
        acc0[v][3] = (cm & kCmDiffuse) ? col[3] : u.materialDiffuseAlpha[face];
      } else {
        for (int c = 0; c < 4; ++c) acc0[v][c] = u.sceneColor[face][c];
      }
      if (u.separateSpecular) {
        acc1[v][0] = acc1[v][1] = acc1[v][2] = 0.0f;
        acc1[v][3] = 1.0f;
      }
    }
  }
}

const LightingKernelTable& kernels() {
  static const LightingKernelTable& table = refmath::hostHasFma() ? lightingKernelsFma() : lightingKernelsNoFma();
  return table;
}
}  // namespace

void lightBatch(const LightingUniforms& u, const LightingBatch& b, bool useSpecialised) {
  const LightingKernelTable& k = kernels();
  initAccumulators(u, b);
  for (int i = 0; i < u.numLights; ++i) {
    const LightUniforms& L = u.lights[static_cast<size_t>(i)];
    if (useSpecialised)
      k.specialised[static_cast<size_t>(k.flagsFor(u, L))](u, L, b);
    else
      k.generic(u, L, b);
  }
}

std::string describeLightKernels(const LightingUniforms& u) {
  std::string s;
  for (int i = 0; i < u.numLights; ++i) {
    const LightUniforms& L = u.lights[static_cast<size_t>(i)];
    if (!s.empty()) s += ',';
    s += L.directional ? "dir" : "pos";
    if (L.spot) s += "+spot";
    if (L.attenuated && !L.directional) s += "+att";
    if (kernels().hasNoSpecular(u, L)) s += "-nospec";
  }
  return s.empty() ? "none" : s;
}

}  // namespace fgl
