// The exact mode's vertex stage: the GL spec's transform and lighting
// equations (§2.11, §2.14.1) evaluated in double precision from matrices that
// were themselves composed in double. Rasterisation after it is shared with
// the other modes (coverage is exact in fixed point; interpolation is float).
#pragma once

#include <array>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "vertex/vertex_types.hpp"

namespace fgl {

struct ExactLight {
  glm::dvec4 position{0, 0, 1, 0};  // eye space
  glm::dvec3 spotDirection{0, 0, -1};
  double cosCutoff = -1;
  bool spot = false;
  double kc = 1, kl = 0, kq = 0, spotExponent = 0;
  glm::dvec3 ambient{0}, diffuse{0}, specular{0};
};

struct ExactMaterial {
  glm::dvec4 ambient{0}, diffuse{0}, specular{0}, emission{0};
  double shininess = 0;
};

struct ExactUniforms {
  glm::dmat4 mvp{1.0}, modelview{1.0};
  glm::dmat3 normalMatrix{1.0};  // inverse transpose of the modelview's upper 3x3
  double rescale = 1.0;          // GL_RESCALE_NORMAL factor
  bool normalize = false, rescaleNormal = false;
  bool lighting = false;
  int numLights = 0;
  std::array<ExactLight, 8> lights{};
  glm::dvec3 modelAmbient{0.2};
  std::array<ExactMaterial, 2> material{};
  uint8_t colorMaterial[2]{};  // ColorMaterialBits (lighting/lighting.hpp)
  bool twoSide = false, separateSpecular = false, localViewer = false;
  std::array<glm::dvec4, 8> userPlanes{};  // clip space
  uint32_t userPlaneMask = 0;
  // Viewport in the reference's Y-down window space.
  double sx = 0, sy = 0, sz = 0, tx = 0, ty = 0, tz = 0;
  bool clampVertexColor = true;
};

struct BatchInputs;

void processVerticesExact(const ExactUniforms& u, const BatchInputs& inputs, const RawVertex* in, int count,
                          ProcessedVertex* out);

}  // namespace fgl
