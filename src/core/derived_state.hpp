// DerivedState: the one validated snapshot that every pipeline stage reads.
// It is rebuilt from GLState at the first draw after a state change and holds
// everything a stage needs in the form that stage consumes (matrices,
// lighting uniforms, viewport constants, clip planes in clip space, raster and
// fragment state), plus the PipelineKey that names the specialised kernels.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "clip/clipper.hpp"
#include "fixedgl/context.hpp"
#include "fragment/fragment_state.hpp"
#include "framebuffer/framebuffer.hpp"
#include "lighting/lighting.hpp"
#include "raster/line_setup.hpp"
#include "raster/point_setup.hpp"
#include "raster/triangle_setup.hpp"
#include "state/gl_state.hpp"
#include "transform/viewport.hpp"
#include "vertex/exact_processor.hpp"
#include "vertex/texcoords.hpp"

namespace fgl {

// Which pipeline features the current state uses; printable.
struct PipelineKey {
  bool lighting = false;
  bool eyeSpaceLighting = false;
  std::string lightKernels;
  bool twoSide = false, separateSpecular = false, localViewer = false, shininessZero = false;
  uint8_t colorMaterial[2]{};
  bool normalize = false, rescaleNormal = false;
  bool flat = false;
  uint32_t userPlanes = 0;
  bool cull = false;
  GLenum polygonModeFront = GL_FILL, polygonModeBack = GL_FILL;
  std::string fragmentKernel;
  std::string texture;  // empty: no texturing; else target, texgen and matrix use
  Mode mode = Mode::Reference;
  std::string toString() const;
};

struct DerivedState {
  // transform
  float mvp[16]{};
  float modelview[16]{};
  float modelviewInverse[16]{};
  bool needEyePosition = false;  // positional lights, local viewer
  // lighting
  bool lighting = false;
  bool eyeSpaceLighting = true;
  bool transformNormals = false;  // multiply by the inverse-transpose (eye-space lighting)
  bool normalize = false;
  bool scaleNormals = false;      // multiply by normalScale
  float normalScale = 1.0f;
  LightingUniforms lightingUniforms;
  bool clampVertexColor = true;
  // viewport and clipping
  ViewportTransform viewport;
  std::array<std::array<float, 4>, kMaxUserPlanes> userPlanes{};  // clip space
  uint32_t userPlaneMask = 0;
  // primitive / raster
  bool flatShade = false;
  bool twoSideColors = false;
  bool cullFront = false, cullBack = false;
  bool frontIsCCW = true;
  GLenum polygonModeFront = GL_FILL, polygonModeBack = GL_FILL;
  bool offsetFill = false, offsetLine = false, offsetPoint = false;
  float offsetFactor = 0, offsetUnits = 0;
  raster::LineState line;
  bool lineStipple = false;
  bool unfilled = false;          // a polygon mode other than GL_FILL
  // llvmpipe hands unfilled polygons, smooth lines/points and stipple to the
  // draw module, and then lets that module (not its own setup) do two-sided
  // colour selection and polygon offset, with the float determinant.
  bool drawModuleTwoSideOffset = false;
  bool trianglesNeedPipeline = false;  // even when nothing is clipped
  bool fog = false;                    // vertices carry the fog coordinate
  bool fogFromDepth = true;            // from the eye position (else the fog coordinate attribute, 0 here)
  GLenum fogDistance = 0x855C;         // GL_EYE_PLANE_ABSOLUTE_NV, GL_EYE_PLANE or GL_EYE_RADIAL_NV
  // Polygon stipple in the pixel stage's y-down rows (null: off); the engine
  // owns the rows (they depend on the height when the pattern was first used).
  const uint32_t* polygonStipple = nullptr;
  bool linesNeedPipeline = false;
  // GL_LINE_SMOOTH / GL_POINT_SMOOTH: the draw module's AA stages turn lines and
  // points into coverage-carrying triangle pairs (raster/smooth_prims.hpp).
  bool lineSmooth = false, pointSmooth = false;
  bool offsetAny = false;
  raster::PointState point;
  // texturing: a texture unit is enabled (the fragment stage samples; the
  // vertex program generates and transforms texture coordinates)
  bool texturing = false;
  tex::ActiveTexture texture;
  TexCoordUniforms texcoords;
  int numVaryings = 4;
  uint32_t perspectiveMask = 0;
  FragmentState fragment;
  bool drawsNothing = false;
  ExactUniforms exact;            // exact mode only
  Mode mode = Mode::Reference;
  bool specialisedKernels = true;  // false: the generic kernels (FIXEDGL_KERNELS=generic)
  PipelineKey key;
};

// Rebuilds the snapshot. Analyses the modelview/projection matrices at the
// points the reference does.
// `texture` is the enabled texture (Engine::activeTexture()).
void computeDerivedState(GLState& st, const Framebuffer& fb, Mode mode, const tex::ActiveTexture& texture,
                         DerivedState& out);
// derived_texture.cpp: texture-coordinate uniforms (before lighting: eye-space
// texgen puts the reference's vertex program in eye space) and the sphere
// map's normal rules (after the modelview is analysed).
void deriveTexCoords(GLState& st, const tex::ActiveTexture& active, DerivedState& d);
void deriveTexGenNormal(GLState& st, DerivedState& d);

// Scratch buffers reused by every draw (no allocation per draw after warm-up).
struct PipelineScratch {
  std::vector<float> eye;      // 4 per vertex
  std::vector<float> normals;  // 3 per vertex
  std::vector<float> colors;   // 4 per vertex (inputs for colour material)
  std::vector<float> acc;      // 16 per vertex: front0, front1, back0, back1
};

}  // namespace fgl
