// The texturing part of the derived state: which coordinates the vertex
// program generates and transforms, and what the fragment stage samples.
#include <cmath>
#include <cstring>

#include "core/derived_state.hpp"

namespace fgl {

void deriveTexCoords(GLState& st, const tex::ActiveTexture& active, DerivedState& d) {
  TexCoordUniforms& u = d.texcoords;
  u = TexCoordUniforms{};
  // The reference's fixed-function programs read and write texture coordinates
  // only for an enabled unit (an incomplete texture still counts: it samples the
  // fallback); texgen and the texture matrix are ignored otherwise.
  d.texturing = active.target != 0;
  d.texture = active;
  if (!d.texturing) return;
  static constexpr GLenum kGenCaps[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
  for (size_t c = 0; c < 4; ++c) {
    if (!st.trackedCaps.enabled[static_cast<size_t>(TrackedCaps::indexOf(kGenCaps[c]))]) continue;
    const tex::TexGen& g = st.texture.gen[c];
    u.genMode[c] = g.mode;
    u.objectPlane[c] = g.objectPlane;
    u.eyePlane[c] = g.eyePlane;
    u.texgen = true;
    if (g.mode == GL_EYE_LINEAR || g.mode == GL_SPHERE_MAP) u.needEye = true;
    if (g.mode == GL_SPHERE_MAP) u.needNormal = true;
  }
  Matrix& tm = st.transform.texture.top();
  tm.analyse();
  u.textureMatrix = !tm.isIdentity();
  std::memcpy(u.matrix, tm.data(), sizeof(u.matrix));
}

// The sphere map's normal follows the vertex program's eye-space normal rules
// (texgen that needs eye coordinates puts the whole program in eye space).
void deriveTexGenNormal(GLState& st, DerivedState& d) {
  TexCoordUniforms& u = d.texcoords;
  if (!u.needNormal) return;
  Matrix& mv = st.transform.modelview.top();
  u.normalize = st.transform.normalize;
  u.rescale = !u.normalize && st.transform.rescaleNormal;
  u.normalScale = 1.0f;
  std::memcpy(d.modelviewInverse, mv.inverse(), sizeof(d.modelviewInverse));
  if (!mv.isLengthPreserving()) {
    const float* inv = mv.inverse();
    float f = inv[2] * inv[2] + inv[6] * inv[6] + inv[10] * inv[10];
    if (f < 1e-12f) f = 1.0f;
    u.normalScale = 1.0f / std::sqrt(f);
  }
}

}  // namespace fgl
