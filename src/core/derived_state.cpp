#include "core/derived_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/matrix.hpp>

#include "lighting/reference_math.hpp"
#include "raster/shade.hpp"

namespace fgl {
namespace {

// Mesa's CPU-side NORMALIZE_3FV: C-order dot, leave a zero vector alone.
void normalize3c(float v[3]) {
  float len = refmath::dot3c(v, v);
  if (len != 0.0f) {
    len = 1.0f / std::sqrt(len);
    v[0] *= len;
    v[1] *= len;
    v[2] *= len;
  }
}

uint8_t colorMaterialBits(GLenum mode) {
  switch (mode) {
    case GL_AMBIENT: return kCmAmbient;
    case GL_DIFFUSE: return kCmDiffuse;
    case GL_SPECULAR: return kCmSpecular;
    case GL_EMISSION: return kCmEmission;
    default: return kCmAmbient | kCmDiffuse;  // GL_AMBIENT_AND_DIFFUSE
  }
}

void deriveLighting(GLState& st, DerivedState& d) {
  const LightingState& ls = st.lighting;
  Matrix& mv = st.transform.modelview.top();
  LightingUniforms& u = d.lightingUniforms;
  u = LightingUniforms{};
  u.mode = d.mode == Mode::Spec ? LightingMode::Spec : LightingMode::Reference;
  u.twoSide = ls.twoSide;
  u.separateSpecular = ls.colorControl == GL_SEPARATE_SPECULAR_COLOR;
  u.localViewer = ls.localViewer;

  bool positionalOrSpot = false;
  for (const Light& l : ls.lights)
    if (l.enabled && (l.eyePosition[3] != 0.0f || l.spotCutoff != 180.0f)) positionalOrSpot = true;
  // The reference lights in object space only when nothing needs eye coordinates.
  const bool eyeSpace =
      positionalOrSpot || u.localViewer || u.separateSpecular || !mv.isLengthPreserving() || d.texcoords.needEye;
  d.eyeSpaceLighting = eyeSpace;
  d.transformNormals = eyeSpace;
  d.normalize = st.transform.normalize;
  d.scaleNormals = !d.normalize && (eyeSpace == st.transform.rescaleNormal);

  const float* inv = mv.inverse();
  std::memcpy(d.modelviewInverse, inv, sizeof(d.modelviewInverse));
  d.normalScale = 1.0f;
  if (!mv.isLengthPreserving()) {
    float f = inv[2] * inv[2] + inv[6] * inv[6] + inv[10] * inv[10];
    if (f < 1e-12f) f = 1.0f;
    d.normalScale = eyeSpace ? 1.0f / std::sqrt(f) : std::sqrt(f);
  }

  float eyeZ[3] = {0, 0, 1};
  if (!eyeSpace) {
    const float z[3] = {0, 0, 1};
    Matrix::transformNormal(z, mv.data(), eyeZ);
  }

  if (ls.colorMaterialEnabled) {
    const uint8_t bits = colorMaterialBits(ls.colorMaterialMode);
    if (ls.colorMaterialFace != GL_BACK) u.colorMaterial[0] = bits;
    if (ls.colorMaterialFace != GL_FRONT) u.colorMaterial[1] = bits;
  }
  for (int face = 0; face < 2; ++face) {
    const Material& m = ls.material[static_cast<size_t>(face)];
    for (int c = 0; c < 3; ++c) {
      u.sceneColor[face][c] = ls.modelAmbient[static_cast<size_t>(c)] * m.ambient[static_cast<size_t>(c)] +
                              m.emission[static_cast<size_t>(c)];
      u.materialAmbient[face][c] = m.ambient[static_cast<size_t>(c)];
      u.materialEmission[face][c] = m.emission[static_cast<size_t>(c)];
    }
    u.sceneColor[face][3] = m.diffuse[3];
    u.materialDiffuseAlpha[face] = m.diffuse[3];
    u.shininess[face] = m.shininess;
  }
  for (int c = 0; c < 3; ++c) u.modelAmbient[c] = ls.modelAmbient[static_cast<size_t>(c)];
  u.shininessZero = !(ls.material[0].shininess != 0.0f || (ls.twoSide && ls.material[1].shininess != 0.0f));

  d.needEyePosition = false;
  for (const Light& l : ls.lights) {
    if (!l.enabled) continue;
    LightUniforms& L = u.lights[static_cast<size_t>(u.numLights++)];
    L.directional = l.eyePosition[3] == 0.0f;
    L.spot = l.spotCutoff != 180.0f;
    L.attenuated = l.constantAttenuation != 1.0f || l.linearAttenuation != 0.0f || l.quadraticAttenuation != 0.0f;
    if (!L.directional) d.needEyePosition = true;
    float pos[4];
    if (eyeSpace) {
      std::memcpy(pos, l.eyePosition.data(), sizeof(pos));
    } else {
      Matrix::transformPoint(inv, l.eyePosition.data(), pos);
    }
    if (L.directional) {
      float p[3] = {pos[0], pos[1], pos[2]};
      normalize3c(p);
      std::memcpy(L.positionNormalized, p, sizeof(p));
      float h[3] = {p[0] + eyeZ[0], p[1] + eyeZ[1], p[2] + eyeZ[2]};
      normalize3c(h);
      std::memcpy(L.halfVector, h, sizeof(h));
    } else {
      const float wInv = 1.0f / pos[3];
      pos[0] *= wInv;
      pos[1] *= wInv;
      pos[2] *= wInv;
    }
    std::memcpy(L.position, pos, sizeof(pos));
    if (L.spot) {
      float s[3] = {l.eyeSpotDirection[0], l.eyeSpotDirection[1], l.eyeSpotDirection[2]};
      normalize3c(s);
      if (!eyeSpace) {
        float t[3];
        Matrix::transformNormal(s, mv.data(), t);
        std::memcpy(s, t, sizeof(s));
      }
      normalize3c(s);
      std::memcpy(L.spotDirection, s, sizeof(s));
    }
    L.cosCutoff = l.cosCutoff;
    L.kc = l.constantAttenuation;
    L.kl = l.linearAttenuation;
    L.kq = l.quadraticAttenuation;
    L.spotExponent = l.spotExponent;
    for (int c = 0; c < 3; ++c) {
      const size_t cc = static_cast<size_t>(c);
      L.ambient[c] = l.ambient[cc];
      L.diffuse[c] = l.diffuse[cc];
      L.specular[c] = l.specular[cc];
      for (int face = 0; face < 2; ++face) {
        const Material& m = ls.material[static_cast<size_t>(face)];
        L.productAmbient[face][c] = l.ambient[cc] * m.ambient[cc];
        L.productDiffuse[face][c] = l.diffuse[cc] * m.diffuse[cc];
        L.productSpecular[face][c] = l.specular[cc] * m.specular[cc];
      }
    }
  }
  if (u.localViewer) d.needEyePosition = true;
}

void deriveExact(GLState& st, const Framebuffer& fb, DerivedState& d) {
  ExactUniforms& u = d.exact;
  const glm::dmat4& mv = st.transform.modelview.exactTop();
  const glm::dmat4& proj = st.transform.projection.exactTop();
  u.modelview = mv;
  u.mvp = proj * mv;
  u.normalMatrix = glm::inverseTranspose(glm::dmat3(mv));
  // Rescale factor (spec §2.11.3): 1 / length of the third row of the inverse's upper 3x3.
  const glm::dmat3 inv = glm::inverse(glm::dmat3(mv));
  const double len = std::sqrt(inv[0][2] * inv[0][2] + inv[1][2] * inv[1][2] + inv[2][2] * inv[2][2]);
  u.rescale = len > 0.0 ? 1.0 / len : 1.0;
  u.normalize = st.transform.normalize;
  u.rescaleNormal = st.transform.rescaleNormal;
  const LightingState& ls = st.lighting;
  u.lighting = ls.enabled;
  u.numLights = 0;
  for (const Light& l : ls.lights) {
    if (!l.enabled) continue;
    ExactLight& L = u.lights[static_cast<size_t>(u.numLights++)];
    L.position = l.eyePositionExact;
    L.spotDirection = l.eyeSpotDirectionExact;
    L.spot = l.spotCutoff != 180.0f;
    // cos(90°) is exactly 0; std::cos(M_PI / 2) would leave 6e-17 and close the spec's cone.
    L.cosCutoff = l.spotCutoff == 90.0f ? 0.0 : std::cos(double(l.spotCutoff) * M_PI / 180.0);
    L.kc = l.constantAttenuation;
    L.kl = l.linearAttenuation;
    L.kq = l.quadraticAttenuation;
    L.spotExponent = l.spotExponent;
    L.ambient = glm::dvec3(l.ambient[0], l.ambient[1], l.ambient[2]);
    L.diffuse = glm::dvec3(l.diffuse[0], l.diffuse[1], l.diffuse[2]);
    L.specular = glm::dvec3(l.specular[0], l.specular[1], l.specular[2]);
  }
  auto toD = [](const Vec4& v) { return glm::dvec4(v[0], v[1], v[2], v[3]); };
  u.modelAmbient = glm::dvec3(ls.modelAmbient[0], ls.modelAmbient[1], ls.modelAmbient[2]);
  for (int f = 0; f < 2; ++f) {
    const Material& m = ls.material[static_cast<size_t>(f)];
    u.material[static_cast<size_t>(f)] = ExactMaterial{toD(m.ambient), toD(m.diffuse), toD(m.specular), toD(m.emission), m.shininess};
    u.colorMaterial[f] = d.lightingUniforms.colorMaterial[f];
  }
  u.twoSide = ls.twoSide;
  u.separateSpecular = ls.colorControl == GL_SEPARATE_SPECULAR_COLOR;
  u.localViewer = ls.localViewer;
  u.userPlaneMask = st.transform.clipPlanesEnabled;
  const glm::dmat4 pinvT = glm::transpose(glm::inverse(proj));
  for (int i = 0; i < kMaxUserPlanes; ++i)
    u.userPlanes[static_cast<size_t>(i)] = pinvT * st.transform.eyeClipPlanesExact[static_cast<size_t>(i)];
  const ViewportState& vp = st.viewport;
  u.sx = 0.5 * vp.width;
  u.tx = 0.5 * vp.width + vp.x;
  u.sy = -0.5 * vp.height;
  u.ty = fb.height - (0.5 * vp.height + vp.y);
  u.sz = 0.5 * (vp.farVal - vp.nearVal);
  u.tz = 0.5 * (vp.nearVal + vp.farVal);
  u.clampVertexColor = st.clampVertexColor;
}

}  // namespace

std::string PipelineKey::toString() const {
  std::ostringstream s;
  s << "mode=" << modeName(mode);
  if (lighting) {
    s << " light[" << lightKernels << "]" << (eyeSpaceLighting ? " eye" : " object");
    if (twoSide) s << " twoside";
    if (separateSpecular) s << " sepspec";
    if (localViewer) s << " localviewer";
    if (shininessZero) s << " shin0";
    if (colorMaterial[0] | colorMaterial[1])
      s << " colormat=" << int(colorMaterial[0]) << "/" << int(colorMaterial[1]);
    if (normalize) s << " normalize";
    if (rescaleNormal) s << " rescale";
  } else {
    s << " unlit";
  }
  s << (flat ? " flat" : " smooth");
  if (userPlanes) s << " clipplanes=0x" << std::hex << userPlanes << std::dec;
  if (cull) s << " cull";
  if (polygonModeFront != GL_FILL || polygonModeBack != GL_FILL) s << " unfilled";
  if (!texture.empty()) s << " tex[" << texture << "]";
  s << " frag[" << fragmentKernel << "]";
  return s.str();
}

void computeDerivedState(GLState& st, const Framebuffer& fb, Mode mode, const tex::ActiveTexture& texture,
                         DerivedState& d) {
  d.mode = mode;
  Matrix& mv = st.transform.modelview.top();
  Matrix& proj = st.transform.projection.top();
  mv.analyse();
  // User planes to clip space first: it analyses the projection, as the reference does before forming P*MV.
  d.userPlaneMask = st.transform.clipPlanesEnabled;
  if (d.userPlaneMask) {
    proj.analyse();
    const float* pinv = proj.inverse();
    for (int i = 0; i < kMaxUserPlanes; ++i) {
      if (!(d.userPlaneMask & (1u << i))) continue;
      const auto& e = st.transform.eyeClipPlanes[static_cast<size_t>(i)];
      auto& c = d.userPlanes[static_cast<size_t>(i)];
      for (int j = 0; j < 4; ++j)
        c[static_cast<size_t>(j)] = e[0] * pinv[4 * j] + e[1] * pinv[4 * j + 1] + e[2] * pinv[4 * j + 2] + e[3] * pinv[4 * j + 3];
    }
  }

  const Matrix mvp = Matrix::product(proj, mv);
  std::memcpy(d.mvp, mvp.data(), sizeof(d.mvp));
  std::memcpy(d.modelview, mv.data(), sizeof(d.modelview));


  deriveTexCoords(st, texture, d);
  deriveTexGenNormal(st, d);
  d.lighting = st.lighting.enabled;
  d.needEyePosition = false;
  if (d.lighting) deriveLighting(st, d);
  d.clampVertexColor = st.clampVertexColor;

  const ViewportState& vp = st.viewport;
  d.viewport = ViewportTransform::make(vp.x, vp.y, vp.width, vp.height, vp.nearVal, vp.farVal, fb.height);

  const RasterState& rs = st.raster;
  d.flatShade = st.lighting.shadeModel == GL_FLAT;
  d.twoSideColors = d.lighting && st.lighting.twoSide;
  d.cullFront = rs.cullEnabled && (rs.cullFace == GL_FRONT || rs.cullFace == GL_FRONT_AND_BACK);
  d.cullBack = rs.cullEnabled && (rs.cullFace == GL_BACK || rs.cullFace == GL_FRONT_AND_BACK);
  d.frontIsCCW = rs.frontFace == GL_CCW;
  d.polygonModeFront = rs.polygonModeFront;
  d.polygonModeBack = rs.polygonModeBack;
  d.offsetFill = rs.offsetFill;
  d.offsetLine = rs.offsetLine;
  d.offsetPoint = rs.offsetPoint;
  d.offsetFactor = rs.offsetFactor;
  d.offsetUnits = rs.offsetUnits;

  FragmentState& fs = d.fragment;
  const bool separate = d.lighting && st.lighting.colorControl == GL_SEPARATE_SPECULAR_COLOR;
  fs.colorSum = separate;
  d.numVaryings = separate ? 8 : 4;
  d.perspectiveMask = separate ? 0xffu : 0x0fu;
  const FogState& fog = st.fog;
  d.fog = fs.fog = st.trackedCaps.enabled[static_cast<size_t>(TrackedCaps::indexOf(GL_FOG))];
  d.fogFromDepth = fog.coordSource == 0x8452;  // GL_FRAGMENT_DEPTH
  d.fogDistance = fog.distanceMode;
  if (fs.fog) {
    d.numVaryings = raster::kFog + 1;
    d.perspectiveMask |= 1u << raster::kFog;
    fs.fogMode = fog.mode;
    // The reference's precomputed parameters (STATE_FOG_PARAMS_OPTIMIZED).
    const float val = fog.end == fog.start ? 1.0f : -1.0f / (fog.end - fog.start);
    fs.fogParams[0] = val;
    fs.fogParams[1] = fog.end * -val;
    fs.fogParams[2] = static_cast<float>(static_cast<double>(fog.density) * 1.4426950408889634074);  // log2(e)
    fs.fogParams[3] = static_cast<float>(static_cast<double>(fog.density) * 1.201122408786449815);   // 1/sqrt(ln 2)
    for (int c = 0; c < 3; ++c) fs.fogColor[c] = fog.color[static_cast<size_t>(c)];
  }
  if (d.texturing) {
    d.numVaryings = std::max(d.numVaryings, raster::kTex0 + 4);
    d.perspectiveMask |= 0xfu << raster::kTex0;  // texture coordinates are always perspective-correct
    fs.texEnv.mode = st.texture.envMode;
    fs.texEnv.color = st.texture.envColor;
    const tex::Image* base = texture.object ? &texture.object->levels[static_cast<size_t>(texture.firstLevel)] : nullptr;
    fs.texEnv.base = (texture.complete && base) ? base->base : tex::BaseFormat::RGBA;
  }
  fs.sampler = nullptr;  // the engine attaches the sampler it prepares for the texture
  fs.depthTest = st.depth.testEnabled && fb.hasDepth;
  fs.depthFunc = st.depth.func;
  fs.depthWrite = st.depth.writeMask;
  fs.alphaTest = st.color.alphaTestEnabled;
  fs.stencilTest = st.stencil.testEnabled && fb.hasStencil;
  fs.stencilFunc = st.stencil.func;
  fs.stencilRef8 = static_cast<uint32_t>(std::clamp(st.stencil.ref, 0, 255));
  fs.stencilValueMask = st.stencil.valueMask & 0xffu;
  fs.stencilWriteMask = st.stencil.writeMask & 0xffu;
  fs.stencilFailOp = st.stencil.failOp;
  fs.stencilDepthFailOp = st.stencil.depthFailOp;
  fs.stencilPassOp = st.stencil.passOp;
  fs.alphaFunc = st.color.alphaFunc;
  fs.alphaRef = st.color.alphaRef;
  fs.alphaRef8 = refmath::floatToUnorm8(st.color.alphaRef);
  fs.blend = st.color.blendEnabled && !(st.color.blendSrc == GL_ONE && st.color.blendDst == GL_ZERO);
  fs.logicOpEnabled = st.trackedCaps.enabled[static_cast<size_t>(TrackedCaps::indexOf(GL_COLOR_LOGIC_OP))] &&
                      st.color.logicOp != GL_COPY;
  fs.logicOp = st.color.logicOp;
  if (fs.logicOpEnabled || st.trackedCaps.enabled[static_cast<size_t>(TrackedCaps::indexOf(GL_COLOR_LOGIC_OP))])
    fs.blend = fs.logicOpEnabled;  // a logic op disables blending (GL_COPY: plain writes)
  fs.blendSrc = st.color.blendSrc;
  fs.blendDst = st.color.blendDst;
  for (int c = 0; c < 4; ++c) fs.blendColor8[c] = refmath::floatToUnorm8(st.color.blendColor[static_cast<size_t>(c)]);
  uint32_t mask = 0;
  for (int c = 0; c < 4; ++c)
    if (st.color.writeMask[static_cast<size_t>(c)]) mask |= 0xffu << (8 * c);
  fs.colorWriteMask = fb.drawsColor() ? mask : 0;  // glDrawBuffer(GL_NONE): no colour buffer is written
  fs.xmin = 0;
  fs.xmax = fb.width - 1;
  fs.ymin = 0;
  fs.ymax = fb.height - 1;
  if (st.scissor.enabled) {
    // GL scissor box (y up) to the Y-down pixel space.
    const int64_t sx0 = st.scissor.x, sx1 = int64_t(st.scissor.x) + st.scissor.width - 1;
    const int64_t gy0 = st.scissor.y, gy1 = int64_t(st.scissor.y) + st.scissor.height - 1;
    // Clamped to [-1, size] before narrowing to int: an empty box (x = INT_MIN,
    // width 0) must stay empty rather than wrap around to the whole buffer.
    fs.xmin = static_cast<int>(std::min<int64_t>(std::max<int64_t>(fs.xmin, sx0), fb.width));
    fs.xmax = static_cast<int>(std::max<int64_t>(std::min<int64_t>(fs.xmax, sx1), -1));
    fs.ymin = static_cast<int>(std::min<int64_t>(std::max<int64_t>(fs.ymin, int64_t(fb.height) - 1 - gy1), fb.height));
    fs.ymax = static_cast<int>(std::max<int64_t>(std::min<int64_t>(fs.ymax, int64_t(fb.height) - 1 - gy0), -1));
  }
  d.drawsNothing = fs.drawsNothing() || (mask == 0 && !(fs.depthTest && fs.depthWrite) && !fs.stencilTest);

  d.line = raster::LineState{};
  d.line.width = rs.lineWidth;
  d.line.flatShade = d.flatShade;
  d.line.flatMask = 0;
  d.line.numVaryings = d.numVaryings;
  d.line.perspectiveMask = d.perspectiveMask;
  d.lineStipple = rs.lineStippleEnabled;
  d.unfilled = d.polygonModeFront != GL_FILL || d.polygonModeBack != GL_FILL;
  d.offsetAny = rs.offsetFill || rs.offsetLine || rs.offsetPoint;
  const bool polygonStipple = st.trackedCaps.enabled[static_cast<size_t>(TrackedCaps::indexOf(GL_POLYGON_STIPPLE))];
  d.drawModuleTwoSideOffset =
      d.unfilled || rs.pointSmooth || rs.lineSmooth || rs.lineStippleEnabled || polygonStipple;
  d.trianglesNeedPipeline =
      d.unfilled || polygonStipple || (d.drawModuleTwoSideOffset && (d.offsetAny || d.twoSideColors));
  d.linesNeedPipeline = rs.lineStippleEnabled;
  // Smooth lines/points (no multisample buffers here, so never disabled by GL_MULTISAMPLE).
  d.lineSmooth = rs.lineSmooth;
  d.pointSmooth = rs.pointSmooth;
  d.point = raster::PointState{};
  d.point.size = rs.pointSize;
  d.point.numVaryings = d.numVaryings;
  d.point.perspectiveMask = d.perspectiveMask;

  if (mode == Mode::Exact) {
    if (!d.lighting) d.lightingUniforms = LightingUniforms{};
    if (st.lighting.colorMaterialEnabled && !d.lighting) {
      // colour-material bits are only derived with lighting; exact mode needs none then.
    }
    deriveExact(st, fb, d);
  }

  PipelineKey& k = d.key;
  k = PipelineKey{};
  k.mode = mode;
  k.lighting = d.lighting;
  if (d.lighting) {
    const LightingUniforms& u = d.lightingUniforms;
    k.eyeSpaceLighting = d.eyeSpaceLighting;
    k.lightKernels = describeLightKernels(u);
    k.twoSide = u.twoSide;
    k.separateSpecular = u.separateSpecular;
    k.localViewer = u.localViewer;
    k.shininessZero = u.shininessZero;
    k.colorMaterial[0] = u.colorMaterial[0];
    k.colorMaterial[1] = u.colorMaterial[1];
    k.normalize = d.normalize;
    k.rescaleNormal = st.transform.rescaleNormal;
  }
  k.flat = d.flatShade;
  k.userPlanes = d.userPlaneMask;
  k.cull = d.cullFront || d.cullBack;
  k.polygonModeFront = d.polygonModeFront;
  k.polygonModeBack = d.polygonModeBack;
  k.fragmentKernel = raster::describeFragmentKernel(fs);
  if (d.texturing) {
    std::ostringstream t;
    t << (d.texture.target == GL_TEXTURE_1D ? "1d" : "2d") << (d.texture.complete ? "" : " fallback");
    if (d.texcoords.texgen) t << " texgen";
    if (d.texcoords.textureMatrix) t << " texmatrix";
    k.texture = t.str();
  }
}

}  // namespace fgl
