// GL 1.x state, one plain struct per GL state group, with the spec's initial
// values written in the initialisers. Setters live in the Engine (core/), which
// validates arguments, records errors and marks dirty bits; nothing here has
// behaviour beyond defaults.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "pixels/pixel_transfer.hpp"
#include "texture/texture_object.hpp"
#include "transform/matrix.hpp"

namespace fgl {

using Vec4 = std::array<float, 4>;
using Vec3 = std::array<float, 3>;

inline constexpr int kMaxLights = 8;
inline constexpr int kMaxClipPlanes = 8;  // what the reference reports
inline constexpr int kModelviewStackDepth = 32;
inline constexpr int kProjectionStackDepth = 32;
inline constexpr int kTextureStackDepth = 10;
inline constexpr int kMaxViewportDim = 16384;

// Each entry holds the reference's float matrix and, for the exact mode, the
// same transform composed in double precision with the spec's formulas.
struct MatrixStack {
  std::vector<Matrix> entries;
  std::vector<glm::dmat4> exact;
  int maxDepth;
  explicit MatrixStack(int depth) : entries(1), exact(1, glm::dmat4(1.0)), maxDepth(depth) {
    entries.reserve(static_cast<size_t>(depth));
    exact.reserve(static_cast<size_t>(depth));
  }
  Matrix& top() { return entries.back(); }
  const Matrix& top() const { return entries.back(); }
  glm::dmat4& exactTop() { return exact.back(); }
  const glm::dmat4& exactTop() const { return exact.back(); }
};

struct TransformState {
  GLenum matrixMode = GL_MODELVIEW;
  MatrixStack modelview{kModelviewStackDepth};
  MatrixStack projection{kProjectionStackDepth};
  MatrixStack texture{kTextureStackDepth};
  bool normalize = false;
  bool rescaleNormal = false;
  std::array<std::array<float, 4>, kMaxClipPlanes> eyeClipPlanes{};  // stored in eye space at glClipPlane time
  std::array<glm::dvec4, kMaxClipPlanes> eyeClipPlanesExact{};
  uint32_t clipPlanesEnabled = 0;
};

struct ViewportState {
  int x = 0, y = 0, width = 0, height = 0;  // set to the drawable size at first MakeCurrent
  double nearVal = 0.0, farVal = 1.0;
  bool operator==(const ViewportState&) const = default;
};

struct Light {
  Vec4 ambient{0, 0, 0, 1};
  Vec4 diffuse{0, 0, 0, 1};   // light 0: (1,1,1,1)
  Vec4 specular{0, 0, 0, 1};  // light 0: (1,1,1,1)
  Vec4 eyePosition{0, 0, 1, 0};      // transformed by the modelview at glLight time
  Vec3 eyeSpotDirection{0, 0, -1};   // likewise (upper 3x3)
  glm::dvec4 eyePositionExact{0, 0, 1, 0};  // the same, in double precision (exact mode)
  glm::dvec3 eyeSpotDirectionExact{0, 0, -1};
  float spotExponent = 0;
  float spotCutoff = 180;
  float cosCutoff = -1;  // cosf(cutoff) clamped to >= 0 as the reference keeps it
  float constantAttenuation = 1, linearAttenuation = 0, quadraticAttenuation = 0;
  bool enabled = false;
  bool operator==(const Light&) const = default;
};

struct Material {
  Vec4 ambient{0.2f, 0.2f, 0.2f, 1};
  Vec4 diffuse{0.8f, 0.8f, 0.8f, 1};
  Vec4 specular{0, 0, 0, 1};
  Vec4 emission{0, 0, 0, 1};
  float shininess = 0;
  Vec3 colorIndexes{0, 1, 1};
  bool operator==(const Material&) const = default;
};

struct LightingState {
  bool enabled = false;
  std::array<Light, kMaxLights> lights{};
  Vec4 modelAmbient{0.2f, 0.2f, 0.2f, 1};
  bool localViewer = false;
  bool twoSide = false;
  GLenum colorControl = GL_SINGLE_COLOR;
  std::array<Material, 2> material{};  // [0] front, [1] back
  bool colorMaterialEnabled = false;
  GLenum colorMaterialFace = GL_FRONT_AND_BACK;
  GLenum colorMaterialMode = GL_AMBIENT_AND_DIFFUSE;
  GLenum shadeModel = GL_SMOOTH;
  LightingState() {
    lights[0].diffuse = {1, 1, 1, 1};
    lights[0].specular = {1, 1, 1, 1};
  }
  bool operator==(const LightingState&) const = default;
};

struct CurrentAttribs {
  Vec4 color{1, 1, 1, 1};
  Vec4 secondaryColor{0, 0, 0, 1};
  Vec3 normal{0, 0, 1};
  Vec4 texCoord{0, 0, 0, 1};
  bool edgeFlag = true;
  // The current raster position (glRasterPos, glWindowPos, glBitmap's move):
  // window coordinates with y up, z in [0,1], w = clip w.
  Vec4 rasterPos{0, 0, 0, 1};
  bool rasterPosValid = true;
  float rasterDistance = 0;
  Vec4 rasterColor{1, 1, 1, 1};
  Vec4 rasterSecondaryColor{0, 0, 0, 1};
  Vec4 rasterTexCoord{0, 0, 0, 1};
  float index = 1;  // glIndex: kept and queryable; no effect on an RGBA buffer
};

struct RasterState {
  bool cullEnabled = false;
  GLenum cullFace = GL_BACK;
  GLenum frontFace = GL_CCW;
  GLenum polygonModeFront = GL_FILL, polygonModeBack = GL_FILL;
  float offsetFactor = 0, offsetUnits = 0;
  bool offsetFill = false, offsetLine = false, offsetPoint = false;
  float lineWidth = 1;
  bool lineStippleEnabled = false;
  int lineStippleFactor = 1;
  uint16_t lineStipplePattern = 0xffff;
  float pointSize = 1;
  bool lineSmooth = false, pointSmooth = false, polygonSmooth = false;
  // glPolygonStipple: row 0 is the bottom row; bit 31 of a row is x = 0.
  std::array<uint32_t, 32> polygonStipple = filledStipple();
  static std::array<uint32_t, 32> filledStipple() {
    std::array<uint32_t, 32> rows;
    rows.fill(0xffffffffu);
    return rows;
  }
  bool operator==(const RasterState&) const = default;
};

struct ScissorState {
  bool enabled = false;
  int x = 0, y = 0, width = 0, height = 0;  // set to the drawable size at first MakeCurrent
  bool operator==(const ScissorState&) const = default;
};

struct DepthState {
  bool testEnabled = false;
  GLenum func = GL_LESS;
  bool writeMask = true;
  double clearValue = 1.0;
  bool operator==(const DepthState&) const = default;
};

struct ColorState {
  bool alphaTestEnabled = false;
  GLenum alphaFunc = GL_ALWAYS;
  float alphaRef = 0;
  bool blendEnabled = false;
  GLenum blendSrc = GL_ONE, blendDst = GL_ZERO;
  std::array<bool, 4> writeMask{true, true, true, true};
  Vec4 clearColor{0, 0, 0, 0};
  Vec4 blendColor{0, 0, 0, 0};
  GLenum logicOp = GL_COPY;
  GLuint clearIndex = 0, indexMask = 0xffffffffu;  // colour-index state (no effect in RGBA)  // applied instead of blending while GL_COLOR_LOGIC_OP is enabled
  bool dither = true;
  bool operator==(const ColorState&) const = default;
};

struct StencilState {
  bool testEnabled = false;
  GLenum func = GL_ALWAYS;
  int ref = 0;
  // Initially all ones over the 8 stencil bits; later values are kept whole, as the reference does.
  uint32_t valueMask = 0xffu, writeMask = 0xffu;
  GLenum failOp = GL_KEEP, depthFailOp = GL_KEEP, passOp = GL_KEEP;
  int clearValue = 0;
  bool operator==(const StencilState&) const = default;
};

struct PixelStoreModes {
  int rowLength = 0, skipRows = 0, skipPixels = 0, alignment = 4;
  bool swapBytes = false, lsbFirst = false;
  int imageHeight = 0, skipImages = 0;
};

struct ClientArray {
  bool enabled = false;
  int size = 4;
  GLenum type = GL_FLOAT;
  int stride = 0;
  const void* pointer = nullptr;
};

struct ClientArrays {
  ClientArray vertex{false, 4, GL_FLOAT, 0, nullptr};
  ClientArray normal{false, 3, GL_FLOAT, 0, nullptr};
  ClientArray color{false, 4, GL_FLOAT, 0, nullptr};
  ClientArray texCoord{false, 4, GL_FLOAT, 0, nullptr};
  ClientArray edgeFlag{false, 1, GL_BOOL, 0, nullptr};
  ClientArray index{false, 1, GL_FLOAT, 0, nullptr};
};

struct FogState {
  GLenum mode = GL_EXP;
  float density = 1, start = 0, end = 1, index = 0;
  Vec4 color{0, 0, 0, 0};  // clamped to [0,1] as the reference keeps it for a fixed-point buffer
  Vec4 colorUnclamped{0, 0, 0, 0};
  GLenum coordSource = 0x8452;  // GL_FRAGMENT_DEPTH (GL_FOG_COORDINATE 0x8451: the fog coordinate attribute, 0 here)
  GLenum distanceMode = 0x855C;  // GL_EYE_PLANE_ABSOLUTE_NV (GL_EYE_RADIAL_NV 0x855B, GL_EYE_PLANE)
  bool operator==(const FogState&) const = default;
};

struct HintState {
  GLenum perspectiveCorrection = GL_DONT_CARE, pointSmooth = GL_DONT_CARE, lineSmooth = GL_DONT_CARE,
         polygonSmooth = GL_DONT_CARE, fog = GL_DONT_CARE;
  bool operator==(const HintState&) const = default;
};

// Capabilities the reference accepts in glEnable/glIsEnabled whose rendering
// effect fixedgl does not model yet (fog, texturing, evaluators, logic op,
// polygon stipple, multisample): the enable state is tracked and queryable.
struct TrackedCaps {
  static constexpr GLenum kCaps[] = {
      GL_FOG, GL_TEXTURE_1D, GL_TEXTURE_2D, 0x806F /*GL_TEXTURE_3D*/, 0x8513 /*GL_TEXTURE_CUBE_MAP*/,
      GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q, GL_COLOR_LOGIC_OP,
      GL_INDEX_LOGIC_OP, GL_AUTO_NORMAL, GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL,
      GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4,
      GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP2_COLOR_4, GL_MAP2_INDEX, GL_MAP2_NORMAL,
      GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4,
      GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4, GL_POLYGON_STIPPLE, 0x809D /*GL_MULTISAMPLE*/,
      0x809E /*GL_SAMPLE_ALPHA_TO_COVERAGE*/, 0x809F /*GL_SAMPLE_ALPHA_TO_ONE*/, 0x80A0 /*GL_SAMPLE_COVERAGE*/,
      0x8458 /*GL_COLOR_SUM*/};
  static constexpr int kCount = sizeof(kCaps) / sizeof(kCaps[0]);
  std::array<bool, kCount> enabled{};
  TrackedCaps() { enabled[static_cast<size_t>(indexOf(0x809D))] = true; }  // GL_MULTISAMPLE starts enabled
  static int indexOf(GLenum cap) {
    for (int i = 0; i < kCount; ++i)
      if (kCaps[i] == cap) return i;
    return -1;
  }
};

// All of GL 1.x state that the engine keeps, grouped as the spec groups it.
struct GLState {
  TransformState transform;
  ViewportState viewport;
  LightingState lighting;
  CurrentAttribs current;
  RasterState raster;
  ScissorState scissor;
  DepthState depth;
  ColorState color;
  StencilState stencil;
  PixelStoreModes pack, unpack;
  pix::PixelTransferState pixelTransfer;
  float zoomX = 1, zoomY = 1;
  ClientArrays arrays;
  HintState hints;
  FogState fog;
  TrackedCaps trackedCaps;
  tex::TextureUnitState texture;
  bool clampVertexColor = true;  // reference default (GL_CLAMP_VERTEX_COLOR)
};

}  // namespace fgl
