#include "vertex/texcoords.hpp"

#include <cstring>

#include "lighting/reference_math.hpp"

namespace fgl {
namespace {

// The program's DP4 after lower_fdot: components summed from the last to the first, unfused.
inline float dot4s(const float* a, const float* b) {
  return ((a[3] * b[3] + a[2] * b[2]) + a[1] * b[1]) + a[0] * b[0];
}

// MUL then three MADs down the columns (the transposed-matrix form the program uses).
inline void transformByColumns(const float* m, const float p[4], float out[4]) {
  for (int j = 0; j < 4; ++j) out[j] = ((p[0] * m[j] + p[1] * m[4 + j]) + p[2] * m[8 + j]) + p[3] * m[12 + j];
}

// v * rsq(dot3(v, v)): the program's normalize (DP3, RSQ, MUL).
inline void normalize3(const float v[3], float out[3]) {
  const float s = refmath::rsq(refmath::dot3s(v, v));
  for (int i = 0; i < 3; ++i) out[i] = v[i] * s;
}

// The sphere-map coordinates: r = u - 2(n.u)n, m = 2 sqrt(rx^2 + ry^2 + (rz+1)^2),
// s,t = r/m + 1/2, in the program's order (1/m as rsq(...) * 0.5).
void sphereMap(const float n[3], const float u[3], float out[2]) {
  float d = refmath::dot3s(n, u);
  d = d + d;
  float r[3];
  for (int i = 0; i < 3; ++i) r[i] = -d * n[i] + u[i];
  const float t[3] = {r[0] + 0.0f, r[1] + 0.0f, r[2] + 1.0f};
  const float invM = refmath::rsq(refmath::dot3s(t, t)) * 0.5f;
  out[0] = r[0] * invM + 0.5f;
  out[1] = r[1] * invM + 0.5f;
}

}  // namespace

void computeTexCoords(const TexCoordUniforms& u, const float* modelview, const float* modelviewInverse,
                      const RawVertex* in, int count, ProcessedVertex* out) {
  for (int v = 0; v < count; ++v) {
    const RawVertex& r = in[v];
    float tc[4];
    std::memcpy(tc, r.texCoord, sizeof(tc));
    if (u.texgen) {
      float eye[4] = {0, 0, 0, 0};
      if (u.needEye) transformByColumns(modelview, r.position, eye);
      float sphere[2] = {0, 0};
      if (u.needNormal) {
        float n[3];
        for (int i = 0; i < 3; ++i) n[i] = refmath::dot3s(r.normal, modelviewInverse + 4 * i);
        if (u.normalize) {
          normalize3(n, n);
        } else if (u.rescale) {
          for (float& c : n) c = c * u.normalScale;
        }
        float eyeUnit[3];
        normalize3(eye, eyeUnit);
        sphereMap(n, eyeUnit, sphere);
      }
      for (int c = 0; c < 4; ++c) {
        switch (u.genMode[static_cast<size_t>(c)]) {
          case GL_OBJECT_LINEAR: tc[c] = dot4s(r.position, u.objectPlane[static_cast<size_t>(c)].data()); break;
          case GL_EYE_LINEAR: tc[c] = dot4s(eye, u.eyePlane[static_cast<size_t>(c)].data()); break;
          case GL_SPHERE_MAP: tc[c] = sphere[c & 1]; break;  // (only valid for s and t)
          default: break;
        }
      }
    }
    if (u.textureMatrix) {
      float t[4];
      transformByColumns(u.matrix, tc, t);
      std::memcpy(tc, t, sizeof(tc));
    }
    std::memcpy(out[v].texCoord, tc, sizeof(tc));
  }
}

}  // namespace fgl
