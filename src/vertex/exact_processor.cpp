#include "vertex/exact_processor.hpp"

#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "lighting/lighting.hpp"
#include "vertex/vertex_processor.hpp"

namespace fgl {
namespace {

// The spec's a ⊙ b = max(a·b, 0).
double dotClamped(const glm::dvec3& a, const glm::dvec3& b) { return std::max(glm::dot(a, b), 0.0); }

glm::dvec3 unitOrZero(const glm::dvec3& v) {
  const double len = glm::length(v);
  return len > 0.0 ? v / len : glm::dvec3(0.0);
}

// Colour clamp of §2.14.6; NaN (undefined by the spec) becomes 0.
float clampColor(double c) {
  if (!(c > 0.0)) return 0.0f;
  return c < 1.0 ? static_cast<float>(c) : 1.0f;
}

struct FaceResult {
  glm::dvec4 primary;
  glm::dvec3 secondary;
};

FaceResult lightFace(const ExactUniforms& u, int face, const glm::dvec3& n, const glm::dvec3& eye,
                     const float* vertexColor) {
  ExactMaterial m = u.material[static_cast<size_t>(face)];
  const uint8_t cm = u.colorMaterial[face];
  const glm::dvec4 vc(vertexColor[0], vertexColor[1], vertexColor[2], vertexColor[3]);
  if (cm & kCmAmbient) m.ambient = vc;
  if (cm & kCmDiffuse) m.diffuse = vc;
  if (cm & kCmSpecular) m.specular = vc;
  if (cm & kCmEmission) m.emission = vc;

  glm::dvec3 primary = glm::dvec3(m.emission) + glm::dvec3(m.ambient) * u.modelAmbient;
  glm::dvec3 secondary(0.0);
  const glm::dvec3 toEye = u.localViewer ? unitOrZero(-eye) : glm::dvec3(0, 0, 1);
  for (int i = 0; i < u.numLights; ++i) {
    const ExactLight& L = u.lights[static_cast<size_t>(i)];
    glm::dvec3 vp;
    double att = 1.0;
    if (L.position.w != 0.0) {
      const glm::dvec3 p = glm::dvec3(L.position) / L.position.w;
      const glm::dvec3 d = p - eye;
      const double dist = glm::length(d);
      vp = unitOrZero(d);
      att = 1.0 / (L.kc + L.kl * dist + L.kq * dist * dist);
    } else {
      vp = unitOrZero(glm::dvec3(L.position));
    }
    double spot = 1.0;
    if (L.spot) {
      const double s = dotClamped(-vp, unitOrZero(L.spotDirection));
      spot = (s >= L.cosCutoff) ? std::pow(s, L.spotExponent) : 0.0;  // pow(0, 0) = 1
    }
    const double nl = dotClamped(n, vp);
    double specular = 0.0;
    if (nl != 0.0) {
      const glm::dvec3 h = unitOrZero(vp + toEye);
      specular = std::pow(dotClamped(n, h), m.shininess);
    }
    const double w = att * spot;
    const glm::dvec3 amb = glm::dvec3(m.ambient) * L.ambient;
    const glm::dvec3 dif = glm::dvec3(m.diffuse) * L.diffuse * nl;
    const glm::dvec3 spe = glm::dvec3(m.specular) * L.specular * specular;
    primary += w * (amb + dif);
    if (u.separateSpecular)
      secondary += w * spe;
    else
      primary += w * spe;
  }
  return FaceResult{glm::dvec4(primary, m.diffuse.a), secondary};
}

}  // namespace

void processVerticesExact(const ExactUniforms& u, const BatchInputs& inputs, const RawVertex* in, int count,
                          ProcessedVertex* out) {
  const bool constantColors = !u.lighting && !inputs.colorVaries;
  for (int v = 0; v < count; ++v) {
    const RawVertex& r = in[v];
    ProcessedVertex& o = out[v];
    const glm::dvec4 obj(r.position[0], r.position[1], r.position[2], r.position[3]);
    const glm::dvec4 clip = u.mvp * obj;
    for (int k = 0; k < 4; ++k) o.clip[k] = static_cast<float>(clip[k]);
    uint32_t mask = 0;
    if (clip.x > clip.w) mask |= 1u << 0;
    if (0.0 > clip.x + clip.w) mask |= 1u << 1;
    if (clip.y > clip.w) mask |= 1u << 2;
    if (0.0 > clip.y + clip.w) mask |= 1u << 3;
    if (0.0 > clip.z + clip.w) mask |= 1u << 4;
    if (clip.z > clip.w) mask |= 1u << 5;
    for (uint32_t m = u.userPlaneMask; m != 0; m &= m - 1) {
      const int i = __builtin_ctz(m);
      if (0.0 > glm::dot(u.userPlanes[static_cast<size_t>(i)], clip)) mask |= 1u << (6 + i);
    }
    o.clipMask = mask;
    const double invW = 1.0 / clip.w;
    o.window[0] = static_cast<float>(clip.x * invW * u.sx + u.tx);
    o.window[1] = static_cast<float>(clip.y * invW * u.sy + u.ty);
    o.window[2] = static_cast<float>(clip.z * invW * u.sz + u.tz);
    o.window[3] = static_cast<float>(invW);
    std::memcpy(o.texCoord, r.texCoord, sizeof(o.texCoord));
    o.edgeFlag = r.edgeFlag;

    if (constantColors) {
      std::memcpy(o.front[0], inputs.currentColor, sizeof(float) * 4);
      std::memcpy(o.front[1], inputs.currentSecondaryColor, sizeof(float) * 4);
      std::memcpy(o.back, o.front, sizeof(o.back));
      continue;
    }
    if (!u.lighting) {
      for (int c = 0; c < 4; ++c) {
        o.front[0][c] = u.clampVertexColor ? clampColor(r.color[c]) : r.color[c];
        o.front[1][c] = u.clampVertexColor ? clampColor(r.secondaryColor[c]) : r.secondaryColor[c];
      }
      std::memcpy(o.back, o.front, sizeof(o.back));
      continue;
    }
    const glm::dvec3 eye = glm::dvec3(u.modelview * obj);
    glm::dvec3 n = u.normalMatrix * glm::dvec3(r.normal[0], r.normal[1], r.normal[2]);
    if (u.normalize)
      n = unitOrZero(n);
    else if (u.rescaleNormal)
      n *= u.rescale;
    for (int face = 0; face < (u.twoSide ? 2 : 1); ++face) {
      const FaceResult f = lightFace(u, face, face == 0 ? n : -n, eye, r.color);
      float (*dst)[4] = face == 0 ? o.front : o.back;
      for (int c = 0; c < 4; ++c) dst[0][c] = clampColor(f.primary[c]);
      for (int c = 0; c < 3; ++c) dst[1][c] = clampColor(f.secondary[c]);
      dst[1][3] = 1.0f;
    }
    if (!u.twoSide) std::memcpy(o.back, o.front, sizeof(o.back));
  }
}

}  // namespace fgl
