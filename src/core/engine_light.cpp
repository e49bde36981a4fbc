// Lighting state: glLight, glLightModel, glMaterial, glColorMaterial and their queries.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include <glm/mat3x3.hpp>

#include "core/engine.hpp"

namespace fgl {
namespace {

int paramCount(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE: case GL_LIGHT_MODEL_AMBIENT:
      return 4;
    case GL_SPOT_DIRECTION: case GL_COLOR_INDEXES: return 3;
    default: return 1;
  }
}

}  // namespace

void Engine::light(GLenum lightId, GLenum pname, const float* p, bool vectorCall) {
  if (compile_.active && p) {
    std::array<float, 4> copy{};
    std::copy_n(p, vectorCall ? paramCount(pname) : 1, copy.begin());
    if (!recordCompiled([lightId, pname, copy, vectorCall](Engine& e) { e.light(lightId, pname, copy.data(), vectorCall); }))
      return;
  }
  FGL_TOUCH(st_.lighting, GL_LIGHTING_BIT);
  if (rejectInsideBeginEnd()) return;
  if (lightId < GL_LIGHT0 || lightId >= GL_LIGHT0 + kMaxLights) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  if (!p) return;
  // The reference's scalar glLightf with a vector pname reads (param, 0, 0, 0).
  float scalarAsVector[4] = {p[0], 0, 0, 0};
  if (!vectorCall && paramCount(pname) != 1) p = scalarAsVector;
  Light& l = st_.lighting.lights[lightId - GL_LIGHT0];
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR: {
      beforeStateChange();
      Vec4& dst = pname == GL_AMBIENT ? l.ambient : pname == GL_DIFFUSE ? l.diffuse : l.specular;
      dst = {p[0], p[1], p[2], p[3]};
      return;
    }
    case GL_POSITION: {
      beforeStateChange();
      // Stored in eye space, transformed by the modelview current at this call.
      float out[4];
      st_.transform.modelview.top().transformPoint(p, out);
      l.eyePosition = {out[0], out[1], out[2], out[3]};
      l.eyePositionExact = st_.transform.modelview.exactTop() * glm::dvec4(p[0], p[1], p[2], p[3]);
      return;
    }
    case GL_SPOT_DIRECTION: {
      beforeStateChange();
      Matrix& mv = st_.transform.modelview.top();
      mv.analyse();  // the reference analyses the modelview here
      float out[3];
      mv.transformDirection(p, out);
      l.eyeSpotDirection = {out[0], out[1], out[2]};
      l.eyeSpotDirectionExact = glm::dmat3(st_.transform.modelview.exactTop()) * glm::dvec3(p[0], p[1], p[2]);
      return;
    }
    case GL_SPOT_EXPONENT:
      if (p[0] < 0.0f || p[0] > 128.0f) {  // NaN passes, as in the reference
        recordError(GL_INVALID_VALUE);
        return;
      }
      beforeStateChange();
      l.spotExponent = p[0];
      return;
    case GL_SPOT_CUTOFF:
      if ((p[0] < 0.0f || p[0] > 90.0f) && p[0] != 180.0f) {  // NaN passes, as in the reference
        recordError(GL_INVALID_VALUE);
        return;
      }
      beforeStateChange();
      l.spotCutoff = p[0];
      // cosf of the float-rounded double-precision angle, clamped at 0 as the reference keeps it.
      l.cosCutoff = std::cos(static_cast<float>(p[0] * M_PI / 180.0));
      if (l.cosCutoff < 0.0f) l.cosCutoff = 0.0f;
      return;
    case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION:
      if (p[0] < 0.0f) {  // NaN passes, as in the reference
        recordError(GL_INVALID_VALUE);
        return;
      }
      beforeStateChange();
      (pname == GL_CONSTANT_ATTENUATION ? l.constantAttenuation
       : pname == GL_LINEAR_ATTENUATION ? l.linearAttenuation
                                        : l.quadraticAttenuation) = p[0];
      return;
    default:
      recordError(GL_INVALID_ENUM);
      return;
  }
}

void Engine::lightModel(GLenum pname, const float* p, bool vectorCall) {
  if (compile_.active && p) {
    std::array<float, 4> copy{};
    std::copy_n(p, vectorCall ? paramCount(pname) : 1, copy.begin());
    if (!recordCompiled([pname, copy, vectorCall](Engine& e) { e.lightModel(pname, copy.data(), vectorCall); })) return;
  }
  FGL_TOUCH(st_.lighting, GL_LIGHTING_BIT);
  if (rejectInsideBeginEnd()) return;
  if (!p) return;
  LightingState& ls = st_.lighting;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT:
      beforeStateChange();
      // A scalar glLightModelf(GL_LIGHT_MODEL_AMBIENT) sets (param, 0, 0, 0) in the reference.
      ls.modelAmbient = vectorCall ? Vec4{p[0], p[1], p[2], p[3]} : Vec4{p[0], 0, 0, 0};
      return;
    case GL_LIGHT_MODEL_LOCAL_VIEWER:
      beforeStateChange();
      ls.localViewer = p[0] != 0.0f;
      return;
    case GL_LIGHT_MODEL_TWO_SIDE:
      beforeStateChange();
      ls.twoSide = p[0] != 0.0f;
      return;
    case GL_LIGHT_MODEL_COLOR_CONTROL: {
      // Compared as floats, as the reference does (converting NaN or a huge value
      // to GLenum first would be undefined, and 33273.5 must not pass as 33273).
      const GLenum v = p[0] == static_cast<float>(GL_SINGLE_COLOR)             ? GL_SINGLE_COLOR
                       : p[0] == static_cast<float>(GL_SEPARATE_SPECULAR_COLOR) ? GL_SEPARATE_SPECULAR_COLOR
                                                                                : GL_NONE;
      if (v == GL_NONE) {
        recordError(GL_INVALID_ENUM);
        return;
      }
      beforeStateChange();
      ls.colorControl = v;
      return;
    }
    default:
      recordError(GL_INVALID_ENUM);
      return;
  }
}

void Engine::material(GLenum face, GLenum pname, const float* p, bool vectorCall) {
  if (compile_.active && !compileMaterial(face, pname, p, vectorCall)) return;
  FGL_TOUCH(st_.lighting, GL_LIGHTING_BIT);
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  if (!p) return;
  const int n = paramCount(pname);
  if (pname != GL_AMBIENT && pname != GL_DIFFUSE && pname != GL_SPECULAR && pname != GL_EMISSION &&
      pname != GL_SHININESS && pname != GL_AMBIENT_AND_DIFFUSE && pname != GL_COLOR_INDEXES) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  float scalarAsVector[4] = {p[0], 0, 0, 0};
  if (!vectorCall && n != 1) p = scalarAsVector;  // accepted, like the reference (which reads past the scalar)
  if (pname == GL_SHININESS && (p[0] < 0.0f || p[0] > 128.0f)) {  // NaN passes, as in the reference
    recordError(GL_INVALID_VALUE);
    return;
  }
  if (pname == GL_COLOR_INDEXES) {
    beforeStateChange();
  } else if (inBeginEnd_) {
    // A material change between Begin and End applies from the next vertex on:
    // light the vertices so far with the old material first.
    processPendingVertices();
    markDirty();
  } else {
    beforeStateChange();
  }
  LightingState& ls = st_.lighting;
  const Vec4 v{p[0], n == 4 ? p[1] : 0, n == 4 ? p[2] : 0, n == 4 ? p[3] : 0};
  for (int f = 0; f < 2; ++f) {
    if ((f == 0 && face == GL_BACK) || (f == 1 && face == GL_FRONT)) continue;
    // Properties that currently track glColor are not changed by glMaterial.
    const bool tracksFace = ls.colorMaterialEnabled &&
                            (ls.colorMaterialFace == GL_FRONT_AND_BACK || (ls.colorMaterialFace == GL_FRONT) == (f == 0));
    auto tracked = [&](GLenum prop) {
      if (!tracksFace) return false;
      const GLenum m = ls.colorMaterialMode;
      return m == prop || (m == GL_AMBIENT_AND_DIFFUSE && (prop == GL_AMBIENT || prop == GL_DIFFUSE));
    };
    Material& mat = ls.material[static_cast<size_t>(f)];
    switch (pname) {
      case GL_AMBIENT: if (!tracked(GL_AMBIENT)) mat.ambient = v; break;
      case GL_DIFFUSE: if (!tracked(GL_DIFFUSE)) mat.diffuse = v; break;
      case GL_SPECULAR: if (!tracked(GL_SPECULAR)) mat.specular = v; break;
      case GL_EMISSION: if (!tracked(GL_EMISSION)) mat.emission = v; break;
      case GL_AMBIENT_AND_DIFFUSE:
        if (!tracked(GL_AMBIENT)) mat.ambient = v;
        if (!tracked(GL_DIFFUSE)) mat.diffuse = v;
        break;
      case GL_SHININESS: mat.shininess = p[0]; break;
      case GL_COLOR_INDEXES: mat.colorIndexes = {p[0], p[1], p[2]}; break;  // stored; inert in RGBA
      default: break;
    }
  }
}

void Engine::colorMaterial(GLenum face, GLenum mode) {
  FGL_COMPILED(colorMaterial(face, mode));
  FGL_TOUCH(st_.lighting, GL_LIGHTING_BIT);
  if (rejectInsideBeginEnd()) return;
  if ((face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) ||
      (mode != GL_AMBIENT && mode != GL_DIFFUSE && mode != GL_SPECULAR && mode != GL_EMISSION &&
       mode != GL_AMBIENT_AND_DIFFUSE)) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  // The reference ignores a call that repeats the current face and mode (the
  // material is then not re-copied from the current colour).
  if (face == st_.lighting.colorMaterialFace && mode == st_.lighting.colorMaterialMode) return;
  beforeStateChange();
  st_.lighting.colorMaterialFace = face;
  st_.lighting.colorMaterialMode = mode;
  updateColorMaterialFromCurrent();
}

bool Engine::getLight(GLenum lightId, GLenum pname, float* out) {
  if (rejectInsideBeginEnd()) return false;
  if (lightId < GL_LIGHT0 || lightId >= GL_LIGHT0 + kMaxLights) {
    recordError(GL_INVALID_ENUM);
    return false;
  }
  const Light& l = st_.lighting.lights[lightId - GL_LIGHT0];
  switch (pname) {
    case GL_AMBIENT: std::memcpy(out, l.ambient.data(), 16); return true;
    case GL_DIFFUSE: std::memcpy(out, l.diffuse.data(), 16); return true;
    case GL_SPECULAR: std::memcpy(out, l.specular.data(), 16); return true;
    case GL_POSITION: std::memcpy(out, l.eyePosition.data(), 16); return true;
    case GL_SPOT_DIRECTION: std::memcpy(out, l.eyeSpotDirection.data(), 12); return true;
    case GL_SPOT_EXPONENT: out[0] = l.spotExponent; return true;
    case GL_SPOT_CUTOFF: out[0] = l.spotCutoff; return true;
    case GL_CONSTANT_ATTENUATION: out[0] = l.constantAttenuation; return true;
    case GL_LINEAR_ATTENUATION: out[0] = l.linearAttenuation; return true;
    case GL_QUADRATIC_ATTENUATION: out[0] = l.quadraticAttenuation; return true;
    default: recordError(GL_INVALID_ENUM); return false;
  }
}

bool Engine::getMaterial(GLenum face, GLenum pname, float* out) {
  if (rejectInsideBeginEnd()) return false;
  if (face != GL_FRONT && face != GL_BACK) {
    recordError(GL_INVALID_ENUM);
    return false;
  }
  flushVertices();
  const Material& m = st_.lighting.material[face == GL_FRONT ? 0 : 1];
  switch (pname) {
    case GL_AMBIENT: std::memcpy(out, m.ambient.data(), 16); return true;
    case GL_DIFFUSE: std::memcpy(out, m.diffuse.data(), 16); return true;
    case GL_SPECULAR: std::memcpy(out, m.specular.data(), 16); return true;
    case GL_EMISSION: std::memcpy(out, m.emission.data(), 16); return true;
    case GL_SHININESS: out[0] = m.shininess; return true;
    case GL_COLOR_INDEXES: std::memcpy(out, m.colorIndexes.data(), 12); return true;
    default: recordError(GL_INVALID_ENUM); return false;
  }
}

}  // namespace fgl
