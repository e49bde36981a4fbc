// glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib.
//
// A push saves the whole state (cheap next to a frame) with its mask; a pop
// restores the groups of that mask in the reference's order. Enables are
// restored through glEnable/glDisable, as the reference does, because enabling
// GL_COLOR_MATERIAL copies the current colour into the material at once; the
// lighting group then restores the materials themselves.
#include "core/engine.hpp"

namespace fgl {
namespace {

constexpr size_t kMaxAttribStackDepth = 16;  // the reference's limits
constexpr size_t kMaxClientAttribStackDepth = 16;

// Every capability of the enable group, in the reference's restore order.
std::vector<GLenum> enableGroupCaps() {
  std::vector<GLenum> caps = {GL_ALPHA_TEST, GL_BLEND};
  for (int i = 0; i < kMaxClipPlanes; ++i) caps.push_back(GL_CLIP_PLANE0 + static_cast<GLenum>(i));
  caps.insert(caps.end(), {GL_COLOR_MATERIAL, GL_CULL_FACE, GL_DEPTH_TEST, GL_DITHER, GL_FOG, GL_LIGHTING,
                           GL_LINE_SMOOTH, GL_LINE_STIPPLE, GL_INDEX_LOGIC_OP, GL_COLOR_LOGIC_OP});
  for (int i = 0; i < kMaxLights; ++i) caps.push_back(GL_LIGHT0 + static_cast<GLenum>(i));
  caps.insert(caps.end(),
              {GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2,
               GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP2_COLOR_4,
               GL_MAP2_INDEX, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2,
               GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4, GL_AUTO_NORMAL,
               GL_NORMALIZE, GL_RESCALE_NORMAL, GL_POINT_SMOOTH, GL_POLYGON_OFFSET_POINT, GL_POLYGON_OFFSET_LINE,
               GL_POLYGON_OFFSET_FILL, GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE, GL_SCISSOR_TEST, GL_STENCIL_TEST,
               0x809D /*GL_MULTISAMPLE*/, 0x809E /*GL_SAMPLE_ALPHA_TO_COVERAGE*/, 0x809F /*GL_SAMPLE_ALPHA_TO_ONE*/,
               0x80A0 /*GL_SAMPLE_COVERAGE*/, GL_TEXTURE_1D, GL_TEXTURE_2D, 0x806F /*GL_TEXTURE_3D*/,
               0x8513 /*GL_TEXTURE_CUBE_MAP*/, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q,
               0x8458 /*GL_COLOR_SUM*/});
  return caps;
}

const std::vector<GLenum>& allEnableCaps() {
  static const std::vector<GLenum> caps = enableGroupCaps();
  return caps;
}

// Tracked capabilities (no rendering effect yet) that belong to a group other than "enable".
void copyTracked(GLState& dst, const GLState& src, std::initializer_list<GLenum> caps) {
  for (const GLenum cap : caps) {
    const int i = TrackedCaps::indexOf(cap);
    if (i >= 0) dst.trackedCaps.enabled[static_cast<size_t>(i)] = src.trackedCaps.enabled[static_cast<size_t>(i)];
  }
}

}  // namespace

GLbitfield Engine::attribGroupsOfCap(GLenum cap) {
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) return GL_LIGHTING_BIT | GL_ENABLE_BIT;
  if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + kMaxClipPlanes) return GL_TRANSFORM_BIT | GL_ENABLE_BIT;
  if (cap >= GL_MAP1_COLOR_4 && cap <= GL_MAP1_VERTEX_4) return GL_EVAL_BIT | GL_ENABLE_BIT;
  if (cap >= GL_MAP2_COLOR_4 && cap <= GL_MAP2_VERTEX_4) return GL_EVAL_BIT | GL_ENABLE_BIT;
  switch (cap) {
    case GL_LIGHTING: case GL_COLOR_MATERIAL: return GL_LIGHTING_BIT | GL_ENABLE_BIT;
    case GL_ALPHA_TEST: case GL_BLEND: case GL_DITHER: case GL_COLOR_LOGIC_OP: case GL_INDEX_LOGIC_OP:
      return GL_COLOR_BUFFER_BIT | GL_ENABLE_BIT;
    case GL_DEPTH_TEST: return GL_DEPTH_BUFFER_BIT | GL_ENABLE_BIT;
    case GL_STENCIL_TEST: return GL_STENCIL_BUFFER_BIT | GL_ENABLE_BIT;
    case GL_SCISSOR_TEST: return GL_SCISSOR_BIT | GL_ENABLE_BIT;
    case GL_CULL_FACE: case GL_POLYGON_OFFSET_FILL: case GL_POLYGON_OFFSET_LINE: case GL_POLYGON_OFFSET_POINT:
    case GL_POLYGON_SMOOTH: case GL_POLYGON_STIPPLE:
      return GL_POLYGON_BIT | GL_ENABLE_BIT;
    case GL_LINE_SMOOTH: case GL_LINE_STIPPLE: return GL_LINE_BIT | GL_ENABLE_BIT;
    case GL_POINT_SMOOTH: return GL_POINT_BIT | GL_ENABLE_BIT;
    case GL_FOG: return GL_FOG_BIT | GL_ENABLE_BIT;
    case GL_NORMALIZE: case GL_RESCALE_NORMAL: return GL_TRANSFORM_BIT | GL_ENABLE_BIT;
    case GL_AUTO_NORMAL: return GL_EVAL_BIT | GL_ENABLE_BIT;
    case GL_TEXTURE_1D: case GL_TEXTURE_2D: case 0x806F: case 0x8513: case GL_TEXTURE_GEN_S: case GL_TEXTURE_GEN_T:
    case GL_TEXTURE_GEN_R: case GL_TEXTURE_GEN_Q:
      return GL_TEXTURE_BIT | GL_ENABLE_BIT;
    case 0x809D: case 0x809E: case 0x809F: case 0x80A0: return GL_MULTISAMPLE_BIT | GL_ENABLE_BIT;
    default: return GL_ENABLE_BIT;
  }
}

void Engine::pushAttrib(GLbitfield mask) {
  FGL_COMPILED(pushAttrib(mask));
  if (rejectInsideBeginEnd()) return;
  if (attribStack_.size() >= kMaxAttribStackDepth) return recordError(GL_STACK_OVERFLOW);
  flushVertices();
  AttribEntry e;
  e.mask = mask;
  e.state = st_;
  e.listBase = listBase_;
  e.evalGrid = eval_.grid;
  for (const GLenum cap : allEnableCaps()) e.enables.push_back(isEnabled(cap) != GL_FALSE);
  e.outerPopAttribState = popAttribState_;
  popAttribState_ = 0;
  attribStack_.push_back(std::move(e));
  // texture state: the texture objects' parameters (one entry per push)
  textureAttribStack_.push_back(saveTextureAttribs());
  pushBufferAttrib();  // accumulation buffer, draw and read buffers (engine_accum.cpp)
}

void Engine::popAttrib() {
  FGL_COMPILED(popAttrib());
  if (rejectInsideBeginEnd()) return;
  if (attribStack_.empty()) return recordError(GL_STACK_UNDERFLOW);
  beforeStateChange();
  const AttribEntry e = std::move(attribStack_.back());
  attribStack_.pop_back();
  // The reference mode restores only what changed at this level (see
  // touchAttribGroups); the spec modes restore every group of the mask.
  const GLbitfield m = mode_ == Mode::Reference ? e.mask & popAttribState_ : e.mask;
  const GLState& s = e.state;
  // Restoring runs engine commands: none of them may be compiled into a list.
  const bool compiling = compile_.active;
  compile_.active = false;

  if (m & GL_COLOR_BUFFER_BIT) {
    st_.color = s.color;
    copyTracked(st_, s, {GL_INDEX_LOGIC_OP, GL_COLOR_LOGIC_OP});
  }
  if (m & GL_CURRENT_BIT) st_.current = s.current;
  if (m & GL_DEPTH_BUFFER_BIT) st_.depth = s.depth;
  if (m & GL_ENABLE_BIT) {
    const std::vector<GLenum>& caps = allEnableCaps();
    for (size_t i = 0; i < caps.size(); ++i) {
      // The reference saves but never restores the light enables and
      // GL_COLOR_SUM here (only the lighting group brings lights back).
      const bool skippedByReference = (caps[i] >= GL_LIGHT0 && caps[i] < GL_LIGHT0 + kMaxLights) || caps[i] == 0x8458;
      if (mode_ == Mode::Reference && skippedByReference) continue;
      if ((isEnabled(caps[i]) != GL_FALSE) != e.enables[i]) setEnabled(caps[i], e.enables[i]);
    }
  }
  if (m & GL_EVAL_BIT) eval_.grid = e.evalGrid;
  if (m & GL_EVAL_BIT)
    copyTracked(st_, s,
                {GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2,
                 GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP2_COLOR_4,
                 GL_MAP2_INDEX, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2,
                 GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4, GL_AUTO_NORMAL});
  if (m & GL_FOG_BIT) {
    copyTracked(st_, s, {GL_FOG});
    st_.fog = s.fog;
  }
  if (m & GL_HINT_BIT) st_.hints = s.hints;
  if (m & GL_LIGHTING_BIT) {
    st_.lighting = s.lighting;
    st_.clampVertexColor = s.clampVertexColor;
  }
  if (m & GL_LINE_BIT) {
    st_.raster.lineSmooth = s.raster.lineSmooth;
    st_.raster.lineStippleEnabled = s.raster.lineStippleEnabled;
    st_.raster.lineStippleFactor = s.raster.lineStippleFactor;
    st_.raster.lineStipplePattern = s.raster.lineStipplePattern;
    st_.raster.lineWidth = s.raster.lineWidth;
  }
  if (m & GL_LIST_BIT) listBase_ = e.listBase;
  if (m & GL_POINT_BIT) {
    st_.raster.pointSize = s.raster.pointSize;
    st_.raster.pointSmooth = s.raster.pointSmooth;
  }
  if (m & GL_POLYGON_BIT) {
    RasterState& r = st_.raster;
    r.cullFace = s.raster.cullFace;
    r.frontFace = s.raster.frontFace;
    r.polygonModeFront = s.raster.polygonModeFront;
    r.polygonModeBack = s.raster.polygonModeBack;
    r.offsetFactor = s.raster.offsetFactor;
    r.offsetUnits = s.raster.offsetUnits;
    r.polygonSmooth = s.raster.polygonSmooth;
    r.cullEnabled = s.raster.cullEnabled;
    r.offsetPoint = s.raster.offsetPoint;
    r.offsetLine = s.raster.offsetLine;
    r.offsetFill = s.raster.offsetFill;
    copyTracked(st_, s, {GL_POLYGON_STIPPLE});
  }
  if (m & GL_POLYGON_STIPPLE_BIT) st_.raster.polygonStipple = s.raster.polygonStipple;
  if (m & GL_SCISSOR_BIT) st_.scissor = s.scissor;
  if (m & GL_STENCIL_BUFFER_BIT) st_.stencil = s.stencil;
  if (m & GL_TRANSFORM_BIT) {
    TransformState& t = st_.transform;
    t.matrixMode = s.transform.matrixMode;
    t.eyeClipPlanes = s.transform.eyeClipPlanes;
    t.eyeClipPlanesExact = s.transform.eyeClipPlanesExact;
    t.clipPlanesEnabled = s.transform.clipPlanesEnabled;
    t.normalize = s.transform.normalize;
    t.rescaleNormal = s.transform.rescaleNormal;
  }
  // texture state: enables, environment, texgen, then bindings and object parameters
  const TextureAttribSave textureSave = std::move(textureAttribStack_.back());
  textureAttribStack_.pop_back();
  if (m & GL_TEXTURE_BIT) {
    copyTracked(st_, s,
                {GL_TEXTURE_1D, GL_TEXTURE_2D, 0x806F, 0x8513, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                 GL_TEXTURE_GEN_Q});
    const GLuint bound1D = st_.texture.bound1D, bound2D = st_.texture.bound2D;
    const bool coordReplace = st_.texture.coordReplace;
    st_.texture = s.texture;
    st_.texture.bound1D = bound1D;
    st_.texture.bound2D = bound2D;
    st_.texture.coordReplace = coordReplace;
    restoreTextureAttribs(textureSave);
  }
  if (m & GL_POINT_BIT) st_.texture.coordReplace = s.texture.coordReplace;  // texture state: GL_COORD_REPLACE
  if (m & GL_VIEWPORT_BIT) st_.viewport = s.viewport;
  if (m & GL_MULTISAMPLE_BIT) copyTracked(st_, s, {0x809D, 0x809E, 0x809F, 0x80A0});
  // [pixel-mode block] pixel transfer and zoom (not the pixel maps, which no group holds)
  if (m & GL_PIXEL_MODE_BIT) {
    const auto maps = st_.pixelTransfer.maps;
    st_.pixelTransfer = s.pixelTransfer;
    st_.pixelTransfer.maps = maps;
    st_.zoomX = s.zoomX;
    st_.zoomY = s.zoomY;
  }
  // [end pixel-mode block]
  popBufferAttrib(m);  // accumulation buffer, draw and read buffers (engine_accum.cpp)

  compile_.active = compiling;
  popAttribState_ = e.outerPopAttribState;
  markDirty();
}

void Engine::pushClientAttrib(GLbitfield mask) {
  if (rejectInsideBeginEnd()) return;
  if (clientAttribStack_.size() >= kMaxClientAttribStackDepth) return recordError(GL_STACK_OVERFLOW);
  ClientAttribEntry e;
  e.mask = mask;
  e.pack = st_.pack;
  e.unpack = st_.unpack;
  e.arrays = st_.arrays;
  clientAttribStack_.push_back(e);
}

void Engine::popClientAttrib() {
  if (rejectInsideBeginEnd()) return;
  if (clientAttribStack_.empty()) return recordError(GL_STACK_UNDERFLOW);
  flushVertices();
  const ClientAttribEntry e = clientAttribStack_.back();
  clientAttribStack_.pop_back();
  if (e.mask & GL_CLIENT_PIXEL_STORE_BIT) {
    st_.pack = e.pack;
    st_.unpack = e.unpack;
  }
  if (e.mask & GL_CLIENT_VERTEX_ARRAY_BIT) st_.arrays = e.arrays;
  markDirty();
}

}  // namespace fgl
