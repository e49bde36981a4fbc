// Texture coordinates as the reference's fixed-function vertex program
// computes them: texgen (object linear, eye linear, sphere map) per
// coordinate, then the texture matrix unless it is the identity. Only run
// while a texture is enabled (otherwise no stage reads the coordinates).
#pragma once

#include <GL/gl.h>

#include <array>

#include "vertex/vertex_types.hpp"

namespace fgl {

struct TexCoordUniforms {
  // Per coordinate s, t, r, q: the texgen mode, or 0 when the coordinate is
  // passed through (texgen disabled for it).
  std::array<GLenum, 4> genMode{};
  std::array<std::array<float, 4>, 4> objectPlane{}, eyePlane{};
  bool texgen = false;       // some coordinate is generated
  bool needEye = false;      // eye linear or sphere map
  bool needNormal = false;   // sphere map
  bool textureMatrix = false;  // the texture matrix is not the identity
  float matrix[16]{};
  // The normal as the vertex program transforms it for the sphere map (it is
  // the same value lighting uses): eye space, then normalised or rescaled.
  bool normalize = false, rescale = false;
  float normalScale = 1.0f;
};

struct DerivedState;

// Writes out[i].texCoord for `count` vertices.
void computeTexCoords(const TexCoordUniforms& u, const float* modelview, const float* modelviewInverse,
                      const RawVertex* in, int count, ProcessedVertex* out);

}  // namespace fgl
