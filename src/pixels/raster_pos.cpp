// Raster position: transform, clip tests, viewport and lighting of one point in
// the reference's CPU order (Mesa's rastpos.c does the same computations; this
// is an independent implementation of them).
#include "pixels/raster_pos.hpp"

#include <algorithm>
#include <cmath>

namespace fgl {
namespace {

float dot3(const float* a, const float* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

void normalize3(float v[3]) {
  const float len2 = dot3(v, v);
  if (len2 != 0.0f) {
    const float inv = 1.0f / std::sqrt(len2);
    for (int i = 0; i < 3; ++i) v[i] = v[i] * inv;
  }
}

// out = M * p (column-major M), summed left to right as the reference does.
void transformPoint(float out[4], const float* m, const float p[4]) {
  for (int r = 0; r < 4; ++r) out[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r] * p[3];
}

// The reference's TRANSFORM_NORMAL: n times the upper 3x3 of m, row-vector style.
void transformNormal(float out[3], const float n[3], const float* m) {
  out[0] = n[0] * m[0] + n[1] * m[1] + n[2] * m[2];
  out[1] = n[0] * m[4] + n[1] * m[5] + n[2] * m[6];
  out[2] = n[0] * m[8] + n[1] * m[9] + n[2] * m[10];
}

float clamp01(float v) { return std::clamp(v, 0.0f, 1.0f); }

// Whether the reference lights in eye space (otherwise the lights move into
// object space and normals stay as given).
bool needEyeCoords(const GLState& st) {
  const LightingState& ls = st.lighting;
  if (!ls.enabled) return false;
  bool positionalOrSpot = false, positional = false;
  for (const Light& l : ls.lights) {
    if (!l.enabled) continue;
    positional = positional || l.eyePosition[3] != 0.0f;
    positionalOrSpot = positionalOrSpot || l.eyePosition[3] != 0.0f || l.spotCutoff != 180.0f;
  }
  if (positional || positionalOrSpot || ls.localViewer || ls.colorControl == GL_SEPARATE_SPECULAR_COLOR) return true;
  return !st.transform.modelview.top().isLengthPreserving();
}

// Front-face lighting of the raster position. `vertex` is the position the
// reference uses: the object-space one (also when it lights in eye space).
void shade(GLState& st, bool eyeCoords, const float vertex[4], const float normal[3], Vec4& color, Vec4& secondary) {
  const LightingState& ls = st.lighting;
  const Material& mat = ls.material[0];
  Matrix& mv = st.transform.modelview.top();
  float eyeZ[3] = {0, 0, 1};
  if (!eyeCoords) {
    const float z[3] = {0, 0, 1};
    transformNormal(eyeZ, z, mv.data());
  }
  float diffuse[4], specular[4] = {0, 0, 0, 1};
  for (int c = 0; c < 3; ++c) diffuse[c] = mat.emission[c] + mat.ambient[c] * ls.modelAmbient[c];
  diffuse[3] = clamp01(mat.diffuse[3]);
  for (const Light& l : ls.lights) {
    if (!l.enabled) continue;
    const bool positional = l.eyePosition[3] != 0.0f, spot = l.spotCutoff != 180.0f;
    float pos[4];
    if (eyeCoords) {
      for (int c = 0; c < 4; ++c) pos[c] = l.eyePosition[c];
    } else {
      const float e[4] = {l.eyePosition[0], l.eyePosition[1], l.eyePosition[2], l.eyePosition[3]};
      transformPoint(pos, mv.inverse(), e);
    }
    float spotDir[3] = {l.eyeSpotDirection[0], l.eyeSpotDirection[1], l.eyeSpotDirection[2]};
    if (spot) {
      if (!eyeCoords) {
        float d[3] = {spotDir[0], spotDir[1], spotDir[2]};
        normalize3(d);
        transformNormal(spotDir, d, mv.data());
      }
      normalize3(spotDir);
    }
    float vp[3], attenuation = 1.0f;
    if (!positional) {
      for (int c = 0; c < 3; ++c) vp[c] = pos[c];
      normalize3(vp);
      if (spot) {
        const float pvDotDir = -dot3(vp, spotDir);
        attenuation = pvDotDir > l.cosCutoff ? std::pow(pvDotDir, l.spotExponent) : 0.0f;
      }
    } else {
      const float wInv = 1.0f / pos[3];
      for (int c = 0; c < 3; ++c) pos[c] = pos[c] * wInv;
      for (int c = 0; c < 3; ++c) vp[c] = pos[c] - vertex[c];
      const float d = std::sqrt(dot3(vp, vp));
      if (d > 1.0e-6f) {
        const float invd = 1.0f / d;
        for (float& c : vp) c = c * invd;
      }
      attenuation = 1.0f / (l.constantAttenuation + d * (l.linearAttenuation + d * l.quadraticAttenuation));
      if (spot) {
        const float pvDotDir = -dot3(vp, spotDir);
        if (pvDotDir < l.cosCutoff) continue;
        attenuation = attenuation * std::pow(pvDotDir, l.spotExponent);
      }
    }
    if (attenuation < 1e-3f) continue;
    float matAmbient[3], matDiffuse[3], matSpecular[3];
    for (int c = 0; c < 3; ++c) {
      matAmbient[c] = l.ambient[c] * mat.ambient[c];
      matDiffuse[c] = l.diffuse[c] * mat.diffuse[c];
      matSpecular[c] = l.specular[c] * mat.specular[c];
    }
    const float nDotVP = dot3(normal, vp);
    if (nDotVP < 0.0f) {
      for (int c = 0; c < 3; ++c) diffuse[c] = diffuse[c] + attenuation * matAmbient[c];
      continue;
    }
    float diffuseContrib[3], specularContrib[3] = {0, 0, 0};
    for (int c = 0; c < 3; ++c) diffuseContrib[c] = matAmbient[c] + nDotVP * matDiffuse[c];
    float h[3];
    if (ls.localViewer) {
      float v[3] = {vertex[0], vertex[1], vertex[2]};
      normalize3(v);
      for (int c = 0; c < 3; ++c) h[c] = vp[c] - v[c];
      normalize3(h);
    } else if (positional) {
      for (int c = 0; c < 3; ++c) h[c] = vp[c] + eyeZ[c];
      normalize3(h);
    } else {
      float vpn[3] = {pos[0], pos[1], pos[2]};
      normalize3(vpn);
      for (int c = 0; c < 3; ++c) h[c] = vpn[c] + eyeZ[c];
      normalize3(h);
    }
    const float nDotH = dot3(normal, h);
    if (nDotH > 0.0f) {
      const float coef = std::pow(nDotH, mat.shininess);
      if (coef > 1.0e-10f) {
        float* target = ls.colorControl == GL_SEPARATE_SPECULAR_COLOR ? specularContrib : diffuseContrib;
        for (int c = 0; c < 3; ++c) target[c] = target[c] + coef * matSpecular[c];
      }
    }
    for (int c = 0; c < 3; ++c) {
      diffuse[c] = diffuse[c] + attenuation * diffuseContrib[c];
      specular[c] = specular[c] + attenuation * specularContrib[c];
    }
  }
  for (int c = 0; c < 4; ++c) {
    color[static_cast<size_t>(c)] = clamp01(diffuse[c]);
    secondary[static_cast<size_t>(c)] = clamp01(specular[c]);
  }
}

// rastpos.c's texgen for the raster position: every coordinate whose texgen is
// enabled (whether or not a texture is), in C float order, the sphere-map
// terms from the normalised eye position.
void rasterTexGen(const GLState& st, const float obj[4], const float eye[4], const float normal[3], float tc[4]) {
  static constexpr GLenum kGenCaps[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q};
  float u[3] = {eye[0], eye[1], eye[2]};
  float len = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  if (len != 0.0f) {
    len = 1.0f / std::sqrt(len);
    for (float& c : u) c *= len;
  }
  const float twoNu = 2.0f * (normal[0] * u[0] + normal[1] * u[1] + normal[2] * u[2]);
  const float r[3] = {u[0] - normal[0] * twoNu, u[1] - normal[1] * twoNu, u[2] - normal[2] * twoNu};
  const float m = r[0] * r[0] + r[1] * r[1] + (r[2] + 1.0f) * (r[2] + 1.0f);
  const float mInv = m > 0.0f ? 0.5f * (1.0f / std::sqrt(m)) : 0.0f;
  for (size_t c = 0; c < 4; ++c) {
    if (!st.trackedCaps.enabled[static_cast<size_t>(TrackedCaps::indexOf(kGenCaps[c]))]) continue;
    const tex::TexGen& g = st.texture.gen[c];
    const auto dot4 = [](const float* a, const std::array<float, 4>& b) {
      return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    };
    switch (g.mode) {
      case GL_OBJECT_LINEAR: tc[c] = dot4(obj, g.objectPlane); break;
      case GL_EYE_LINEAR: tc[c] = dot4(eye, g.eyePlane); break;
      case GL_SPHERE_MAP: if (c < 2) tc[c] = r[c] * mInv + 0.5f; break;
      default: break;
    }
  }
}

}  // namespace

void computeRasterPos(GLState& st, Mode mode, const float obj[4], bool texgenNeedsEye) {
  CurrentAttribs& cur = st.current;
  Matrix& mv = st.transform.modelview.top();
  float eye[4], clip[4];
  transformPoint(eye, mv.data(), obj);
  transformPoint(clip, st.transform.projection.top().data(), eye);
  const bool inside = !(clip[2] < -clip[3]) && !(clip[2] > clip[3]) &&
                      !(clip[0] > clip[3] || clip[0] < -clip[3] || clip[1] > clip[3] || clip[1] < -clip[3]);
  if (!inside) {
    cur.rasterPosValid = false;
    return;
  }
  for (int p = 0; p < kMaxClipPlanes; ++p) {
    if (!(st.transform.clipPlanesEnabled & (1u << p))) continue;
    const auto& plane = st.transform.eyeClipPlanes[static_cast<size_t>(p)];
    // The reference tests the clip-space position against the planes it keeps
    // in clip space; the planes here are eye-space, so test the eye position.
    if (eye[0] * plane[0] + eye[1] * plane[1] + eye[2] * plane[2] + eye[3] * plane[3] < 0.0f) {
      cur.rasterPosValid = false;
      return;
    }
  }
  const float d = clip[3] == 0.0f ? 1.0f : 1.0f / clip[3];
  const float ndc[3] = {clip[0] * d, clip[1] * d, clip[2] * d};
  const ViewportState& vp = st.viewport;
  const float halfW = 0.5f * static_cast<float>(vp.width), halfH = 0.5f * static_cast<float>(vp.height);
  const float scaleZ = static_cast<float>(0.5 * (vp.farVal - vp.nearVal));
  const float translateZ = static_cast<float>(0.5 * (vp.nearVal + vp.farVal));
  cur.rasterPos = {ndc[0] * halfW + (halfW + static_cast<float>(vp.x)), ndc[1] * halfH + (halfH + static_cast<float>(vp.y)),
                   ndc[2] * scaleZ + translateZ, clip[3]};
  cur.rasterDistance = std::sqrt(eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]);
  // The normal for lighting and texgen: in eye space when the reference needs eye
  // coordinates (lighting's reasons, or texgen that needs them).
  const bool eyeCoords = needEyeCoords(st) || texgenNeedsEye;
  float rasterNormal[3] = {cur.normal[0], cur.normal[1], cur.normal[2]};
  if (eyeCoords) {
    const float n[3] = {cur.normal[0], cur.normal[1], cur.normal[2]};
    transformNormal(rasterNormal, n, mv.inverse());
  }
  if (st.lighting.enabled) {
    float norm[3] = {rasterNormal[0], rasterNormal[1], rasterNormal[2]};
    // The reference passes the object-space position even when it lights in
    // eye space; the spec modes use the position that matches the lights.
    const bool specPosition = mode != Mode::Reference && eyeCoords;
    shade(st, eyeCoords, specPosition ? eye : obj, norm, cur.rasterColor, cur.rasterSecondaryColor);
  } else {
    cur.rasterColor = cur.color;
    cur.rasterSecondaryColor = cur.secondaryColor;
  }
  float tc[4];
  float t[4] = {cur.texCoord[0], cur.texCoord[1], cur.texCoord[2], cur.texCoord[3]};
  rasterTexGen(st, obj, eye, rasterNormal, t);
  transformPoint(tc, st.transform.texture.top().data(), t);
  cur.rasterTexCoord = {tc[0], tc[1], tc[2], tc[3]};
  cur.rasterPosValid = true;
}

void windowRasterPos(GLState& st, float x, float y, float z) {
  CurrentAttribs& cur = st.current;
  const ViewportState& vp = st.viewport;
  const float z2 = static_cast<float>(static_cast<double>(clamp01(z)) * (vp.farVal - vp.nearVal) + vp.nearVal);
  cur.rasterPos = {x, y, z2, 1.0f};
  cur.rasterPosValid = true;
  cur.rasterDistance = 0.0f;
  for (size_t c = 0; c < 4; ++c) {
    cur.rasterColor[c] = clamp01(cur.color[c]);
    cur.rasterSecondaryColor[c] = clamp01(cur.secondaryColor[c]);
  }
  cur.rasterTexCoord = cur.texCoord;
}

}  // namespace fgl
