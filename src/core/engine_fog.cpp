// glFog: fog parameters with the reference's validation (the fog itself is
// applied in the pixel stage, from the fog coordinate the vertex stage computes).
#include <algorithm>
#include <array>
#include <cmath>

#include "core/engine.hpp"

namespace fgl {
namespace {

constexpr GLenum kFogCoordinateSource = 0x8450, kFogCoordinate = 0x8451, kFragmentDepth = 0x8452;
constexpr GLenum kFogDistanceMode = 0x855A, kEyeRadial = 0x855B, kEyePlaneAbsolute = 0x855C;

// The reference's (GLenum)(GLint)f for an enum passed as a float; values no
// enum has (NaN, huge) map to 0, which every check rejects.
GLenum enumFromFloat(float f) {
  return f >= -2147483648.0f && f < 2147483648.0f ? static_cast<GLenum>(static_cast<GLint>(f)) : 0u;
}

}  // namespace

void Engine::fog(GLenum pname, const float* params) {
  if (compile_.active && params) {
    std::array<float, 4> copy{params[0], 0, 0, 0};
    if (pname == GL_FOG_COLOR) std::copy_n(params, 4, copy.begin());
    if (!recordCompiled([pname, copy](Engine& e) { e.fog(pname, copy.data()); })) return;
  }
  FGL_TOUCH(st_.fog, GL_FOG_BIT);
  if (rejectInsideBeginEnd() || !params) return;
  FogState& f = st_.fog;
  switch (pname) {
    case GL_FOG_MODE: {
      const GLenum m = enumFromFloat(params[0]);
      if (m != GL_LINEAR && m != GL_EXP && m != GL_EXP2) return recordError(GL_INVALID_ENUM);
      beforeStateChange();
      f.mode = m;
      return;
    }
    case GL_FOG_DENSITY:
      if (params[0] < 0.0f) return recordError(GL_INVALID_VALUE);
      beforeStateChange();
      f.density = params[0];
      return;
    case GL_FOG_START: beforeStateChange(); f.start = params[0]; return;
    case GL_FOG_END: beforeStateChange(); f.end = params[0]; return;
    case GL_FOG_INDEX: beforeStateChange(); f.index = params[0]; return;
    case GL_FOG_COLOR:
      beforeStateChange();
      for (size_t c = 0; c < 4; ++c) {
        f.colorUnclamped[c] = params[c];
        f.color[c] = std::clamp(params[c], 0.0f, 1.0f);
      }
      return;
    case kFogCoordinateSource: {
      const GLenum p = enumFromFloat(params[0]);
      if (p != kFogCoordinate && p != kFragmentDepth) return recordError(GL_INVALID_ENUM);
      beforeStateChange();
      f.coordSource = p;
      return;
    }
    case kFogDistanceMode: {
      const GLenum p = enumFromFloat(params[0]);
      if (p != kEyeRadial && p != GL_EYE_PLANE && p != kEyePlaneAbsolute) return recordError(GL_INVALID_ENUM);
      beforeStateChange();
      f.distanceMode = p;
      return;
    }
    default: return recordError(GL_INVALID_ENUM);
  }
}

}  // namespace fgl
