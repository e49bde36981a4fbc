#include "vertex/vertex_processor.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "lighting/reference_math.hpp"

namespace fgl {
namespace {

// The generated vertex program's matrix transform: one MUL, then three MADs,
// each rounded (x*M[j] + y*M[4+j]) + z*M[8+j] + w*M[12+j].
inline void transformByColumns(const float* m, const float p[4], float out[4]) {
  for (int j = 0; j < 4; ++j) out[j] = ((p[0] * m[j] + p[1] * m[4 + j]) + p[2] * m[8 + j]) + p[3] * m[12 + j];
}

void lightVertices(const DerivedState& d, const RawVertex* in, int count, ProcessedVertex* out,
                   PipelineScratch& s, bool useSpecialised) {
  const size_t n = static_cast<size_t>(count);
  s.normals.resize(n * 3);
  s.acc.resize(n * 16);
  if (d.needEyePosition) s.eye.resize(n * 4);
  const bool needColors = (d.lightingUniforms.colorMaterial[0] | d.lightingUniforms.colorMaterial[1]) != 0;
  if (needColors) s.colors.resize(n * 4);

  auto* normals = reinterpret_cast<float(*)[3]>(s.normals.data());
  auto* eye = reinterpret_cast<float(*)[4]>(s.eye.data());
  auto* colors = reinterpret_cast<float(*)[4]>(s.colors.data());
  for (int v = 0; v < count; ++v) {
    const RawVertex& r = in[v];
    if (d.needEyePosition) transformByColumns(d.modelview, r.position, eye[v]);
    if (needColors) std::memcpy(colors[v], r.color, sizeof(float) * 4);
    float nrm[3] = {r.normal[0], r.normal[1], r.normal[2]};
    if (d.transformNormals) {
      const float* inv = d.modelviewInverse;
      float t[3];
      for (int i = 0; i < 3; ++i) t[i] = refmath::dot3s(nrm, inv + 4 * i);
      std::memcpy(nrm, t, sizeof(t));
    }
    if (d.normalize) {
      float len2 = refmath::dot3s(nrm, nrm);
      // Spec mode: the unit normal exists for every nonzero finite normal, but its squared length
      // underflows (|n| < ~1e-19) or overflows (|n| > ~1e19) in float; divide by the largest
      // component first (exact in direction) so such normals still normalise.
      if (d.mode == Mode::Spec && !(len2 >= 1.17549435e-38f && len2 <= 3.40282347e38f)) {
        const float m = std::max(std::fabs(nrm[0]), std::max(std::fabs(nrm[1]), std::fabs(nrm[2])));
        if (m > 0.0f && m <= 3.40282347e38f) {
          for (float& c : nrm) c = c / m;
          len2 = refmath::dot3s(nrm, nrm);
        }
      }
      const float len = refmath::rsq(len2);
      for (float& c : nrm) c = c * len;
    } else if (d.scaleNormals) {
      for (float& c : nrm) c = c * d.normalScale;
    }
    std::memcpy(normals[v], nrm, sizeof(nrm));
  }

  auto* acc = reinterpret_cast<float(*)[4]>(s.acc.data());
  LightingBatch b;
  b.count = count;
  b.normal = normals;
  b.eye = d.needEyePosition ? eye : nullptr;
  b.color = needColors ? colors : nullptr;
  // Four planar accumulator arrays: front primary/secondary, back primary/secondary.
  float (*front0)[4] = acc;
  float (*front1)[4] = acc + n;
  float (*back0)[4] = acc + 2 * n;
  float (*back1)[4] = acc + 3 * n;
  b.front0 = front0;
  b.front1 = front1;
  b.back0 = back0;
  b.back1 = back1;
  lightBatch(d.lightingUniforms, b, useSpecialised);

  const bool separate = d.lightingUniforms.separateSpecular;
  const bool twoSide = d.lightingUniforms.twoSide;
  for (int v = 0; v < count; ++v) {
    ProcessedVertex& o = out[v];
    std::memcpy(o.front[0], front0[v], sizeof(float) * 4);
    if (separate) std::memcpy(o.front[1], front1[v], sizeof(float) * 4);
    if (twoSide) {
      std::memcpy(o.back[0], back0[v], sizeof(float) * 4);
      if (separate) std::memcpy(o.back[1], back1[v], sizeof(float) * 4);
    }
  }
}

}  // namespace

void processVertices(const DerivedState& d, const BatchInputs& inputs, const RawVertex* in, int count,
                     ProcessedVertex* out, PipelineScratch& scratch, bool useSpecialised) {
  const bool constantColors = inputs.constantColors(d);
  for (int v = 0; v < count; ++v) {
    const RawVertex& r = in[v];
    ProcessedVertex& o = out[v];
    transformByColumns(d.mvp, r.position, o.clip);
    o.clipMask = computeClipMask(o.clip, d.userPlanes, d.userPlaneMask);
    d.viewport.applyFused(o.clip, o.window);
    std::memcpy(o.texCoord, r.texCoord, sizeof(o.texCoord));
    o.edgeFlag = r.edgeFlag;
    if (constantColors) {
      std::memcpy(o.front[0], inputs.currentColor, sizeof(float) * 4);
      std::memcpy(o.front[1], inputs.currentSecondaryColor, sizeof(float) * 4);
    } else if (!d.lighting) {
      std::memcpy(o.front[0], r.color, sizeof(float) * 4);
      std::memcpy(o.front[1], r.secondaryColor, sizeof(float) * 4);
    } else {
      o.front[1][0] = o.front[1][1] = o.front[1][2] = 0.0f;
      o.front[1][3] = 1.0f;
    }
    std::memcpy(o.back, o.front, sizeof(o.back));
  }
  if (d.lighting) lightVertices(d, in, count, out, scratch, useSpecialised);
  if (d.clampVertexColor && !constantColors) {
    for (int v = 0; v < count; ++v) {
      ProcessedVertex& o = out[v];
      for (int s = 0; s < 2; ++s)
        for (int c = 0; c < 4; ++c) {
          o.front[s][c] = refmath::clampVertexColor(o.front[s][c]);
          o.back[s][c] = refmath::clampVertexColor(o.back[s][c]);
        }
    }
  }
}

void computeFogCoordinates(const DerivedState& d, const RawVertex* in, int count, ProcessedVertex* out) {
  // |z_eye|: the z of the eye position when lighting computed it (a column
  // transform), else a DP4 of the position with the modelview's third row.
  // Radial distance: 1/rsq(dot3(eye, eye)) from the full eye position.
  const float* m = d.modelview;
  const bool radial = d.fogDistance == 0x855B;  // GL_EYE_RADIAL_NV
  const bool fromEye = (d.lighting && d.needEyePosition) || radial;
  for (int v = 0; v < count; ++v) {
    const float* p = in[v].position;
    if (!d.fogFromDepth) {
      out[v].fog = 0.0f;  // |fog coordinate|; glFogCoord is not exported, so it stays 0
      continue;
    }
    float eye[3];
    if (fromEye) {
      for (int j = 0; j < 3; ++j) eye[j] = ((p[0] * m[j] + p[1] * m[4 + j]) + p[2] * m[8 + j]) + p[3] * m[12 + j];
    } else {
      eye[2] = ((p[3] * m[14] + p[2] * m[10]) + p[1] * m[6]) + p[0] * m[2];
    }
    if (radial) {
      const float rsq = 1.0f / std::sqrt(refmath::dot3s(eye, eye));
      out[v].fog = 1.0f / rsq;
    } else {
      out[v].fog = d.fogDistance == GL_EYE_PLANE ? eye[2] : std::fabs(eye[2]);
    }
  }
}

}  // namespace fgl
