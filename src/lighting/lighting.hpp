// Per-vertex lighting: the GL 1.x lighting equation evaluated in the reference's
// operation order (research/mesa-reference.md §3.2), one specialised kernel per
// light kind, run light by light over a whole vertex batch.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>

namespace fgl {

// Bits naming which material properties of a face follow the vertex colour.
enum ColorMaterialBits : uint8_t { kCmAmbient = 1, kCmDiffuse = 2, kCmSpecular = 4, kCmEmission = 8 };

// One enabled light as the vertex program sees it (values already in the
// lighting space: eye space, or object space when the reference uses it).
struct LightUniforms {
  float position[4]{};            // positional: xyz divided by w (w kept)
  float positionNormalized[3]{};  // directional: normalised position
  float halfVector[3]{};          // directional light + infinite viewer
  float spotDirection[3]{};       // normalised twice, as the reference does
  float cosCutoff = -1;
  float kc = 1, kl = 0, kq = 0, spotExponent = 0;
  float ambient[3]{}, diffuse[3]{}, specular[3]{};  // light colours (for colour material)
  // Light x material products per face (unused components of a colour-material face).
  float productAmbient[2][3]{}, productDiffuse[2][3]{}, productSpecular[2][3]{};
  bool directional = true, spot = false, attenuated = false;
};

enum class LightingMode : uint8_t { Reference, Spec };

// Everything the lighting kernels read, derived once per validation.
struct LightingUniforms {
  int numLights = 0;
  std::array<LightUniforms, 8> lights{};
  float sceneColor[2][4]{};     // e + a_cs * a_cm per face, w = diffuse alpha
  float modelAmbient[3]{};
  float materialAmbient[2][3]{}, materialEmission[2][3]{};  // for colour-material scene colour
  float materialDiffuseAlpha[2]{1, 1};
  float shininess[2]{};
  uint8_t colorMaterial[2]{};   // ColorMaterialBits per face
  bool twoSide = false, separateSpecular = false, localViewer = false;
  bool shininessZero = true;    // the reference's "degenerate LIT" key
  LightingMode mode = LightingMode::Reference;
};

// Structure-of-arrays view of a vertex batch for lighting. Accumulators hold
// rgba; back arrays are used only with two-sided lighting.
struct LightingBatch {
  int count = 0;
  const float (*normal)[3] = nullptr;   // transformed (and normalised/rescaled) normals
  const float (*eye)[4] = nullptr;      // eye (or object) space positions; positional lights / local viewer
  const float (*color)[4] = nullptr;    // vertex colours (colour material)
  float (*front0)[4] = nullptr, (*front1)[4] = nullptr;
  float (*back0)[4] = nullptr, (*back1)[4] = nullptr;
};

// Runs the lighting equation for every vertex of the batch, writing unclamped
// primary/secondary colours. useSpecialised=false forces the generic kernel
// (tests prove both give identical bits).
void lightBatch(const LightingUniforms& uniforms, const LightingBatch& batch, bool useSpecialised = true);

// Which kernel each light uses, for the printable pipeline key.
std::string describeLightKernels(const LightingUniforms& uniforms);

}  // namespace fgl
