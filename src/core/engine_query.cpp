// glGet*: every query answers from one table-like switch that yields typed
// values; the four glGet entry points convert them by the spec's rules
// (§6.1.2: colours and normalised values map to the full integer range, other
// floats round to the nearest integer, booleans are value != 0).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/engine.hpp"
#include "core/query_convert.hpp"
#include "raster/triangle_setup.hpp"

namespace fgl {
namespace {

enum class Kind { Int, UInt, Float, Bool, Enum, Normalized, Matrix };

struct Values {
  Kind kind = Kind::Int;
  int count = 0;
  double v[16]{};
  void set(Kind k, std::initializer_list<double> list) {
    kind = k;
    count = 0;
    for (double x : list) v[count++] = x;
  }
  void setTransposed(const float* m) {
    kind = Kind::Matrix;
    count = 16;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) v[c * 4 + r] = m[r * 4 + c];
  }
  void setMatrix(const float* m) {
    kind = Kind::Matrix;
    count = 16;
    for (int i = 0; i < 16; ++i) v[i] = m[i];
  }
};

}  // namespace

namespace {

bool queryState(GLState& st, const Framebuffer& fb, GLenum pname, Values& out) {
  using K = Kind;
  const auto& t = st.transform;
  const auto& ls = st.lighting;
  const auto& rs = st.raster;
  switch (pname) {
    case GL_MATRIX_MODE: out.set(K::Enum, {double(t.matrixMode)}); return true;
    case GL_MODELVIEW_MATRIX: out.setMatrix(st.transform.modelview.top().data()); return true;
    case GL_PROJECTION_MATRIX: out.setMatrix(st.transform.projection.top().data()); return true;
    case GL_TEXTURE_MATRIX: out.setMatrix(st.transform.texture.top().data()); return true;
    case GL_MODELVIEW_STACK_DEPTH: out.set(K::Int, {double(t.modelview.entries.size())}); return true;
    case GL_PROJECTION_STACK_DEPTH: out.set(K::Int, {double(t.projection.entries.size())}); return true;
    case GL_TEXTURE_STACK_DEPTH: out.set(K::Int, {double(t.texture.entries.size())}); return true;
    case GL_MAX_MODELVIEW_STACK_DEPTH: out.set(K::Int, {double(kModelviewStackDepth)}); return true;
    case GL_MAX_PROJECTION_STACK_DEPTH: out.set(K::Int, {double(kProjectionStackDepth)}); return true;
    case GL_MAX_TEXTURE_STACK_DEPTH: out.set(K::Int, {double(kTextureStackDepth)}); return true;
    case GL_VIEWPORT:
      out.set(K::Int, {double(st.viewport.x), double(st.viewport.y), double(st.viewport.width), double(st.viewport.height)});
      return true;
    case GL_DEPTH_RANGE: out.set(K::Normalized, {st.viewport.nearVal, st.viewport.farVal}); return true;
    case GL_ALIASED_POINT_SIZE_RANGE: out.set(K::Float, {1.0, 255.0}); return true;
    case GL_ALIASED_LINE_WIDTH_RANGE: out.set(K::Float, {1.0, 255.0}); return true;
    case GL_MAX_ELEMENTS_VERTICES: case GL_MAX_ELEMENTS_INDICES: out.set(K::Int, {3000}); return true;
    case GL_SAMPLE_BUFFERS: case GL_SAMPLES: out.set(K::Int, {0}); return true;
    // texture state
    case GL_MAX_TEXTURE_SIZE: out.set(K::Int, {double(tex::kMaxTextureSize)}); return true;
    case GL_TEXTURE_BINDING_1D: out.set(K::Int, {double(st.texture.bound1D)}); return true;
    case GL_TEXTURE_BINDING_2D: out.set(K::Int, {double(st.texture.bound2D)}); return true;
    // end texture state
    case GL_MAX_ATTRIB_STACK_DEPTH: case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: out.set(K::Int, {16}); return true;
    case GL_MAX_NAME_STACK_DEPTH: case GL_MAX_LIST_NESTING: out.set(K::Int, {64}); return true;
    case GL_BLEND_EQUATION: out.set(K::Enum, {double(GL_FUNC_ADD)}); return true;
    case GL_BLEND_COLOR: {
      const auto& c = st.color.blendColor;
      out.set(K::Normalized, {c[0], c[1], c[2], c[3]});
      return true;
    }
    case GL_CURRENT_SECONDARY_COLOR: {
      const auto& c = st.current.secondaryColor;
      out.set(K::Normalized, {c[0], c[1], c[2], c[3]});
      return true;
    }
    case GL_INDEX_ARRAY: out.set(K::Bool, {double(st.arrays.index.enabled)}); return true;
    case GL_INDEX_ARRAY_TYPE: out.set(K::Enum, {double(st.arrays.index.type)}); return true;
    case GL_INDEX_ARRAY_STRIDE: out.set(K::Int, {double(st.arrays.index.stride)}); return true;
    case GL_TRANSPOSE_MODELVIEW_MATRIX: out.setTransposed(st.transform.modelview.top().data()); return true;
    case GL_TRANSPOSE_PROJECTION_MATRIX: out.setTransposed(st.transform.projection.top().data()); return true;
    case GL_TRANSPOSE_TEXTURE_MATRIX: out.setTransposed(st.transform.texture.top().data()); return true;
    case GL_MAX_VIEWPORT_DIMS: out.set(K::Int, {double(kMaxViewportDim), double(kMaxViewportDim)}); return true;
    case GL_NORMALIZE: out.set(K::Bool, {double(t.normalize)}); return true;
    case GL_RESCALE_NORMAL: out.set(K::Bool, {double(t.rescaleNormal)}); return true;
    case GL_MAX_CLIP_PLANES: out.set(K::Int, {double(kMaxClipPlanes)}); return true;
    case GL_MAX_LIGHTS: out.set(K::Int, {double(kMaxLights)}); return true;
    case GL_LIGHTING: out.set(K::Bool, {double(ls.enabled)}); return true;
    case GL_LIGHT_MODEL_AMBIENT:
      out.set(K::Normalized, {ls.modelAmbient[0], ls.modelAmbient[1], ls.modelAmbient[2], ls.modelAmbient[3]});
      return true;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: out.set(K::Bool, {double(ls.localViewer)}); return true;
    case GL_LIGHT_MODEL_TWO_SIDE: out.set(K::Bool, {double(ls.twoSide)}); return true;
    case GL_LIGHT_MODEL_COLOR_CONTROL: out.set(K::Enum, {double(ls.colorControl)}); return true;
    case GL_COLOR_MATERIAL: out.set(K::Bool, {double(ls.colorMaterialEnabled)}); return true;
    case GL_COLOR_MATERIAL_FACE: out.set(K::Enum, {double(ls.colorMaterialFace)}); return true;
    case GL_COLOR_MATERIAL_PARAMETER: out.set(K::Enum, {double(ls.colorMaterialMode)}); return true;
    case GL_SHADE_MODEL: out.set(K::Enum, {double(ls.shadeModel)}); return true;
    case GL_CURRENT_COLOR: {
      const auto& c = st.current.color;
      out.set(K::Normalized, {c[0], c[1], c[2], c[3]});
      return true;
    }
    case GL_CURRENT_NORMAL: {
      const auto& n = st.current.normal;
      out.set(K::Normalized, {n[0], n[1], n[2]});
      return true;
    }
    case GL_CURRENT_TEXTURE_COORDS: {
      const auto& c = st.current.texCoord;
      out.set(K::Float, {c[0], c[1], c[2], c[3]});
      return true;
    }
    case GL_EDGE_FLAG: out.set(K::Bool, {double(st.current.edgeFlag)}); return true;
    case GL_CULL_FACE: out.set(K::Bool, {double(rs.cullEnabled)}); return true;
    case GL_CULL_FACE_MODE: out.set(K::Enum, {double(rs.cullFace)}); return true;
    case GL_FRONT_FACE: out.set(K::Enum, {double(rs.frontFace)}); return true;
    case GL_POLYGON_MODE: out.set(K::Enum, {double(rs.polygonModeFront), double(rs.polygonModeBack)}); return true;
    case GL_POLYGON_OFFSET_FACTOR: out.set(K::Float, {rs.offsetFactor}); return true;
    case GL_POLYGON_OFFSET_UNITS: out.set(K::Float, {rs.offsetUnits}); return true;
    case GL_POLYGON_OFFSET_FILL: out.set(K::Bool, {double(rs.offsetFill)}); return true;
    case GL_POLYGON_OFFSET_LINE: out.set(K::Bool, {double(rs.offsetLine)}); return true;
    case GL_POLYGON_OFFSET_POINT: out.set(K::Bool, {double(rs.offsetPoint)}); return true;
    case GL_LINE_WIDTH: out.set(K::Float, {rs.lineWidth}); return true;
    case GL_LINE_WIDTH_RANGE: out.set(K::Float, {1.0, 255.0}); return true;
    case GL_LINE_WIDTH_GRANULARITY: out.set(K::Float, {double(0.1f)}); return true;
    case GL_LINE_STIPPLE: out.set(K::Bool, {double(rs.lineStippleEnabled)}); return true;
    case GL_LINE_STIPPLE_PATTERN: out.set(K::Int, {double(rs.lineStipplePattern)}); return true;
    case GL_LINE_STIPPLE_REPEAT: out.set(K::Int, {double(rs.lineStippleFactor)}); return true;
    case GL_LINE_SMOOTH: out.set(K::Bool, {double(rs.lineSmooth)}); return true;
    case GL_POINT_SIZE: out.set(K::Float, {rs.pointSize}); return true;
    case GL_POINT_SIZE_RANGE: out.set(K::Float, {1.0, 255.0}); return true;
    case GL_POINT_SIZE_GRANULARITY: out.set(K::Float, {double(0.1f)}); return true;
    case GL_POINT_SMOOTH: out.set(K::Bool, {double(rs.pointSmooth)}); return true;
    case GL_POLYGON_SMOOTH: out.set(K::Bool, {double(rs.polygonSmooth)}); return true;
    case GL_SCISSOR_TEST: out.set(K::Bool, {double(st.scissor.enabled)}); return true;
    case GL_SCISSOR_BOX:
      out.set(K::Int, {double(st.scissor.x), double(st.scissor.y), double(st.scissor.width), double(st.scissor.height)});
      return true;
    case GL_DEPTH_TEST: out.set(K::Bool, {double(st.depth.testEnabled)}); return true;
    case GL_DEPTH_FUNC: out.set(K::Enum, {double(st.depth.func)}); return true;
    case GL_DEPTH_WRITEMASK: out.set(K::Bool, {double(st.depth.writeMask)}); return true;
    case GL_DEPTH_CLEAR_VALUE: out.set(K::Normalized, {st.depth.clearValue}); return true;
    case GL_ALPHA_TEST: out.set(K::Bool, {double(st.color.alphaTestEnabled)}); return true;
    case GL_ALPHA_TEST_FUNC: out.set(K::Enum, {double(st.color.alphaFunc)}); return true;
    case GL_ALPHA_TEST_REF: out.set(K::Normalized, {st.color.alphaRef}); return true;
    case GL_BLEND: out.set(K::Bool, {double(st.color.blendEnabled)}); return true;
    case GL_BLEND_SRC: out.set(K::Enum, {double(st.color.blendSrc)}); return true;
    case GL_BLEND_DST: out.set(K::Enum, {double(st.color.blendDst)}); return true;
    case GL_DITHER: out.set(K::Bool, {double(st.color.dither)}); return true;
    case GL_COLOR_WRITEMASK: {
      const auto& m = st.color.writeMask;
      out.set(K::Bool, {double(m[0]), double(m[1]), double(m[2]), double(m[3])});
      return true;
    }
    case GL_COLOR_CLEAR_VALUE: {
      // Stored as given, reported clamped (the reference's RGBA8 buffer clamps on query).
      const auto& c = st.color.clearColor;
      auto cl = [](float x) { return double(std::clamp(x, 0.0f, 1.0f)); };
      out.set(K::Normalized, {cl(c[0]), cl(c[1]), cl(c[2]), cl(c[3])});
      return true;
    }
    case GL_STENCIL_TEST: out.set(K::Bool, {double(st.stencil.testEnabled)}); return true;
    case GL_STENCIL_FUNC: out.set(K::Enum, {double(st.stencil.func)}); return true;
    case GL_STENCIL_REF: out.set(K::Int, {double(std::clamp(st.stencil.ref, 0, 255))}); return true;
    case GL_STENCIL_VALUE_MASK: out.set(K::UInt, {double(st.stencil.valueMask)}); return true;
    case GL_STENCIL_WRITEMASK: out.set(K::UInt, {double(st.stencil.writeMask)}); return true;
    case GL_STENCIL_FAIL: out.set(K::Enum, {double(st.stencil.failOp)}); return true;
    case GL_STENCIL_PASS_DEPTH_FAIL: out.set(K::Enum, {double(st.stencil.depthFailOp)}); return true;
    case GL_STENCIL_PASS_DEPTH_PASS: out.set(K::Enum, {double(st.stencil.passOp)}); return true;
    case GL_STENCIL_CLEAR_VALUE: out.set(K::Int, {double(st.stencil.clearValue)}); return true;
    case GL_RED_BITS: case GL_GREEN_BITS: case GL_BLUE_BITS: case GL_ALPHA_BITS: out.set(K::Int, {8}); return true;
    case GL_DEPTH_BITS: out.set(K::Int, {double(fb.depthBits)}); return true;
    case GL_STENCIL_BITS: out.set(K::Int, {double(fb.stencilBits)}); return true;
    case GL_SUBPIXEL_BITS: out.set(K::Int, {double(raster::kSubpixelBits)}); return true;
    case GL_RGBA_MODE: out.set(K::Bool, {1}); return true;
    case GL_INDEX_MODE: out.set(K::Bool, {0}); return true;
    case GL_DOUBLEBUFFER: out.set(K::Bool, {0}); return true;
    case GL_STEREO: out.set(K::Bool, {0}); return true;
    case GL_AUX_BUFFERS: out.set(K::Int, {0}); return true;
    case GL_PACK_ALIGNMENT: out.set(K::Int, {double(st.pack.alignment)}); return true;
    case GL_PACK_ROW_LENGTH: out.set(K::Int, {double(st.pack.rowLength)}); return true;
    case GL_PACK_SKIP_ROWS: out.set(K::Int, {double(st.pack.skipRows)}); return true;
    case GL_PACK_SKIP_PIXELS: out.set(K::Int, {double(st.pack.skipPixels)}); return true;
    case GL_PACK_SWAP_BYTES: out.set(K::Bool, {double(st.pack.swapBytes)}); return true;
    case GL_PACK_LSB_FIRST: out.set(K::Bool, {double(st.pack.lsbFirst)}); return true;
    case GL_UNPACK_ALIGNMENT: out.set(K::Int, {double(st.unpack.alignment)}); return true;
    case GL_UNPACK_ROW_LENGTH: out.set(K::Int, {double(st.unpack.rowLength)}); return true;
    case GL_UNPACK_SKIP_ROWS: out.set(K::Int, {double(st.unpack.skipRows)}); return true;
    case GL_UNPACK_SKIP_PIXELS: out.set(K::Int, {double(st.unpack.skipPixels)}); return true;
    case GL_UNPACK_SWAP_BYTES: out.set(K::Bool, {double(st.unpack.swapBytes)}); return true;
    case GL_UNPACK_LSB_FIRST: out.set(K::Bool, {double(st.unpack.lsbFirst)}); return true;
    case GL_VERTEX_ARRAY: out.set(K::Bool, {double(st.arrays.vertex.enabled)}); return true;
    case GL_VERTEX_ARRAY_SIZE: out.set(K::Int, {double(st.arrays.vertex.size)}); return true;
    case GL_VERTEX_ARRAY_TYPE: out.set(K::Enum, {double(st.arrays.vertex.type)}); return true;
    case GL_VERTEX_ARRAY_STRIDE: out.set(K::Int, {double(st.arrays.vertex.stride)}); return true;
    case GL_NORMAL_ARRAY: out.set(K::Bool, {double(st.arrays.normal.enabled)}); return true;
    case GL_NORMAL_ARRAY_TYPE: out.set(K::Enum, {double(st.arrays.normal.type)}); return true;
    case GL_NORMAL_ARRAY_STRIDE: out.set(K::Int, {double(st.arrays.normal.stride)}); return true;
    case GL_COLOR_ARRAY: out.set(K::Bool, {double(st.arrays.color.enabled)}); return true;
    case GL_COLOR_ARRAY_SIZE: out.set(K::Int, {double(st.arrays.color.size)}); return true;
    case GL_COLOR_ARRAY_TYPE: out.set(K::Enum, {double(st.arrays.color.type)}); return true;
    case GL_COLOR_ARRAY_STRIDE: out.set(K::Int, {double(st.arrays.color.stride)}); return true;
    case GL_TEXTURE_COORD_ARRAY: out.set(K::Bool, {double(st.arrays.texCoord.enabled)}); return true;
    case GL_TEXTURE_COORD_ARRAY_SIZE: out.set(K::Int, {double(st.arrays.texCoord.size)}); return true;
    case GL_TEXTURE_COORD_ARRAY_TYPE: out.set(K::Enum, {double(st.arrays.texCoord.type)}); return true;
    case GL_TEXTURE_COORD_ARRAY_STRIDE: out.set(K::Int, {double(st.arrays.texCoord.stride)}); return true;
    case GL_EDGE_FLAG_ARRAY: out.set(K::Bool, {double(st.arrays.edgeFlag.enabled)}); return true;
    case GL_EDGE_FLAG_ARRAY_STRIDE: out.set(K::Int, {double(st.arrays.edgeFlag.stride)}); return true;
    case GL_PERSPECTIVE_CORRECTION_HINT: out.set(K::Enum, {double(st.hints.perspectiveCorrection)}); return true;
    case GL_POINT_SMOOTH_HINT: out.set(K::Enum, {double(st.hints.pointSmooth)}); return true;
    case GL_LINE_SMOOTH_HINT: out.set(K::Enum, {double(st.hints.lineSmooth)}); return true;
    case GL_POLYGON_SMOOTH_HINT: out.set(K::Enum, {double(st.hints.polygonSmooth)}); return true;
    case GL_FOG_HINT: out.set(K::Enum, {double(st.hints.fog)}); return true;
    // [pixel transfer block]
    case GL_MAP_COLOR: out.set(K::Bool, {double(st.pixelTransfer.mapColor)}); return true;
    case GL_MAP_STENCIL: out.set(K::Bool, {double(st.pixelTransfer.mapStencil)}); return true;
    case GL_INDEX_SHIFT: out.set(K::Int, {double(st.pixelTransfer.indexShift)}); return true;
    case GL_INDEX_OFFSET: out.set(K::Int, {double(st.pixelTransfer.indexOffset)}); return true;
    case GL_RED_SCALE: case GL_GREEN_SCALE: case GL_BLUE_SCALE: case GL_ALPHA_SCALE: {
      const size_t c = pname == GL_RED_SCALE ? 0 : pname == GL_GREEN_SCALE ? 1 : pname == GL_BLUE_SCALE ? 2 : 3;
      out.set(K::Float, {st.pixelTransfer.scale[c]});
      return true;
    }
    case GL_RED_BIAS: case GL_GREEN_BIAS: case GL_BLUE_BIAS: case GL_ALPHA_BIAS: {
      const size_t c = pname == GL_RED_BIAS ? 0 : pname == GL_GREEN_BIAS ? 1 : pname == GL_BLUE_BIAS ? 2 : 3;
      out.set(K::Float, {st.pixelTransfer.bias[c]});
      return true;
    }
    case GL_DEPTH_SCALE: out.set(K::Float, {st.pixelTransfer.depthScale}); return true;
    case GL_DEPTH_BIAS: out.set(K::Float, {st.pixelTransfer.depthBias}); return true;
    case GL_ZOOM_X: out.set(K::Float, {st.zoomX}); return true;
    case GL_ZOOM_Y: out.set(K::Float, {st.zoomY}); return true;
    case GL_MAX_PIXEL_MAP_TABLE: out.set(K::Int, {double(pix::kMaxPixelMapTable)}); return true;
    case GL_PIXEL_MAP_I_TO_I_SIZE: case GL_PIXEL_MAP_S_TO_S_SIZE: case GL_PIXEL_MAP_I_TO_R_SIZE:
    case GL_PIXEL_MAP_I_TO_G_SIZE: case GL_PIXEL_MAP_I_TO_B_SIZE: case GL_PIXEL_MAP_I_TO_A_SIZE:
    case GL_PIXEL_MAP_R_TO_R_SIZE: case GL_PIXEL_MAP_G_TO_G_SIZE: case GL_PIXEL_MAP_B_TO_B_SIZE:
    case GL_PIXEL_MAP_A_TO_A_SIZE:
      out.set(K::Int, {double(st.pixelTransfer.maps[size_t(pname - GL_PIXEL_MAP_I_TO_I_SIZE)].size)});
      return true;
    // [end pixel transfer block]
    default: break;
  }
  if (pname >= GL_LIGHT0 && pname < GL_LIGHT0 + kMaxLights) {
    out.set(K::Bool, {double(ls.lights[pname - GL_LIGHT0].enabled)});
    return true;
  }
  if (pname >= GL_CLIP_PLANE0 && pname < GL_CLIP_PLANE0 + kMaxClipPlanes) {
    out.set(K::Bool, {double((t.clipPlanesEnabled >> (pname - GL_CLIP_PLANE0)) & 1u)});
    return true;
  }
  if (const int tracked = TrackedCaps::indexOf(pname); tracked >= 0) {
    out.set(K::Bool, {double(st.trackedCaps.enabled[static_cast<size_t>(tracked)])});
    return true;
  }
  return false;
}

using queryconv::normalizedToInt;
using queryconv::roundToInt;

}  // namespace

namespace {

// State kept by the engine itself rather than in GLState (display lists, attribute stacks).
bool queryAll(const Engine& e, GLState& st, const Framebuffer& fb, GLenum pname, Values& out) {
  switch (pname) {
    case GL_LIST_INDEX: out.set(Kind::Int, {double(static_cast<int32_t>(e.compilingListName()))}); return true;
    case GL_LIST_MODE: out.set(Kind::Enum, {double(e.compilingListMode())}); return true;
    case GL_LIST_BASE: out.set(Kind::Int, {double(static_cast<int32_t>(e.listBaseValue()))}); return true;  // an int there too
    case GL_CURRENT_RASTER_POSITION: {
      const auto& r = st.current.rasterPos;
      out.set(Kind::Float, {r[0], r[1], r[2], r[3]});
      return true;
    }
    case GL_CURRENT_RASTER_POSITION_VALID: out.set(Kind::Bool, {st.current.rasterPosValid ? 1.0 : 0.0}); return true;
    case GL_CURRENT_RASTER_DISTANCE: out.set(Kind::Float, {st.current.rasterDistance}); return true;
    case GL_CURRENT_RASTER_COLOR: {
      const auto& c = st.current.rasterColor;
      out.set(Kind::Normalized, {c[0], c[1], c[2], c[3]});
      return true;
    }
    case GL_CURRENT_RASTER_TEXTURE_COORDS: {
      const auto& t = st.current.rasterTexCoord;
      out.set(Kind::Float, {t[0], t[1], t[2], t[3]});
      return true;
    }
    case GL_CURRENT_RASTER_INDEX: out.set(Kind::Float, {1.0}); return true;
    case GL_FOG_MODE: out.set(Kind::Enum, {double(st.fog.mode)}); return true;
    case GL_FOG_DENSITY: out.set(Kind::Float, {st.fog.density}); return true;
    case GL_FOG_START: out.set(Kind::Float, {st.fog.start}); return true;
    case GL_FOG_END: out.set(Kind::Float, {st.fog.end}); return true;
    case GL_FOG_INDEX: out.set(Kind::Float, {st.fog.index}); return true;
    case GL_FOG_COLOR: {
      const auto& c = st.fog.color;
      out.set(Kind::Normalized, {c[0], c[1], c[2], c[3]});
      return true;
    }
    case 0x8450: out.set(Kind::Enum, {double(st.fog.coordSource)}); return true;   // GL_FOG_COORD_SRC
    case 0x855A: out.set(Kind::Enum, {double(st.fog.distanceMode)}); return true;  // GL_FOG_DISTANCE_MODE_NV
    case GL_CURRENT_INDEX: out.set(Kind::Float, {st.current.index}); return true;
    case GL_INDEX_CLEAR_VALUE: out.set(Kind::Int, {double(static_cast<int32_t>(st.color.clearIndex))}); return true;
    case GL_INDEX_WRITEMASK: out.set(Kind::Int, {double(static_cast<int32_t>(st.color.indexMask))}); return true;
    case GL_INDEX_BITS: out.set(Kind::Int, {0}); return true;
    case GL_LOGIC_OP_MODE: out.set(Kind::Enum, {double(st.color.logicOp)}); return true;
    case GL_ATTRIB_STACK_DEPTH: out.set(Kind::Int, {double(e.attribStackDepth())}); return true;
    case GL_CLIENT_ATTRIB_STACK_DEPTH: out.set(Kind::Int, {double(e.clientAttribStackDepth())}); return true;
    case GL_MAX_EVAL_ORDER: out.set(Kind::Int, {double(eval::kMaxOrder)}); return true;
    case GL_MAP1_GRID_DOMAIN: out.set(Kind::Float, {e.evalState().grid.u11, e.evalState().grid.u12}); return true;
    case GL_MAP1_GRID_SEGMENTS: out.set(Kind::Int, {double(e.evalState().grid.un1)}); return true;
    case GL_MAP2_GRID_DOMAIN: {
      const eval::Grid& g = e.evalState().grid;
      out.set(Kind::Float, {g.u21, g.u22, g.v21, g.v22});
      return true;
    }
    case GL_MAP2_GRID_SEGMENTS:
      out.set(Kind::Int, {double(e.evalState().grid.un2), double(e.evalState().grid.vn2)});
      return true;
    // selection and feedback
    case GL_RENDER_MODE: out.set(Kind::Enum, {double(e.selectFeedback().renderMode)}); return true;
    case GL_NAME_STACK_DEPTH: out.set(Kind::Int, {double(e.selectFeedback().nameDepth)}); return true;
    case GL_SELECTION_BUFFER_SIZE: out.set(Kind::Int, {double(static_cast<int32_t>(e.selectFeedback().selectSize))}); return true;
    case GL_FEEDBACK_BUFFER_SIZE: out.set(Kind::Int, {double(static_cast<int32_t>(e.selectFeedback().feedbackSize))}); return true;
    case GL_FEEDBACK_BUFFER_TYPE: out.set(Kind::Enum, {double(e.selectFeedback().feedbackType)}); return true;
    // accumulation and buffers (engine_accum.cpp)
    case GL_DRAW_BUFFER: out.set(Kind::Enum, {double(fb.drawBuffer)}); return true;
    case GL_READ_BUFFER: out.set(Kind::Enum, {double(fb.readBuffer)}); return true;
    case GL_ACCUM_RED_BITS: case GL_ACCUM_GREEN_BITS: case GL_ACCUM_BLUE_BITS: case GL_ACCUM_ALPHA_BITS:
      out.set(Kind::Int, {double(fb.accum.bits)});
      return true;
    case GL_ACCUM_CLEAR_VALUE: {
      const auto& c = e.accumClearValue();
      out.set(Kind::Normalized, {c[0], c[1], c[2], c[3]});
      return true;
    }
    // end accumulation and buffers
    default: return queryState(st, fb, pname, out);
  }
}

}  // namespace

void Engine::getBooleanv(GLenum pname, GLboolean* out) {
  if (rejectInsideBeginEnd() || !out) return;
  Values v;
  if (!queryAll(*this, st_, fb_, pname, v)) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  for (int i = 0; i < v.count; ++i) out[i] = v.v[i] != 0.0 ? GL_TRUE : GL_FALSE;
}

void Engine::getIntegerv(GLenum pname, GLint* out) {
  if (rejectInsideBeginEnd() || !out) return;
  Values v;
  if (!queryAll(*this, st_, fb_, pname, v)) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  for (int i = 0; i < v.count; ++i) {
    switch (v.kind) {
      case Kind::Normalized:
      case Kind::Matrix: out[i] = normalizedToInt(v.v[i]); break;
      case Kind::Bool: out[i] = v.v[i] != 0.0 ? 1 : 0; break;
      case Kind::Float: out[i] = roundToInt(v.v[i]); break;
      case Kind::UInt: out[i] = static_cast<GLint>(std::min(v.v[i], 2147483647.0)); break;
      default: out[i] = static_cast<GLint>(v.v[i]); break;
    }
  }
}

void Engine::getFloatv(GLenum pname, GLfloat* out) {
  if (rejectInsideBeginEnd() || !out) return;
  Values v;
  if (!queryAll(*this, st_, fb_, pname, v)) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  for (int i = 0; i < v.count; ++i) out[i] = static_cast<GLfloat>(v.v[i]);
}

void Engine::getDoublev(GLenum pname, GLdouble* out) {
  if (rejectInsideBeginEnd() || !out) return;
  Values v;
  if (!queryAll(*this, st_, fb_, pname, v)) {
    recordError(GL_INVALID_ENUM);
    return;
  }
  for (int i = 0; i < v.count; ++i) out[i] = v.v[i];
}

const GLubyte* Engine::getString(GLenum name) {
  if (rejectInsideBeginEnd()) return nullptr;
  static const char* kVendor = "fixedgl";
  static const char* kRenderer = "fixedgl (software GL 1.x fixed function)";
  // GL 1.1 is the API surface; the parts not rendered yet are named so the string tells the truth.
  static const char* kVersion = "1.1 fixedgl 0.3 (not yet: GL_COMBINE, 3D textures; glCopyPixels and stencil glDrawPixels unfinished)";
  static const char* kExtensions = "GL_EXT_rescale_normal GL_EXT_separate_specular_color";
  switch (name) {
    case GL_VENDOR: return reinterpret_cast<const GLubyte*>(kVendor);
    case GL_RENDERER: return reinterpret_cast<const GLubyte*>(kRenderer);
    case GL_VERSION: return reinterpret_cast<const GLubyte*>(kVersion);
    case GL_EXTENSIONS: return reinterpret_cast<const GLubyte*>(kExtensions);
    default: recordError(GL_INVALID_ENUM); return nullptr;
  }
}

}  // namespace fgl
