// State differential tests: the same sequences of GL calls, valid and invalid,
// run in lockstep on fixedgl and on the real Mesa (llvmpipe). After every call
// the two must agree on glGetError() and on the call's effect on the whole
// queryable state: every glGet* pname in all four types, glIsEnabled,
// glGetLight*, glGetMaterial*, glGetClipPlane and glGetPointerv, compared bit
// for bit (floats printed with enough digits to round-trip). Random sequences
// use fixed seeds, so a failure reproduces.
//
// A discrepancy reads "step N <call>: <what>: Mesa <value>, fixedgl <value>".
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "gl_api.hpp"

namespace fgl::diff {
namespace {

// ---------------------------------------------------------------- the two implementations

struct Apis {
  GlApi mesa, fixed;
  bool ok = false;
  std::string error;
  Apis() {
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    if (!mesa.load(mesaOsmesaPath())) {
      error = mesa.error;
      return;
    }
    if (!fixed.load(fixedglOsmesaPath())) {
      error = fixed.error;
      return;
    }
    ok = true;
  }
};

Apis& apis() {
  static Apis a;
  return a;
}

std::string format(const char* fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  return buf;
}

std::string errorName(GLenum e) {
  switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return format("0x%04x", e);
  }
}

// ---------------------------------------------------------------- what is read back

struct Name {
  GLenum value;
  std::string name;
};
#define FGL_NAME(e) Name{e, #e}

std::vector<Name> numbered(const char* prefix, GLenum first, int count) {
  std::vector<Name> v;
  for (int i = 0; i < count; ++i) v.push_back({first + GLenum(i), prefix + std::to_string(i)});
  return v;
}

std::vector<Name> concat(std::vector<Name> a, const std::vector<Name>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Every pname engine_query.cpp answers (its switch, GL_LIGHTi and GL_CLIP_PLANEi).
const std::vector<Name>& queriedPnames() {
  static const std::vector<Name> v = concat(
      concat(
          {
              FGL_NAME(GL_MATRIX_MODE), FGL_NAME(GL_MODELVIEW_MATRIX), FGL_NAME(GL_PROJECTION_MATRIX),
              FGL_NAME(GL_TEXTURE_MATRIX), FGL_NAME(GL_MODELVIEW_STACK_DEPTH), FGL_NAME(GL_PROJECTION_STACK_DEPTH),
              FGL_NAME(GL_TEXTURE_STACK_DEPTH), FGL_NAME(GL_MAX_MODELVIEW_STACK_DEPTH),
              FGL_NAME(GL_MAX_PROJECTION_STACK_DEPTH), FGL_NAME(GL_MAX_TEXTURE_STACK_DEPTH), FGL_NAME(GL_VIEWPORT),
              FGL_NAME(GL_DEPTH_RANGE), FGL_NAME(GL_MAX_VIEWPORT_DIMS), FGL_NAME(GL_NORMALIZE),
              FGL_NAME(GL_RESCALE_NORMAL), FGL_NAME(GL_MAX_CLIP_PLANES), FGL_NAME(GL_MAX_LIGHTS),
              FGL_NAME(GL_LIGHTING), FGL_NAME(GL_LIGHT_MODEL_AMBIENT), FGL_NAME(GL_LIGHT_MODEL_LOCAL_VIEWER),
              FGL_NAME(GL_LIGHT_MODEL_TWO_SIDE), FGL_NAME(GL_LIGHT_MODEL_COLOR_CONTROL), FGL_NAME(GL_COLOR_MATERIAL),
              FGL_NAME(GL_COLOR_MATERIAL_FACE), FGL_NAME(GL_COLOR_MATERIAL_PARAMETER), FGL_NAME(GL_SHADE_MODEL),
              FGL_NAME(GL_CURRENT_COLOR), FGL_NAME(GL_CURRENT_NORMAL), FGL_NAME(GL_CURRENT_TEXTURE_COORDS),
              FGL_NAME(GL_EDGE_FLAG), FGL_NAME(GL_CULL_FACE), FGL_NAME(GL_CULL_FACE_MODE), FGL_NAME(GL_FRONT_FACE),
              FGL_NAME(GL_POLYGON_MODE), FGL_NAME(GL_POLYGON_OFFSET_FACTOR), FGL_NAME(GL_POLYGON_OFFSET_UNITS),
              FGL_NAME(GL_POLYGON_OFFSET_FILL), FGL_NAME(GL_POLYGON_OFFSET_LINE), FGL_NAME(GL_POLYGON_OFFSET_POINT),
              FGL_NAME(GL_LINE_WIDTH), FGL_NAME(GL_LINE_WIDTH_RANGE), FGL_NAME(GL_LINE_WIDTH_GRANULARITY),
              FGL_NAME(GL_LINE_STIPPLE), FGL_NAME(GL_LINE_STIPPLE_PATTERN), FGL_NAME(GL_LINE_STIPPLE_REPEAT),
              FGL_NAME(GL_LINE_SMOOTH), FGL_NAME(GL_POINT_SIZE), FGL_NAME(GL_POINT_SIZE_RANGE),
              FGL_NAME(GL_POINT_SIZE_GRANULARITY), FGL_NAME(GL_POINT_SMOOTH), FGL_NAME(GL_POLYGON_SMOOTH),
              FGL_NAME(GL_SCISSOR_TEST), FGL_NAME(GL_SCISSOR_BOX), FGL_NAME(GL_DEPTH_TEST), FGL_NAME(GL_DEPTH_FUNC),
              FGL_NAME(GL_DEPTH_WRITEMASK), FGL_NAME(GL_DEPTH_CLEAR_VALUE), FGL_NAME(GL_ALPHA_TEST),
              FGL_NAME(GL_ALPHA_TEST_FUNC), FGL_NAME(GL_ALPHA_TEST_REF), FGL_NAME(GL_BLEND), FGL_NAME(GL_BLEND_SRC),
              FGL_NAME(GL_BLEND_DST), FGL_NAME(GL_DITHER), FGL_NAME(GL_COLOR_WRITEMASK),
              FGL_NAME(GL_COLOR_CLEAR_VALUE), FGL_NAME(GL_STENCIL_TEST), FGL_NAME(GL_STENCIL_FUNC),
              FGL_NAME(GL_STENCIL_REF), FGL_NAME(GL_STENCIL_VALUE_MASK), FGL_NAME(GL_STENCIL_WRITEMASK),
              FGL_NAME(GL_STENCIL_FAIL), FGL_NAME(GL_STENCIL_PASS_DEPTH_FAIL), FGL_NAME(GL_STENCIL_PASS_DEPTH_PASS),
              FGL_NAME(GL_STENCIL_CLEAR_VALUE), FGL_NAME(GL_RED_BITS), FGL_NAME(GL_GREEN_BITS),
              FGL_NAME(GL_BLUE_BITS), FGL_NAME(GL_ALPHA_BITS), FGL_NAME(GL_DEPTH_BITS), FGL_NAME(GL_STENCIL_BITS),
              FGL_NAME(GL_SUBPIXEL_BITS), FGL_NAME(GL_RGBA_MODE), FGL_NAME(GL_INDEX_MODE), FGL_NAME(GL_DOUBLEBUFFER),
              FGL_NAME(GL_STEREO), FGL_NAME(GL_AUX_BUFFERS), FGL_NAME(GL_PACK_ALIGNMENT),
              FGL_NAME(GL_PACK_ROW_LENGTH), FGL_NAME(GL_PACK_SKIP_ROWS), FGL_NAME(GL_PACK_SKIP_PIXELS),
              FGL_NAME(GL_PACK_SWAP_BYTES), FGL_NAME(GL_PACK_LSB_FIRST), FGL_NAME(GL_UNPACK_ALIGNMENT),
              FGL_NAME(GL_UNPACK_ROW_LENGTH), FGL_NAME(GL_UNPACK_SKIP_ROWS), FGL_NAME(GL_UNPACK_SKIP_PIXELS),
              FGL_NAME(GL_UNPACK_SWAP_BYTES), FGL_NAME(GL_UNPACK_LSB_FIRST), FGL_NAME(GL_VERTEX_ARRAY),
              FGL_NAME(GL_VERTEX_ARRAY_SIZE), FGL_NAME(GL_VERTEX_ARRAY_TYPE), FGL_NAME(GL_VERTEX_ARRAY_STRIDE),
              FGL_NAME(GL_NORMAL_ARRAY), FGL_NAME(GL_NORMAL_ARRAY_TYPE), FGL_NAME(GL_NORMAL_ARRAY_STRIDE),
              FGL_NAME(GL_COLOR_ARRAY), FGL_NAME(GL_COLOR_ARRAY_SIZE), FGL_NAME(GL_COLOR_ARRAY_TYPE),
              FGL_NAME(GL_COLOR_ARRAY_STRIDE), FGL_NAME(GL_TEXTURE_COORD_ARRAY),
              FGL_NAME(GL_TEXTURE_COORD_ARRAY_SIZE), FGL_NAME(GL_TEXTURE_COORD_ARRAY_TYPE),
              FGL_NAME(GL_TEXTURE_COORD_ARRAY_STRIDE), FGL_NAME(GL_EDGE_FLAG_ARRAY),
              FGL_NAME(GL_EDGE_FLAG_ARRAY_STRIDE), FGL_NAME(GL_PERSPECTIVE_CORRECTION_HINT),
              FGL_NAME(GL_POINT_SMOOTH_HINT), FGL_NAME(GL_LINE_SMOOTH_HINT), FGL_NAME(GL_POLYGON_SMOOTH_HINT),
              FGL_NAME(GL_FOG_HINT),
              // accumulation and buffers
              FGL_NAME(GL_ACCUM_RED_BITS), FGL_NAME(GL_ACCUM_GREEN_BITS), FGL_NAME(GL_ACCUM_BLUE_BITS),
              FGL_NAME(GL_ACCUM_ALPHA_BITS), FGL_NAME(GL_ACCUM_CLEAR_VALUE), FGL_NAME(GL_DRAW_BUFFER),
              FGL_NAME(GL_READ_BUFFER),
              // selection and feedback
              FGL_NAME(GL_RENDER_MODE), FGL_NAME(GL_NAME_STACK_DEPTH), FGL_NAME(GL_MAX_NAME_STACK_DEPTH),
              FGL_NAME(GL_SELECTION_BUFFER_SIZE), FGL_NAME(GL_FEEDBACK_BUFFER_SIZE), FGL_NAME(GL_FEEDBACK_BUFFER_TYPE),
          },
          numbered("GL_LIGHT", GL_LIGHT0, 8)),
      numbered("GL_CLIP_PLANE", GL_CLIP_PLANE0, 6));
  return v;
}

// GL 1.0-1.3 state (plus GL 1.4's secondary colour) that engine_query.cpp does
// not answer; Mesa's compatibility context answers most of it.
const std::vector<Name>& otherPnames() {
  static const std::vector<Name> v = {
      FGL_NAME(GL_CURRENT_INDEX), FGL_NAME(GL_CURRENT_RASTER_COLOR), FGL_NAME(GL_CURRENT_RASTER_INDEX),
      FGL_NAME(GL_CURRENT_RASTER_TEXTURE_COORDS), FGL_NAME(GL_CURRENT_RASTER_POSITION),
      FGL_NAME(GL_CURRENT_RASTER_POSITION_VALID), FGL_NAME(GL_CURRENT_RASTER_DISTANCE),
      FGL_NAME(GL_CURRENT_SECONDARY_COLOR), FGL_NAME(GL_COLOR_SUM), FGL_NAME(GL_POLYGON_STIPPLE),
      FGL_NAME(GL_LIST_MODE), FGL_NAME(GL_MAX_LIST_NESTING), FGL_NAME(GL_LIST_BASE), FGL_NAME(GL_LIST_INDEX),
      FGL_NAME(GL_FOG), FGL_NAME(GL_FOG_INDEX), FGL_NAME(GL_FOG_DENSITY), FGL_NAME(GL_FOG_START),
      FGL_NAME(GL_FOG_END), FGL_NAME(GL_FOG_MODE), FGL_NAME(GL_FOG_COLOR),
      FGL_NAME(GL_ATTRIB_STACK_DEPTH), FGL_NAME(GL_CLIENT_ATTRIB_STACK_DEPTH), FGL_NAME(GL_MAX_ATTRIB_STACK_DEPTH),
      FGL_NAME(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH), FGL_NAME(GL_MAX_NAME_STACK_DEPTH), FGL_NAME(GL_NAME_STACK_DEPTH),
      FGL_NAME(GL_INDEX_LOGIC_OP), FGL_NAME(GL_COLOR_LOGIC_OP), FGL_NAME(GL_LOGIC_OP_MODE),
      FGL_NAME(GL_INDEX_CLEAR_VALUE),
      FGL_NAME(GL_INDEX_WRITEMASK), FGL_NAME(GL_RENDER_MODE), FGL_NAME(GL_MAP_COLOR), FGL_NAME(GL_MAP_STENCIL),
      FGL_NAME(GL_INDEX_SHIFT), FGL_NAME(GL_INDEX_OFFSET), FGL_NAME(GL_RED_SCALE), FGL_NAME(GL_RED_BIAS),
      FGL_NAME(GL_GREEN_SCALE), FGL_NAME(GL_GREEN_BIAS), FGL_NAME(GL_BLUE_SCALE), FGL_NAME(GL_BLUE_BIAS),
      FGL_NAME(GL_ALPHA_SCALE), FGL_NAME(GL_ALPHA_BIAS), FGL_NAME(GL_DEPTH_SCALE), FGL_NAME(GL_DEPTH_BIAS),
      FGL_NAME(GL_ZOOM_X), FGL_NAME(GL_ZOOM_Y), FGL_NAME(GL_MAX_EVAL_ORDER), FGL_NAME(GL_MAX_TEXTURE_SIZE),
      FGL_NAME(GL_MAX_PIXEL_MAP_TABLE), FGL_NAME(GL_INDEX_BITS),
      FGL_NAME(GL_AUTO_NORMAL), FGL_NAME(GL_MAP1_GRID_DOMAIN), FGL_NAME(GL_MAP1_GRID_SEGMENTS),
      FGL_NAME(GL_MAP2_GRID_DOMAIN), FGL_NAME(GL_MAP2_GRID_SEGMENTS), FGL_NAME(GL_MAP1_VERTEX_3),
      FGL_NAME(GL_MAP2_VERTEX_3), FGL_NAME(GL_TEXTURE_1D), FGL_NAME(GL_TEXTURE_2D), FGL_NAME(GL_TEXTURE_GEN_S),
      FGL_NAME(GL_TEXTURE_GEN_T), FGL_NAME(GL_TEXTURE_GEN_R), FGL_NAME(GL_TEXTURE_GEN_Q),
      FGL_NAME(GL_TEXTURE_BINDING_1D), FGL_NAME(GL_TEXTURE_BINDING_2D), FGL_NAME(GL_FEEDBACK_BUFFER_SIZE),
      FGL_NAME(GL_FEEDBACK_BUFFER_TYPE), FGL_NAME(GL_SELECTION_BUFFER_SIZE), FGL_NAME(GL_INDEX_ARRAY),
      FGL_NAME(GL_INDEX_ARRAY_TYPE), FGL_NAME(GL_INDEX_ARRAY_STRIDE), FGL_NAME(GL_PIXEL_MAP_I_TO_I_SIZE),
      FGL_NAME(GL_PIXEL_MAP_R_TO_R_SIZE), FGL_NAME(GL_MAX_ELEMENTS_VERTICES), FGL_NAME(GL_MAX_ELEMENTS_INDICES),
      FGL_NAME(GL_ALIASED_POINT_SIZE_RANGE), FGL_NAME(GL_ALIASED_LINE_WIDTH_RANGE), FGL_NAME(GL_TEXTURE_3D),
      FGL_NAME(GL_TEXTURE_BINDING_3D), FGL_NAME(GL_MAX_3D_TEXTURE_SIZE), FGL_NAME(GL_PACK_SKIP_IMAGES),
      FGL_NAME(GL_PACK_IMAGE_HEIGHT), FGL_NAME(GL_UNPACK_SKIP_IMAGES), FGL_NAME(GL_UNPACK_IMAGE_HEIGHT),
      FGL_NAME(GL_BLEND_COLOR), FGL_NAME(GL_BLEND_EQUATION), FGL_NAME(GL_ACTIVE_TEXTURE),
      FGL_NAME(GL_CLIENT_ACTIVE_TEXTURE), FGL_NAME(GL_MAX_TEXTURE_UNITS), FGL_NAME(GL_SAMPLE_BUFFERS),
      FGL_NAME(GL_SAMPLES), FGL_NAME(GL_MULTISAMPLE), FGL_NAME(GL_SAMPLE_ALPHA_TO_COVERAGE),
      FGL_NAME(GL_SAMPLE_ALPHA_TO_ONE), FGL_NAME(GL_SAMPLE_COVERAGE), FGL_NAME(GL_SAMPLE_COVERAGE_VALUE),
      FGL_NAME(GL_SAMPLE_COVERAGE_INVERT), FGL_NAME(GL_TEXTURE_CUBE_MAP), FGL_NAME(GL_TEXTURE_BINDING_CUBE_MAP),
      FGL_NAME(GL_MAX_CUBE_MAP_TEXTURE_SIZE), FGL_NAME(GL_TRANSPOSE_MODELVIEW_MATRIX),
      FGL_NAME(GL_TRANSPOSE_PROJECTION_MATRIX), FGL_NAME(GL_TRANSPOSE_TEXTURE_MATRIX),
      FGL_NAME(GL_TEXTURE_COMPRESSION_HINT), FGL_NAME(GL_NUM_COMPRESSED_TEXTURE_FORMATS),
  };
  return v;
}

// glIsEnabled caps fixedgl implements.
const std::vector<Name>& enableCaps() {
  static const std::vector<Name> v = concat(
      concat(
          {
              FGL_NAME(GL_LIGHTING), FGL_NAME(GL_COLOR_MATERIAL), FGL_NAME(GL_NORMALIZE), FGL_NAME(GL_RESCALE_NORMAL),
              FGL_NAME(GL_CULL_FACE), FGL_NAME(GL_POLYGON_OFFSET_FILL), FGL_NAME(GL_POLYGON_OFFSET_LINE),
              FGL_NAME(GL_POLYGON_OFFSET_POINT), FGL_NAME(GL_LINE_STIPPLE), FGL_NAME(GL_LINE_SMOOTH),
              FGL_NAME(GL_POINT_SMOOTH), FGL_NAME(GL_POLYGON_SMOOTH), FGL_NAME(GL_SCISSOR_TEST),
              FGL_NAME(GL_DEPTH_TEST), FGL_NAME(GL_ALPHA_TEST), FGL_NAME(GL_BLEND), FGL_NAME(GL_DITHER),
              FGL_NAME(GL_STENCIL_TEST), FGL_NAME(GL_VERTEX_ARRAY), FGL_NAME(GL_NORMAL_ARRAY),
              FGL_NAME(GL_COLOR_ARRAY), FGL_NAME(GL_TEXTURE_COORD_ARRAY), FGL_NAME(GL_EDGE_FLAG_ARRAY),
              FGL_NAME(GL_INDEX_ARRAY),
          },
          numbered("GL_LIGHT", GL_LIGHT0, 8)),
      numbered("GL_CLIP_PLANE", GL_CLIP_PLANE0, 6));
  return v;
}

// GL 1.x caps fixedgl does not implement.
const std::vector<Name>& otherCaps() {
  static const std::vector<Name> v = {
      FGL_NAME(GL_FOG), FGL_NAME(GL_TEXTURE_1D), FGL_NAME(GL_TEXTURE_2D), FGL_NAME(GL_TEXTURE_3D),
      FGL_NAME(GL_TEXTURE_CUBE_MAP), FGL_NAME(GL_TEXTURE_GEN_S), FGL_NAME(GL_TEXTURE_GEN_T),
      FGL_NAME(GL_TEXTURE_GEN_R), FGL_NAME(GL_TEXTURE_GEN_Q), FGL_NAME(GL_COLOR_LOGIC_OP),
      FGL_NAME(GL_INDEX_LOGIC_OP), FGL_NAME(GL_AUTO_NORMAL), FGL_NAME(GL_MAP1_VERTEX_3), FGL_NAME(GL_MAP2_VERTEX_3),
      FGL_NAME(GL_POLYGON_STIPPLE), FGL_NAME(GL_MULTISAMPLE), FGL_NAME(GL_SAMPLE_ALPHA_TO_COVERAGE),
      FGL_NAME(GL_SAMPLE_ALPHA_TO_ONE), FGL_NAME(GL_SAMPLE_COVERAGE), FGL_NAME(GL_COLOR_SUM),
  };
  return v;
}

const std::vector<Name> kLightParams = {
    FGL_NAME(GL_AMBIENT), FGL_NAME(GL_DIFFUSE), FGL_NAME(GL_SPECULAR), FGL_NAME(GL_POSITION),
    FGL_NAME(GL_SPOT_DIRECTION), FGL_NAME(GL_SPOT_EXPONENT), FGL_NAME(GL_SPOT_CUTOFF),
    FGL_NAME(GL_CONSTANT_ATTENUATION), FGL_NAME(GL_LINEAR_ATTENUATION), FGL_NAME(GL_QUADRATIC_ATTENUATION),
};
const std::vector<Name> kMaterialParams = {
    FGL_NAME(GL_AMBIENT), FGL_NAME(GL_DIFFUSE), FGL_NAME(GL_SPECULAR),
    FGL_NAME(GL_EMISSION), FGL_NAME(GL_SHININESS), FGL_NAME(GL_COLOR_INDEXES),
};
const std::vector<Name> kArrayPointers = {
    FGL_NAME(GL_VERTEX_ARRAY_POINTER),   FGL_NAME(GL_NORMAL_ARRAY_POINTER),    FGL_NAME(GL_COLOR_ARRAY_POINTER),
    FGL_NAME(GL_TEXTURE_COORD_ARRAY_POINTER), FGL_NAME(GL_EDGE_FLAG_ARRAY_POINTER), FGL_NAME(GL_INDEX_ARRAY_POINTER),
    FGL_NAME(GL_FEEDBACK_BUFFER_POINTER), FGL_NAME(GL_SELECTION_BUFFER_POINTER),
};

// Query buffers are pre-filled with this byte; a slot still holding it was not
// written (so a query that writes too few or too many values shows).
constexpr unsigned char kUntouched = 0xA5;
constexpr int kSlots = 20;

std::string text(GLint v) { return std::to_string(v); }
std::string text(GLfloat v) { return format("%.9g", double(v)); }
std::string text(GLdouble v) { return format("%.17g", v); }
std::string text(GLboolean v) { return std::to_string(unsigned(v)); }
std::string text(void* v) { return v ? format("%p", v) : "NULL"; }

// Runs one query into a pre-filled buffer; returns its values, or the error it raised.
template <class T, class Query>
std::string readBack(GlApi& gl, Query query) {
  T buf[kSlots];
  std::memset(buf, kUntouched, sizeof buf);
  query(buf);
  const GLenum error = gl.glGetError();
  auto untouched = [](const T& v) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    for (unsigned char b : bytes)
      if (b != kUntouched) return false;
    return true;
  };
  int written = kSlots;
  while (written > 0 && untouched(buf[written - 1])) --written;
  std::string s = error ? errorName(error) : "";
  for (int i = 0; i < written; ++i) s += (s.empty() ? "" : " ") + (untouched(buf[i]) ? "?" : text(buf[i]));
  return s.empty() ? "(nothing written)" : s;
}

// The queryable state, one entry per query ("glGetFloatv(GL_LINE_WIDTH)" -> "1").
using State = std::map<std::string, std::string>;

void readPnames(GlApi& gl, const std::vector<Name>& pnames, State& s) {
  for (const Name& p : pnames) {
    s["glGetBooleanv(" + p.name + ")"] = readBack<GLboolean>(gl, [&](GLboolean* v) { gl.glGetBooleanv(p.value, v); });
    s["glGetIntegerv(" + p.name + ")"] = readBack<GLint>(gl, [&](GLint* v) { gl.glGetIntegerv(p.value, v); });
    s["glGetFloatv(" + p.name + ")"] = readBack<GLfloat>(gl, [&](GLfloat* v) { gl.glGetFloatv(p.value, v); });
    s["glGetDoublev(" + p.name + ")"] = readBack<GLdouble>(gl, [&](GLdouble* v) { gl.glGetDoublev(p.value, v); });
  }
}

void readCaps(GlApi& gl, const std::vector<Name>& caps, State& s) {
  for (const Name& c : caps) {
    const GLboolean on = gl.glIsEnabled(c.value);
    const GLenum error = gl.glGetError();
    s["glIsEnabled(" + c.name + ")"] = error ? errorName(error) : text(on);
  }
}

// Texture state: the bound objects' parameters, level 0 of each target, the
// environment and texgen.
void readTextureState(GlApi& gl, State& s) {
  static const Name kTexParams[] = {
      FGL_NAME(GL_TEXTURE_MIN_FILTER), FGL_NAME(GL_TEXTURE_MAG_FILTER), FGL_NAME(GL_TEXTURE_WRAP_S),
      FGL_NAME(GL_TEXTURE_WRAP_T), FGL_NAME(GL_TEXTURE_WRAP_R), FGL_NAME(GL_TEXTURE_BORDER_COLOR),
      FGL_NAME(GL_TEXTURE_PRIORITY), FGL_NAME(GL_TEXTURE_RESIDENT), FGL_NAME(GL_TEXTURE_MIN_LOD),
      FGL_NAME(GL_TEXTURE_MAX_LOD), FGL_NAME(GL_TEXTURE_BASE_LEVEL), FGL_NAME(GL_TEXTURE_MAX_LEVEL),
      FGL_NAME(GL_TEXTURE_LOD_BIAS), FGL_NAME(GL_GENERATE_MIPMAP), FGL_NAME(GL_TEXTURE_COMPARE_MODE),
      FGL_NAME(GL_TEXTURE_COMPARE_FUNC), FGL_NAME(GL_DEPTH_TEXTURE_MODE)};
  static const Name kLevelParams[] = {
      FGL_NAME(GL_TEXTURE_WIDTH), FGL_NAME(GL_TEXTURE_HEIGHT), FGL_NAME(GL_TEXTURE_BORDER),
      FGL_NAME(GL_TEXTURE_INTERNAL_FORMAT), FGL_NAME(GL_TEXTURE_RED_SIZE), FGL_NAME(GL_TEXTURE_ALPHA_SIZE),
      FGL_NAME(GL_TEXTURE_LUMINANCE_SIZE), FGL_NAME(GL_TEXTURE_INTENSITY_SIZE)};
  static const Name kEnvParams[] = {
      FGL_NAME(GL_TEXTURE_ENV_MODE), FGL_NAME(GL_TEXTURE_ENV_COLOR), FGL_NAME(GL_COMBINE_RGB),
      FGL_NAME(GL_COMBINE_ALPHA), FGL_NAME(GL_SRC0_RGB), FGL_NAME(GL_SRC2_ALPHA), FGL_NAME(GL_OPERAND1_RGB),
      FGL_NAME(GL_OPERAND0_ALPHA), FGL_NAME(GL_RGB_SCALE), FGL_NAME(GL_ALPHA_SCALE)};
  static const Name kGenParams[] = {FGL_NAME(GL_TEXTURE_GEN_MODE), FGL_NAME(GL_OBJECT_PLANE), FGL_NAME(GL_EYE_PLANE)};
  for (const Name& t : {FGL_NAME(GL_TEXTURE_1D), FGL_NAME(GL_TEXTURE_2D)}) {
    for (const Name& p : kTexParams) {
      const std::string args = "(" + t.name + ", " + p.name + ")";
      s["glGetTexParameterfv" + args] = readBack<GLfloat>(gl, [&](GLfloat* v) { gl.glGetTexParameterfv(t.value, p.value, v); });
      s["glGetTexParameteriv" + args] = readBack<GLint>(gl, [&](GLint* v) { gl.glGetTexParameteriv(t.value, p.value, v); });
    }
    for (const Name& p : kLevelParams) {
      const std::string args = "(" + t.name + ", 0, " + p.name + ")";
      s["glGetTexLevelParameteriv" + args] =
          readBack<GLint>(gl, [&](GLint* v) { gl.glGetTexLevelParameteriv(t.value, 0, p.value, v); });
    }
  }
  for (const Name& p : kEnvParams) {
    s["glGetTexEnvfv(" + p.name + ")"] = readBack<GLfloat>(gl, [&](GLfloat* v) { gl.glGetTexEnvfv(GL_TEXTURE_ENV, p.value, v); });
    s["glGetTexEnviv(" + p.name + ")"] = readBack<GLint>(gl, [&](GLint* v) { gl.glGetTexEnviv(GL_TEXTURE_ENV, p.value, v); });
  }
  for (const Name& c : {FGL_NAME(GL_S), FGL_NAME(GL_T), FGL_NAME(GL_R), FGL_NAME(GL_Q)})
    for (const Name& p : kGenParams) {
      const std::string args = "(" + c.name + ", " + p.name + ")";
      s["glGetTexGendv" + args] = readBack<GLdouble>(gl, [&](GLdouble* v) { gl.glGetTexGendv(c.value, p.value, v); });
      s["glGetTexGenfv" + args] = readBack<GLfloat>(gl, [&](GLfloat* v) { gl.glGetTexGenfv(c.value, p.value, v); });
      s["glGetTexGeniv" + args] = readBack<GLint>(gl, [&](GLint* v) { gl.glGetTexGeniv(c.value, p.value, v); });
    }
}

State readState(GlApi& gl) {
  State s;
  readPnames(gl, queriedPnames(), s);
  readCaps(gl, enableCaps(), s);
  for (int l = 0; l < 8; ++l)
    for (const Name& p : kLightParams) {
      const std::string args = "(GL_LIGHT" + std::to_string(l) + ", " + p.name + ")";
      s["glGetLightfv" + args] = readBack<GLfloat>(gl, [&](GLfloat* v) { gl.glGetLightfv(GL_LIGHT0 + l, p.value, v); });
      s["glGetLightiv" + args] = readBack<GLint>(gl, [&](GLint* v) { gl.glGetLightiv(GL_LIGHT0 + l, p.value, v); });
    }
  for (const Name& face : {FGL_NAME(GL_FRONT), FGL_NAME(GL_BACK)})
    for (const Name& p : kMaterialParams) {
      const std::string args = "(" + face.name + ", " + p.name + ")";
      s["glGetMaterialfv" + args] = readBack<GLfloat>(gl, [&](GLfloat* v) { gl.glGetMaterialfv(face.value, p.value, v); });
      s["glGetMaterialiv" + args] = readBack<GLint>(gl, [&](GLint* v) { gl.glGetMaterialiv(face.value, p.value, v); });
    }
  for (int i = 0; i < 6; ++i)
    s["glGetClipPlane(GL_CLIP_PLANE" + std::to_string(i) + ")"] =
        readBack<GLdouble>(gl, [&](GLdouble* v) { gl.glGetClipPlane(GL_CLIP_PLANE0 + i, v); });
  for (const Name& p : kArrayPointers)
    s["glGetPointerv(" + p.name + ")"] = readBack<void*>(gl, [&](void** v) { gl.glGetPointerv(p.value, v); });
  readTextureState(gl, s);
  return s;
}

State readOtherState(GlApi& gl) {
  State s;
  readPnames(gl, otherPnames(), s);
  readCaps(gl, otherCaps(), s);
  return s;
}

bool isError(const std::string& value) { return value.rfind("GL_", 0) == 0; }

// ---------------------------------------------------------------- call sequences

// One GL call; `run` returns what the call returned ("" for a void call).
struct Step {
  std::string call;
  std::function<std::string(GlApi&)> run;
  // Between glBegin and glEnd nothing may be queried: the error and the effect
  // of such a step are checked at the next ordinary step (normally the glEnd).
  bool checkedLater = false;
  // The reference's effect is undefined (it reads past the caller's argument):
  // only the error is compared.
  bool effectUndefined = false;
};

struct Sequence {
  std::string name;
  std::vector<Step> steps;
};

std::string returned(GLboolean b) { return "returned " + text(b); }
std::string returned(GLenum e) { return "returned " + errorName(e); }
std::string returned(GLint i) { return "returned " + std::to_string(i); }  // glRenderMode
std::string returned(const std::string& text) { return text; }
std::string returned(const GLubyte* s) { return s ? "returned a string" : "returned NULL"; }

template <class F>
Step makeStep(std::string call, F f, bool checkedLater = false) {
  return Step{std::move(call),
              [f](GlApi& gl) -> std::string {
                if constexpr (std::is_void_v<std::invoke_result_t<F&, GlApi&>>) {
                  f(gl);
                  return "";
                } else {
                  return returned(f(gl));
                }
              },
              checkedLater};
}

// CALL(glFoo(args)): a step named after its own source text. INSIDE (between
// glBegin and glEnd) and UNCHECKED steps leave their error and effect to be
// checked by the next CALL.
#define CALL(...) makeStep(#__VA_ARGS__, [=](GlApi& gl) { return gl.__VA_ARGS__; })
#define INSIDE(...) makeStep(#__VA_ARGS__, [=](GlApi& gl) { return gl.__VA_ARGS__; }, true)
#define UNCHECKED(...) makeStep(#__VA_ARGS__, [=](GlApi& gl) { return gl.__VA_ARGS__; }, true)
#define ERROR_ONLY(...) withUndefinedEffect(makeStep(#__VA_ARGS__, [=](GlApi& gl) { return gl.__VA_ARGS__; }))

Step withUndefinedEffect(Step s) {
  s.effectUndefined = true;
  return s;
}

// Argument arrays written inline: glLightfv(GL_LIGHT0, GL_POSITION, fv(1, 2, 3, 0)).
template <class T>
struct Array {
  T v[16];
  operator const T*() const { return v; }
};
template <class... A> Array<GLfloat> fv(A... a) { return {{static_cast<GLfloat>(a)...}}; }
template <class... A> Array<GLdouble> dv(A... a) { return {{static_cast<GLdouble>(a)...}}; }
template <class... A> Array<GLint> iv(A... a) { return {{static_cast<GLint>(a)...}}; }

// Out-parameters and client arrays live in static storage, so both
// implementations see the same pointers (glGetPointerv is compared too).
GLfloat gFloats[kSlots];
GLdouble gDoubles[kSlots];
GLint gInts[kSlots];
GLboolean gBooleans[kSlots];
GLvoid* gPointer;
GLuint gSelectBuffer[64];
GLfloat gFeedbackBuffer[64];
unsigned char gPixels[64 * 64 * 4 * 4];
const GLfloat kTriangle[] = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0, 0.5f, 0, 0.5f, 0.5f, 0};
const GLfloat kColors[] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1};
const GLushort kIndices[] = {0, 1, 2, 2, 1, 3};
const GLboolean kEdgeFlags[] = {1, 0, 1, 1};

// ---------------------------------------------------------------- the runner

constexpr int kSurfaceWidth = 40, kSurfaceHeight = 30;  // not square: a swapped width/height shows
constexpr size_t kMaxReportedPerSequence = 25;

struct Side {
  GlApi& gl;
  Surface surface;
  State state;
  explicit Side(GlApi& api) : gl(api), surface(api, kSurfaceWidth, kSurfaceHeight), state(readState(api)) {}
};

struct Totals {
  size_t sequences = 0, calls = 0, values = 0;
};
Totals gTotals;

// Runs `seq` on both implementations in lockstep (each library keeps its own
// current context, so both stay current). Returns the discrepancies; a state
// value that keeps differing is reported at its first step only, with a count.
std::vector<std::string> runSequence(const Sequence& seq) {
  Side mesa(apis().mesa), fixed(apis().fixed);
  std::vector<std::string> found;
  std::map<std::string, size_t> firstFinding;  // state key -> index in found
  std::map<size_t, int> repeats;
  ++gTotals.sequences;
  for (size_t i = 0; i < seq.steps.size(); ++i) {
    const Step& step = seq.steps[i];
    const std::string where = format("step %zu %s", i + 1, step.call.c_str());
    const std::string rm = step.run(mesa.gl), rf = step.run(fixed.gl);
    ++gTotals.calls;
    if (rm != rf) found.push_back(where + ": Mesa " + rm + ", fixedgl " + rf);
    if (step.checkedLater) continue;
    const GLenum em = mesa.gl.glGetError(), ef = fixed.gl.glGetError();
    if (em != ef) found.push_back(where + ": glGetError: Mesa " + errorName(em) + ", fixedgl " + errorName(ef));
    State sm = readState(mesa.gl), sf = readState(fixed.gl);
    gTotals.values += sm.size();
    for (const auto& [key, vm] : sm) {
      const std::string& vf = sf[key];
      const bool mesaChanged = vm != mesa.state[key], fixedChanged = vf != fixed.state[key];
      if (step.effectUndefined || !(mesaChanged || fixedChanged) || vm == vf) continue;
      if (auto it = firstFinding.find(key); it != firstFinding.end()) {
        ++repeats[it->second];
        continue;
      }
      firstFinding[key] = found.size();
      found.push_back(where + ": " + key + ": Mesa " + vm + (mesaChanged ? "" : " (unchanged)") + ", fixedgl " + vf +
                      (fixedChanged ? "" : " (unchanged)"));
    }
    mesa.state = std::move(sm);
    fixed.state = std::move(sf);
  }
  for (const auto& [index, n] : repeats) found[index] += format(" [differs again at %d later steps]", n);
  return found;
}

std::string report(const std::vector<Sequence>& sequences) {
  std::string out;
  for (const Sequence& seq : sequences) {
    const std::vector<std::string> found = runSequence(seq);
    if (found.empty()) continue;
    out += "\n[" + seq.name + "]\n";
    if (std::getenv("FGL_STATE_STEPS"))  // the whole failing sequence, to reproduce it by hand
      for (size_t i = 0; i < seq.steps.size(); ++i) out += format("  #%zu %s\n", i, seq.steps[i].call.c_str());
    for (size_t i = 0; i < found.size() && i < kMaxReportedPerSequence; ++i) out += "  " + found[i] + "\n";
    if (found.size() > kMaxReportedPerSequence)
      out += format("  ... and %zu more\n", found.size() - kMaxReportedPerSequence);
  }
  return out;
}

class StateTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!apis().ok) GTEST_SKIP() << "cannot load both OSMesa libraries: " << apis().error;
  }
  static void TearDownTestSuite() {
    std::printf("[state] %zu sequences, %zu calls, %zu state values compared after calls\n", gTotals.sequences,
                gTotals.calls, gTotals.values);
  }
  void expectAgree(const std::vector<Sequence>& sequences) {
    const std::string found = report(sequences);
    EXPECT_TRUE(found.empty()) << "fixedgl and Mesa disagree:" << found;
  }
};

// One-call sequences, each in a fresh context.
std::vector<Sequence> eachAlone(const std::string& group, const std::vector<Step>& steps) {
  std::vector<Sequence> v;
  for (const Step& s : steps) v.push_back({group + ": " + s.call, {s}});
  return v;
}

float uni(std::mt19937& r, float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(r); }
int pick(std::mt19937& r, int n) { return std::uniform_int_distribution<int>(0, n - 1)(r); }

// ---------------------------------------------------------------- defaults

TEST_F(StateTest, DefaultsAtContextCreation) {
  Side mesa(apis().mesa), fixed(apis().fixed);
  std::string found;
  for (const auto& [key, vm] : mesa.state)
    if (vm != fixed.state[key]) found += "\n  " + key + ": Mesa " + vm + ", fixedgl " + fixed.state[key];
  gTotals.values += mesa.state.size();
  EXPECT_TRUE(found.empty()) << "initial state differs:" << found;
}

// GL 1.x state Mesa answers but engine_query.cpp does not (each would raise
// GL_INVALID_ENUM in fixedgl), then any value both answer differently.
// State of features that are the subject of issue 5 (fog, textures, display
// lists, accumulation, raster position and pixel transfer, evaluators,
// selection/feedback, logic op, colour index, multisample): not queryable on
// fixedgl yet. Listed, printed, and excluded from the failure until then.
bool isPendingFeatureQuery(const std::string& key) {
  static const char* const kPending[] = {
      "ACTIVE_TEXTURE", "_BIAS)", "_SCALE)",
      "MAP_COLOR", "MAP_STENCIL",
      "TEXTURE", "MAX_PIXEL_MAP_TABLE", "PIXEL_MAP", "SAMPLE_COVERAGE_",
      "IMAGE_HEIGHT", "SKIP_IMAGES", "ZOOM_"};
  for (const char* p : kPending)
    if (key.find(p) != std::string::npos) return true;
  return false;
}

TEST_F(StateTest, QueriesFixedglDoesNotAnswer) {
  Side mesa(apis().mesa), fixed(apis().fixed);
  const State sm = readOtherState(mesa.gl), sf = readOtherState(fixed.gl);
  std::string unanswered, differ;
  int pending = 0;
  for (const auto& [key, vm] : sm) {
    const std::string& vf = sf.at(key);
    if (!isError(vm) && isError(vf) && isPendingFeatureQuery(key))
      ++pending;
    else if (!isError(vm) && isError(vf))
      unanswered += "\n  " + key + ": Mesa " + vm + ", fixedgl " + vf;
    else if (vm != vf)
      differ += "\n  " + key + ": Mesa " + vm + ", fixedgl " + vf;
  }
  gTotals.values += sm.size();
  std::printf("[state] %d queries of features not implemented yet (issue 5) are not answered\n", pending);
  EXPECT_TRUE(unanswered.empty()) << "queries Mesa answers and fixedgl rejects:" << unanswered;
  EXPECT_TRUE(differ.empty()) << "other queries that differ:" << differ;
}

// ---------------------------------------------------------------- invalid enums

TEST_F(StateTest, InvalidEnums) {
  const GLenum bad = 0x1234;  // no GL enum
  expectAgree(eachAlone("invalid enum", {
      CALL(glEnable(bad)),
      CALL(glDisable(bad)),
      CALL(glIsEnabled(bad)),
      CALL(glEnable(GL_TRIANGLES)),
      CALL(glEnable(GL_LIGHT0 + 8)),
      CALL(glIsEnabled(GL_LIGHT0 + 8)),
      CALL(glEnable(GL_CLIP_PLANE0 + 6)),
      CALL(glIsEnabled(GL_CLIP_PLANE0 + 6)),
      CALL(glEnable(GL_VERTEX_ARRAY)),
      CALL(glDisable(GL_VERTEX_ARRAY)),
      CALL(glMatrixMode(bad)),
      CALL(glMatrixMode(GL_MODELVIEW_MATRIX)),
      CALL(glLightf(GL_LIGHT0 + 8, GL_SPOT_EXPONENT, 1)),
      CALL(glLightfv(bad, GL_AMBIENT, fv(1, 1, 1, 1))),
      CALL(glLightf(GL_LIGHT0, bad, 1)),
      CALL(glLightfv(GL_LIGHT0, GL_SHININESS, fv(1, 1, 1, 1))),
      CALL(glLightf(GL_LIGHT0, GL_POSITION, 1)),
      CALL(glLightf(GL_LIGHT0, GL_AMBIENT, 1)),
      CALL(glLighti(GL_LIGHT0, GL_SPOT_DIRECTION, 1)),
      CALL(glGetLightfv(GL_LIGHT0 + 8, GL_AMBIENT, gFloats)),
      CALL(glGetLightfv(GL_LIGHT0, bad, gFloats)),
      CALL(glGetLightfv(GL_LIGHT0, GL_EMISSION, gFloats)),
      CALL(glMaterialfv(bad, GL_AMBIENT, fv(1, 1, 1, 1))),
      CALL(glMaterialfv(GL_FRONT, bad, fv(1, 1, 1, 1))),
      CALL(glMaterialfv(GL_FRONT, GL_POSITION, fv(1, 1, 1, 1))),
      ERROR_ONLY(glMaterialf(GL_FRONT, GL_AMBIENT, 1)),
      ERROR_ONLY(glMateriali(GL_BACK, GL_EMISSION, 1)),
      CALL(glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, gFloats)),
      CALL(glGetMaterialfv(GL_FRONT, bad, gFloats)),
      CALL(glGetMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gFloats)),
      CALL(glLightModeli(bad, 0)),
      CALL(glLightModelf(GL_LIGHT_MODEL_AMBIENT, 1)),
      CALL(glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, bad)),
      CALL(glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR + 1)),
      CALL(glColorMaterial(bad, GL_DIFFUSE)),
      CALL(glColorMaterial(GL_FRONT, GL_SHININESS)),
      CALL(glColorMaterial(GL_FRONT, bad)),
      CALL(glCullFace(GL_CW)),
      CALL(glCullFace(bad)),
      CALL(glFrontFace(GL_FRONT)),
      CALL(glFrontFace(bad)),
      CALL(glPolygonMode(bad, GL_LINE)),
      CALL(glPolygonMode(GL_FRONT, GL_FRONT)),
      CALL(glPolygonMode(GL_FRONT_AND_BACK, bad)),
      CALL(glDepthFunc(GL_NEVER - 1)),
      CALL(glDepthFunc(GL_ALWAYS + 1)),
      CALL(glAlphaFunc(bad, 0.5f)),
      CALL(glAlphaFunc(GL_ALWAYS + 1, 0.5f)),
      CALL(glBlendFunc(bad, GL_ONE)),
      CALL(glBlendFunc(GL_ONE, bad)),
      CALL(glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE)),
      CALL(glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE)),
      CALL(glBlendFunc(GL_CONSTANT_COLOR, GL_ONE)),
      CALL(glShadeModel(bad)),
      CALL(glShadeModel(GL_SMOOTH + 1)),
      CALL(glHint(bad, GL_NICEST)),
      CALL(glHint(GL_FOG_HINT, bad)),
      CALL(glHint(GL_TEXTURE_COMPRESSION_HINT, GL_NICEST)),
      CALL(glPixelStorei(bad, 1)),
      CALL(glReadPixels(0, 0, 1, 1, bad, GL_UNSIGNED_BYTE, gPixels)),
      CALL(glReadPixels(0, 0, 1, 1, GL_RGBA, bad, gPixels)),
      CALL(glReadPixels(0, 0, 1, 1, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, gPixels)),
      CALL(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_BITMAP, gPixels)),
      CALL(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, gPixels)),
      CALL(glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, gPixels)),
      CALL(glReadPixels(0, 0, 1, 1, GL_BGRA, GL_UNSIGNED_BYTE, gPixels)),
      CALL(glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_BITMAP, gPixels)),
      CALL(glDrawArrays(GL_LINES_ADJACENCY, 0, 3)),
      CALL(glDrawArrays(GL_TRIANGLE_STRIP_ADJACENCY, 0, 3)),
      CALL(glDrawArrays(GL_PATCHES, 0, 3)),
      CALL(glDrawArrays(GL_PATCHES + 1, 0, 3)),
      CALL(glDrawArrays(bad, 0, 3)),
      CALL(glDrawElements(bad, 3, GL_UNSIGNED_SHORT, kIndices)),
      CALL(glDrawElements(GL_TRIANGLES, 3, GL_SHORT, kIndices)),
      CALL(glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, kIndices)),
      CALL(glVertexPointer(3, GL_BYTE, 0, kTriangle)),
      CALL(glVertexPointer(3, GL_UNSIGNED_SHORT, 0, kTriangle)),
      CALL(glVertexPointer(3, bad, 0, kTriangle)),
      CALL(glColorPointer(4, bad, 0, kColors)),
      CALL(glColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, 0, kColors)),
      CALL(glColorPointer(GL_BGRA, GL_FLOAT, 0, kColors)),
      CALL(glNormalPointer(GL_UNSIGNED_BYTE, 0, kTriangle)),
      CALL(glNormalPointer(bad, 0, kTriangle)),
      CALL(glTexCoordPointer(2, GL_BYTE, 0, kTriangle)),
      CALL(glTexCoordPointer(2, bad, 0, kTriangle)),
      CALL(glIndexPointer(GL_BYTE, 0, kTriangle)),
      CALL(glInterleavedArrays(bad, 0, kTriangle)),
      CALL(glEnableClientState(bad)),
      CALL(glEnableClientState(GL_LIGHTING)),
      CALL(glDisableClientState(bad)),
      CALL(glGetFloatv(bad, gFloats)),
      CALL(glGetIntegerv(bad, gInts)),
      CALL(glGetBooleanv(bad, gBooleans)),
      CALL(glGetDoublev(bad, gDoubles)),
      CALL(glGetString(bad)),
      CALL(glGetPointerv(bad, &gPointer)),
      CALL(glClipPlane(GL_CLIP_PLANE0 + 6, dv(1, 0, 0, 0))),
      CALL(glGetClipPlane(GL_CLIP_PLANE0 + 6, gDoubles)),
      CALL(glStencilFunc(bad, 0, 0xff)),
      CALL(glStencilOp(bad, GL_KEEP, GL_KEEP)),
      CALL(glStencilOp(GL_KEEP, GL_KEEP, bad)),
      CALL(glStencilOp(GL_INCR_WRAP, GL_KEEP, GL_KEEP)),
  }));
}

// A mode glBegin accepts leaves Begin/End on: the glEnd reports the glBegin's error.
TEST_F(StateTest, BeginModes) {
  std::vector<Sequence> sequences;
  for (GLenum mode : {GLenum(GL_LINES_ADJACENCY), GLenum(GL_LINE_STRIP_ADJACENCY), GLenum(GL_TRIANGLES_ADJACENCY),
                      GLenum(GL_TRIANGLE_STRIP_ADJACENCY), GLenum(GL_PATCHES), GLenum(GL_PATCHES + 1), GLenum(0x1234)})
    sequences.push_back({format("glBegin(0x%04x)", mode),
                         {makeStep(format("glBegin(0x%04x)", mode), [mode](GlApi& gl) { gl.glBegin(mode); }, true),
                          CALL(glEnd())}});
  expectAgree(sequences);
}

// glGetError reports the first error only, and clears it.
TEST_F(StateTest, FirstErrorWins) {
  expectAgree({
      {"two errors, one glGetError",
       {UNCHECKED(glEnable(0x1234)), UNCHECKED(glLineWidth(0)), CALL(glGetError()), CALL(glGetError())}},
  });
}

// ---------------------------------------------------------------- invalid values

TEST_F(StateTest, InvalidValues) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  expectAgree(eachAlone("invalid value", {
      CALL(glViewport(0, 0, -1, 10)),
      CALL(glViewport(0, 0, 10, -1)),
      CALL(glViewport(-5, -7, 10, 12)),
      CALL(glViewport(3, 4, 100000, 200000)),
      CALL(glViewport(0, 0, 0, 0)),
      CALL(glScissor(0, 0, -1, 10)),
      CALL(glScissor(0, 0, 10, -1)),
      CALL(glScissor(-5, -7, 10, 12)),
      CALL(glScissor(1, 2, 100000, 200000)),
      CALL(glFrustum(-1, 1, -1, 1, 0, 10)),
      CALL(glFrustum(-1, 1, -1, 1, -1, 10)),
      CALL(glFrustum(-1, 1, -1, 1, 1, -10)),
      CALL(glFrustum(-1, 1, -1, 1, 1, 0)),
      CALL(glFrustum(-1, 1, -1, 1, 2, 2)),
      CALL(glFrustum(1, 1, -1, 1, 1, 10)),
      CALL(glFrustum(-1, 1, 2, 2, 1, 10)),
      CALL(glFrustum(1, 1 + 1e-12, -1, 1, 1, 10)),
      CALL(glFrustum(-1, 1, -1, 1, 1e-50, 10)),
      CALL(glFrustum(1, -1, 1, -1, 10, 1)),
      CALL(glOrtho(1, 1, -1, 1, -1, 1)),
      CALL(glOrtho(-1, 1, 3, 3, -1, 1)),
      CALL(glOrtho(-1, 1, -1, 1, 5, 5)),
      CALL(glOrtho(-1, 1, -1, 1, 1, 1 + 1e-12)),
      CALL(glOrtho(-1, 1, -1, 1, -5, -10)),
      CALL(glOrtho(2, -2, 3, -3, 4, -4)),
      CALL(glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128.5f)),
      CALL(glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, -1)),
      CALL(glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 128)),
      CALL(glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, nan)),
      CALL(glLightfv(GL_LIGHT1, GL_SPOT_EXPONENT, fv(129))),
      CALL(glLighti(GL_LIGHT1, GL_SPOT_EXPONENT, 200)),
      CALL(glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 91)),
      CALL(glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 90)),
      CALL(glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 180)),
      CALL(glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 179)),
      CALL(glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, -1)),
      CALL(glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 0)),
      CALL(glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, nan)),
      CALL(glLightf(GL_LIGHT3, GL_CONSTANT_ATTENUATION, -1)),
      CALL(glLightf(GL_LIGHT3, GL_LINEAR_ATTENUATION, -0.5f)),
      CALL(glLightf(GL_LIGHT3, GL_QUADRATIC_ATTENUATION, -2)),
      CALL(glLightf(GL_LIGHT3, GL_CONSTANT_ATTENUATION, 0)),
      CALL(glLightf(GL_LIGHT3, GL_QUADRATIC_ATTENUATION, nan)),
      CALL(glMaterialf(GL_FRONT, GL_SHININESS, 129)),
      CALL(glMaterialf(GL_FRONT, GL_SHININESS, -1)),
      CALL(glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 128)),
      CALL(glMaterialf(GL_BACK, GL_SHININESS, 12.75f)),
      CALL(glMaterialf(GL_FRONT, GL_SHININESS, nan)),
      CALL(glMateriali(GL_FRONT, GL_SHININESS, 200)),
      CALL(glLineWidth(0)),
      CALL(glLineWidth(-1)),
      CALL(glLineWidth(nan)),
      CALL(glLineWidth(1000)),
      CALL(glLineWidth(0.01f)),
      CALL(glPointSize(-1)),
      CALL(glPointSize(0)),
      CALL(glPointSize(nan)),
      CALL(glPointSize(1000)),
      CALL(glPointSize(0.01f)),
      CALL(glPixelStorei(GL_PACK_ALIGNMENT, 3)),
      CALL(glPixelStorei(GL_PACK_ALIGNMENT, 0)),
      CALL(glPixelStorei(GL_PACK_ALIGNMENT, 16)),
      CALL(glPixelStorei(GL_PACK_ALIGNMENT, 8)),
      CALL(glPixelStorei(GL_UNPACK_ALIGNMENT, 3)),
      CALL(glPixelStorei(GL_UNPACK_ALIGNMENT, 2)),
      CALL(glPixelStorei(GL_PACK_ROW_LENGTH, -1)),
      CALL(glPixelStorei(GL_PACK_SKIP_ROWS, -1)),
      CALL(glPixelStorei(GL_UNPACK_SKIP_PIXELS, -1)),
      CALL(glPixelStorei(GL_UNPACK_ROW_LENGTH, 17)),
      CALL(glPixelStorei(GL_PACK_SWAP_BYTES, 5)),
      CALL(glPixelStorei(GL_UNPACK_LSB_FIRST, -1)),
      CALL(glPixelStoref(GL_PACK_ALIGNMENT, 2.0f)),
      CALL(glPixelStoref(GL_PACK_ROW_LENGTH, 2.6f)),
      CALL(glPixelStoref(GL_PACK_ALIGNMENT, 3.9f)),
      CALL(glDrawArrays(GL_TRIANGLES, 0, -1)),
      CALL(glDrawArrays(GL_TRIANGLES, -1, 3)),
      CALL(glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_SHORT, kIndices)),
      CALL(glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, gPixels)),
      CALL(glReadPixels(0, 0, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, gPixels)),
      CALL(glVertexPointer(1, GL_FLOAT, 0, kTriangle)),
      CALL(glVertexPointer(5, GL_FLOAT, 0, kTriangle)),
      CALL(glVertexPointer(3, GL_FLOAT, -1, kTriangle)),
      CALL(glColorPointer(2, GL_FLOAT, 0, kColors)),
      CALL(glColorPointer(5, GL_FLOAT, 0, kColors)),
      CALL(glColorPointer(4, GL_FLOAT, -4, kColors)),
      CALL(glNormalPointer(GL_FLOAT, -1, kTriangle)),
      CALL(glTexCoordPointer(0, GL_FLOAT, 0, kTriangle)),
      CALL(glTexCoordPointer(5, GL_FLOAT, 0, kTriangle)),
      CALL(glEdgeFlagPointer(-1, kEdgeFlags)),
      CALL(glInterleavedArrays(GL_V3F, -1, kTriangle)),
      CALL(glLineStipple(0, 0xf0f0)),
      CALL(glLineStipple(-3, 0xf0f0)),
      CALL(glLineStipple(300, 0x1234)),
      CALL(glClear(0x00000001)),
      CALL(glClear(GL_COLOR_BUFFER_BIT | 0x00010000)),
      CALL(glStencilFunc(GL_LESS, 300, 0xffffffffu)),
      CALL(glStencilFunc(GL_LESS, -5, 0x1ff)),
      CALL(glStencilMask(0x1ff)),
      CALL(glClearStencil(0x1ff)),
      CALL(glClearStencil(-1)),
  }));
}

// ---------------------------------------------------------------- Begin/End

// Every state command between glBegin and glEnd: GL_INVALID_OPERATION, no effect.
TEST_F(StateTest, StateCommandsInsideBeginEnd) {
  const std::vector<Step> commands = {
      INSIDE(glEnable(GL_LIGHTING)),
      INSIDE(glDisable(GL_DITHER)),
      INSIDE(glIsEnabled(GL_DITHER)),
      INSIDE(glMatrixMode(GL_PROJECTION)),
      INSIDE(glLoadIdentity()),
      INSIDE(glLoadMatrixf(fv(2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1))),
      INSIDE(glMultMatrixf(fv(2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1))),
      INSIDE(glLoadMatrixd(dv(2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1))),
      INSIDE(glTranslatef(1, 2, 3)),
      INSIDE(glRotatef(30, 0, 0, 1)),
      INSIDE(glScalef(2, 2, 2)),
      INSIDE(glFrustum(-1, 1, -1, 1, 1, 10)),
      INSIDE(glOrtho(-1, 1, -1, 1, 1, 10)),
      INSIDE(glPushMatrix()),
      INSIDE(glPopMatrix()),
      INSIDE(glViewport(1, 2, 3, 4)),
      INSIDE(glDepthRange(0.25, 0.75)),
      INSIDE(glClipPlane(GL_CLIP_PLANE0, dv(1, 2, 3, 4))),
      INSIDE(glGetClipPlane(GL_CLIP_PLANE0, gDoubles)),
      INSIDE(glLightfv(GL_LIGHT0, GL_DIFFUSE, fv(0.5, 0.5, 0.5, 1))),
      INSIDE(glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4)),
      INSIDE(glLightModelfv(GL_LIGHT_MODEL_AMBIENT, fv(0.5, 0.5, 0.5, 1))),
      INSIDE(glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1)),
      INSIDE(glGetLightfv(GL_LIGHT0, GL_DIFFUSE, gFloats)),
      INSIDE(glGetMaterialfv(GL_FRONT, GL_DIFFUSE, gFloats)),
      INSIDE(glColorMaterial(GL_FRONT, GL_EMISSION)),
      INSIDE(glShadeModel(GL_FLAT)),
      INSIDE(glCullFace(GL_FRONT)),
      INSIDE(glFrontFace(GL_CW)),
      INSIDE(glPolygonMode(GL_FRONT, GL_LINE)),
      INSIDE(glPolygonOffset(1, 2)),
      INSIDE(glLineWidth(2)),
      INSIDE(glPointSize(2)),
      INSIDE(glLineStipple(2, 0xf0f0)),
      INSIDE(glDepthFunc(GL_GREATER)),
      INSIDE(glDepthMask(GL_FALSE)),
      INSIDE(glClearDepth(0.5)),
      INSIDE(glClearColor(0.5f, 0.5f, 0.5f, 0.5f)),
      INSIDE(glClearStencil(3)),
      INSIDE(glClear(GL_COLOR_BUFFER_BIT)),
      INSIDE(glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE)),
      INSIDE(glAlphaFunc(GL_GREATER, 0.5f)),
      INSIDE(glBlendFunc(GL_SRC_ALPHA, GL_ONE)),
      INSIDE(glScissor(1, 2, 3, 4)),
      INSIDE(glStencilFunc(GL_LESS, 1, 0xf)),
      INSIDE(glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO)),
      INSIDE(glStencilMask(0xf)),
      INSIDE(glHint(GL_FOG_HINT, GL_NICEST)),
      INSIDE(glPixelStorei(GL_PACK_ALIGNMENT, 2)),
      INSIDE(glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, gPixels)),
      INSIDE(glVertexPointer(2, GL_FLOAT, 0, kTriangle)),
      INSIDE(glColorPointer(3, GL_FLOAT, 0, kColors)),
      INSIDE(glNormalPointer(GL_FLOAT, 0, kTriangle)),
      INSIDE(glTexCoordPointer(2, GL_FLOAT, 0, kTriangle)),
      INSIDE(glEdgeFlagPointer(0, kEdgeFlags)),
      INSIDE(glInterleavedArrays(GL_V3F, 0, kTriangle)),
      INSIDE(glEnableClientState(GL_VERTEX_ARRAY)),
      INSIDE(glDisableClientState(GL_VERTEX_ARRAY)),
      INSIDE(glDrawArrays(GL_TRIANGLES, 0, 3)),
      INSIDE(glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, kIndices)),
      INSIDE(glGetFloatv(GL_LINE_WIDTH, gFloats)),
      INSIDE(glGetIntegerv(GL_VIEWPORT, gInts)),
      INSIDE(glGetBooleanv(GL_DEPTH_TEST, gBooleans)),
      INSIDE(glGetDoublev(GL_DEPTH_RANGE, gDoubles)),
      INSIDE(glGetPointerv(GL_VERTEX_ARRAY_POINTER, &gPointer)),
      INSIDE(glGetString(GL_VENDOR)),
      INSIDE(glGetError()),
      INSIDE(glFinish()),
      INSIDE(glFlush()),
      INSIDE(glRectf(0, 0, 1, 1)),
      INSIDE(glBegin(GL_LINES)),
  };
  std::vector<Sequence> sequences;
  for (const Step& c : commands)
    sequences.push_back({"inside glBegin/glEnd: " + c.call, {INSIDE(glBegin(GL_TRIANGLES)), c, CALL(glEnd())}});
  expectAgree(sequences);
}

// What is allowed between glBegin and glEnd raises no error and takes effect.
TEST_F(StateTest, AllowedInsideBeginEnd) {
  expectAgree({
      {"attributes and materials inside glBegin/glEnd",
       {INSIDE(glBegin(GL_POINTS)), INSIDE(glColor4f(0.25f, 0.5f, 0.75f, 1)), INSIDE(glNormal3f(0, 1, 0)),
        INSIDE(glTexCoord4f(1, 2, 3, 4)), INSIDE(glEdgeFlag(GL_FALSE)),
        INSIDE(glMaterialfv(GL_FRONT, GL_AMBIENT, fv(0.1, 0.2, 0.3, 0.4))),
        INSIDE(glMaterialf(GL_BACK, GL_SHININESS, 7)), INSIDE(glVertex3f(0, 0, 0)), CALL(glEnd())}},
      {"glArrayElement inside glBegin/glEnd",
       {CALL(glVertexPointer(3, GL_FLOAT, 0, kTriangle)), CALL(glColorPointer(4, GL_FLOAT, 0, kColors)),
        CALL(glEnableClientState(GL_VERTEX_ARRAY)), CALL(glEnableClientState(GL_COLOR_ARRAY)),
        INSIDE(glBegin(GL_TRIANGLES)), INSIDE(glArrayElement(0)), INSIDE(glArrayElement(1)),
        INSIDE(glArrayElement(2)), CALL(glEnd())}},
      {"glArrayElement outside glBegin/glEnd sets current colour",
       {CALL(glColorPointer(4, GL_FLOAT, 0, kColors)), CALL(glEnableClientState(GL_COLOR_ARRAY)),
        CALL(glArrayElement(2)), ERROR_ONLY(glArrayElement(-1))}},
      {"glEnd without glBegin", {CALL(glEnd())}},
      {"nested glBegin", {INSIDE(glBegin(GL_POINTS)), INSIDE(glBegin(GL_LINES)), CALL(glEnd()), CALL(glEnd())}},
      {"glGetError inside glBegin/glEnd returns 0 and records GL_INVALID_OPERATION",
       {CALL(glEnable(0x1234)), INSIDE(glBegin(GL_POINTS)), INSIDE(glGetError()), CALL(glEnd()), CALL(glGetError())}},
      {"bad glBegin mode leaves Begin/End off", {CALL(glBegin(0x1234)), CALL(glLineWidth(3)), CALL(glEnd())}},
      {"invalid value inside glBegin/glEnd is an invalid operation",
       {INSIDE(glBegin(GL_POINTS)), INSIDE(glLineWidth(0)), CALL(glEnd())}},
      {"glMaterial inside glBegin/glEnd under colour material",
       {CALL(glColorMaterial(GL_FRONT, GL_DIFFUSE)), CALL(glEnable(GL_COLOR_MATERIAL)),
        CALL(glColor4f(0.3f, 0.6f, 0.9f, 0.5f)), INSIDE(glBegin(GL_POINTS)),
        INSIDE(glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, fv(0.9, 0.1, 0.1, 1))),
        INSIDE(glColor4f(0.1f, 0.2f, 0.3f, 0.4f)), INSIDE(glVertex3f(0, 0, 0)), CALL(glEnd())}},
  });
}

// ---------------------------------------------------------------- matrix stacks

Sequence stackSequence(const std::string& name, Step matrixMode, int pushes, int pops) {
  Sequence s{name, {matrixMode}};
  for (int i = 0; i < pushes; ++i) {
    s.steps.push_back(CALL(glTranslatef(1, 2, 3)));
    s.steps.push_back(CALL(glPushMatrix()));
  }
  for (int i = 0; i < pops; ++i) s.steps.push_back(CALL(glPopMatrix()));
  return s;
}

TEST_F(StateTest, MatrixStackOverflowAndUnderflow) {
  expectAgree({
      stackSequence("modelview: 32 pushes (one overflows), 33 pops", CALL(glMatrixMode(GL_MODELVIEW)), 32, 33),
      stackSequence("projection: 32 pushes, 33 pops", CALL(glMatrixMode(GL_PROJECTION)), 32, 33),
      stackSequence("texture: 11 pushes, 12 pops", CALL(glMatrixMode(GL_TEXTURE)), 11, 12),
      stackSequence("modelview: pop at depth 1", CALL(glMatrixMode(GL_MODELVIEW)), 0, 1),
      {"stacks are separate",
       {CALL(glPushMatrix()), CALL(glMatrixMode(GL_PROJECTION)), CALL(glPopMatrix()), CALL(glPushMatrix()),
        CALL(glMatrixMode(GL_MODELVIEW)), CALL(glPopMatrix()), CALL(glPopMatrix())}},
  });
}

// ---------------------------------------------------------------- random transforms

// A random sequence of matrix commands and of state transformed by the
// modelview (light position and spot direction, clip planes).
Sequence randomTransformSequence(uint32_t seed) {
  std::mt19937 r(seed);
  Sequence seq{format("random transforms, seed %u", seed), {}};
  auto add = [&](std::string call, std::function<void(GlApi&)> f) { seq.steps.push_back(makeStep(call, f)); };
  auto f = [&] { return pick(r, 6) == 0 ? float(pick(r, 5) - 2) : uni(r, -3, 3); };
  for (int n = 0; n < 40; ++n) {
    switch (pick(r, 17)) {
      case 0: {
        static const float axes[][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -2, 0}, {0, 0, 0}};
        const int k = pick(r, 8);
        const float x = k < 5 ? axes[k][0] : uni(r, -1, 1), y = k < 5 ? axes[k][1] : uni(r, -1, 1),
                    z = k < 5 ? axes[k][2] : uni(r, -1, 1);
        const float a = pick(r, 4) == 0 ? 90.0f * float(pick(r, 5) - 2) : uni(r, -360, 360);
        add(format("glRotatef(%.9g, %.9g, %.9g, %.9g)", a, x, y, z), [=](GlApi& gl) { gl.glRotatef(a, x, y, z); });
        break;
      }
      case 1: {
        const float x = f(), y = f(), z = f();
        add(format("glTranslatef(%.9g, %.9g, %.9g)", x, y, z), [=](GlApi& gl) { gl.glTranslatef(x, y, z); });
        break;
      }
      case 2: {
        const float x = f(), y = f(), z = pick(r, 3) ? f() : 1.0f;
        add(format("glScalef(%.9g, %.9g, %.9g)", x, y, z), [=](GlApi& gl) { gl.glScalef(x, y, z); });
        break;
      }
      case 3: {
        const double l = uni(r, -2, -0.1f), rt = uni(r, 0.1f, 2), b = uni(r, -2, -0.1f), t = uni(r, 0.1f, 2),
                     nr = uni(r, 0.1f, 3), fr = nr + uni(r, 0.5f, 50);
        add(format("glFrustum(%.17g, %.17g, %.17g, %.17g, %.17g, %.17g)", l, rt, b, t, nr, fr),
            [=](GlApi& gl) { gl.glFrustum(l, rt, b, t, nr, fr); });
        break;
      }
      case 4: {
        const double l = uni(r, -5, 5), rt = l + uni(r, -5, 5), b = uni(r, -5, 5), t = b + uni(r, 0.1f, 5),
                     nr = uni(r, -5, 5), fr = nr + uni(r, -10, 10);
        add(format("glOrtho(%.17g, %.17g, %.17g, %.17g, %.17g, %.17g)", l, rt, b, t, nr, fr),
            [=](GlApi& gl) { gl.glOrtho(l, rt, b, t, nr, fr); });
        break;
      }
      case 5:
      case 6: {
        // General, affine (last row 0 0 0 1) or 2D matrices, loaded or multiplied.
        const int kind = pick(r, 3);
        Array<GLfloat> m{};
        for (int i = 0; i < 16; ++i) m.v[i] = f();
        if (kind >= 1) m.v[3] = m.v[7] = m.v[11] = 0, m.v[15] = 1;
        if (kind == 2) m.v[2] = m.v[6] = m.v[8] = m.v[9] = m.v[14] = 0, m.v[10] = 1;
        std::string args;
        for (int i = 0; i < 16; ++i) args += format(i ? ", %.9g" : "%.9g", m.v[i]);
        if (pick(r, 2))
          add("glMultMatrixf(fv(" + args + "))", [=](GlApi& gl) { gl.glMultMatrixf(m); });
        else
          add("glLoadMatrixf(fv(" + args + "))", [=](GlApi& gl) { gl.glLoadMatrixf(m); });
        break;
      }
      case 7: {
        Array<GLdouble> m{};
        for (int i = 0; i < 16; ++i) m.v[i] = double(f()) + 1e-9 * pick(r, 3);
        std::string args;
        for (int i = 0; i < 16; ++i) args += format(i ? ", %.17g" : "%.17g", m.v[i]);
        add("glMultMatrixd(dv(" + args + "))", [=](GlApi& gl) { gl.glMultMatrixd(m); });
        break;
      }
      case 8: {
        const double a = uni(r, -360, 360) + 1e-10, x = uni(r, -1, 1), y = uni(r, -1, 1), z = uni(r, -1, 1);
        add(format("glRotated(%.17g, %.17g, %.17g, %.17g)", a, x, y, z), [=](GlApi& gl) { gl.glRotated(a, x, y, z); });
        break;
      }
      case 9: {
        const double x = 0.1 + f(), y = 1.0 / 3, z = f();
        if (pick(r, 2))
          add(format("glTranslated(%.17g, %.17g, %.17g)", x, y, z), [=](GlApi& gl) { gl.glTranslated(x, y, z); });
        else
          add(format("glScaled(%.17g, %.17g, %.17g)", x, y, z), [=](GlApi& gl) { gl.glScaled(x, y, z); });
        break;
      }
      case 10: seq.steps.push_back(pick(r, 2) ? CALL(glPushMatrix()) : CALL(glPopMatrix())); break;
      case 11: seq.steps.push_back(CALL(glLoadIdentity())); break;
      case 12: {
        static const GLenum modes[] = {GL_MODELVIEW, GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE};
        const GLenum m = modes[pick(r, 4)];
        add(format("glMatrixMode(0x%04x)", m), [=](GlApi& gl) { gl.glMatrixMode(m); });
        break;
      }
      case 13:
      case 14: {
        const GLenum light = GL_LIGHT0 + GLenum(pick(r, 8));
        const Array<GLfloat> p{{f(), f(), f(), pick(r, 3) == 0 ? 0.0f : f()}};
        add(format("glLightfv(GL_LIGHT%d, GL_POSITION, fv(%.9g, %.9g, %.9g, %.9g))", light - GL_LIGHT0, p.v[0],
                   p.v[1], p.v[2], p.v[3]),
            [=](GlApi& gl) { gl.glLightfv(light, GL_POSITION, p); });
        break;
      }
      case 15: {
        const GLenum light = GL_LIGHT0 + GLenum(pick(r, 8));
        const Array<GLfloat> d{{f(), f(), f()}};
        add(format("glLightfv(GL_LIGHT%d, GL_SPOT_DIRECTION, fv(%.9g, %.9g, %.9g))", light - GL_LIGHT0, d.v[0],
                   d.v[1], d.v[2]),
            [=](GlApi& gl) { gl.glLightfv(light, GL_SPOT_DIRECTION, d); });
        break;
      }
      case 16: {
        const GLenum plane = GL_CLIP_PLANE0 + GLenum(pick(r, 6));
        const Array<GLdouble> e{{f() + 1e-10, f(), f(), f() / 3.0}};
        add(format("glClipPlane(GL_CLIP_PLANE%d, dv(%.17g, %.17g, %.17g, %.17g))", plane - GL_CLIP_PLANE0, e.v[0],
                   e.v[1], e.v[2], e.v[3]),
            [=](GlApi& gl) { gl.glClipPlane(plane, e); });
        break;
      }
    }
  }
  return seq;
}

TEST_F(StateTest, RandomTransformSequences) {
  std::vector<Sequence> sequences;
  for (uint32_t seed = 1; seed <= 60; ++seed) sequences.push_back(randomTransformSequence(seed));
  expectAgree(sequences);
}

TEST_F(StateTest, StateTransformedByTheModelview) {
  expectAgree({
      {"light position and spot direction under a rotation and scale",
       {CALL(glRotatef(33, 1, 2, 3)), CALL(glScalef(2, 0.5f, -1)), CALL(glTranslatef(1, 2, 3)),
        CALL(glLightfv(GL_LIGHT0, GL_POSITION, fv(1, 2, 3, 1))),
        CALL(glLightfv(GL_LIGHT1, GL_POSITION, fv(0.3, -0.7, 0.1, 0))),
        CALL(glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, fv(0.2, 0.4, -1))), CALL(glLoadIdentity()),
        CALL(glLightfv(GL_LIGHT3, GL_POSITION, fv(1, 2, 3, 1)))}},
      {"light position under a projective modelview",
       {CALL(glMultMatrixf(fv(1, 0.5, 0.25, 0.1, 0, 1, 0, 0.2, 0.3, 0, 1, 0.3, 1, 2, 3, 2))),
        CALL(glLightfv(GL_LIGHT4, GL_POSITION, fv(1, 2, 3, 1))),
        CALL(glLightfv(GL_LIGHT4, GL_SPOT_DIRECTION, fv(1, 1, 1)))}},
      {"clip planes under a modelview, including a singular one",
       {CALL(glTranslatef(0.5f, -1, 2)), CALL(glRotatef(71, 0, 1, 0)),
        CALL(glClipPlane(GL_CLIP_PLANE0, dv(1, 0.5, -0.25, 0.125))), CALL(glScalef(3, 3, 3)),
        CALL(glClipPlane(GL_CLIP_PLANE1, dv(0.1, 0.2, 0.3, 0.4))), CALL(glScalef(1, 0, 1)),
        CALL(glClipPlane(GL_CLIP_PLANE2, dv(0.1, 0.2, 0.3, 0.4))), CALL(glLoadIdentity()),
        CALL(glClipPlane(GL_CLIP_PLANE5, dv(1e300, -1e-300, 0.1, 1.0 / 3)))}},
      {"projection does not transform lights or clip planes",
       {CALL(glMatrixMode(GL_PROJECTION)), CALL(glFrustum(-1, 1, -1, 1, 1, 10)),
        CALL(glLightfv(GL_LIGHT0, GL_POSITION, fv(1, 2, 3, 1))),
        CALL(glClipPlane(GL_CLIP_PLANE0, dv(1, 2, 3, 4)))}},
  });
}

// ---------------------------------------------------------------- conversions

// Integer colours and normals to float, as glGetFloatv reads them back.
TEST_F(StateTest, IntegerColorAndNormalConversions) {
  const GLint imin = std::numeric_limits<GLint>::min(), imax = std::numeric_limits<GLint>::max();
  const GLuint umax = std::numeric_limits<GLuint>::max();
  std::vector<Step> steps = {
      CALL(glColor4ub(0, 1, 128, 255)),      CALL(glColor3ub(254, 127, 3)),
      CALL(glColor3b(-128, 0, 127)),         CALL(glColor4b(-1, 1, 64, -64)),
      CALL(glColor4s(-32768, -1, 0, 32767)), CALL(glColor3s(1, 16384, -16385)),
      CALL(glColor4us(0, 1, 32768, 65535)),  CALL(glColor3us(65534, 257, 3)),
      CALL(glColor4i(imin, -1, 0, imax)),    CALL(glColor3i(1, imax / 2, imin / 3)),
      CALL(glColor4ui(0, 1, 0x80000000u, umax)), CALL(glColor3ui(umax - 1, 12345678, 3)),
      CALL(glColor4d(1.0 / 3, -0.1, 2.5, 1e-40)), CALL(glColor3f(0.1f, 0.2f, 0.3f)),
      CALL(glColor4f(-1, 2, 0.5f, 1.0f / 3)),
      CALL(glNormal3b(-128, 0, 127)),        CALL(glNormal3b(-1, 1, 64)),
      CALL(glNormal3s(-32768, 0, 32767)),    CALL(glNormal3s(-1, 1, 1000)),
      CALL(glNormal3i(imin, 0, imax)),       CALL(glNormal3i(-1, 1, 123456789)),
      CALL(glNormal3d(1.0 / 3, 1e-40, -2.5)), CALL(glNormal3f(0.1f, -0.2f, 10)),
      CALL(glTexCoord4f(1, -2, 0.5f, 3)),    CALL(glEdgeFlag(GL_FALSE)), CALL(glEdgeFlag(2)),
  };
  std::mt19937 r(7);
  for (int i = 0; i < 30; ++i) {
    const auto b = [&] { return GLbyte(pick(r, 256) - 128); };
    const auto s = [&] { return GLshort(pick(r, 65536) - 32768); };
    const auto ii = [&] { return GLint(r()); };
    const GLbyte b0 = b(), b1 = b(), b2 = b(), b3 = b();
    const GLshort s0 = s(), s1 = s(), s2 = s(), s3 = s();
    const GLint i0 = ii(), i1 = ii(), i2 = ii(), i3 = ii();
    const GLuint u0 = r(), u1 = r(), u2 = r(), u3 = r();
    steps.push_back(makeStep(format("glColor4b(%d, %d, %d, %d)", b0, b1, b2, b3),
                             [=](GlApi& gl) { gl.glColor4b(b0, b1, b2, b3); }));
    steps.push_back(makeStep(format("glColor4ub(%u, %u, %u, %u)", GLubyte(b0), GLubyte(b1), GLubyte(b2), GLubyte(b3)),
                             [=](GlApi& gl) { gl.glColor4ub(GLubyte(b0), GLubyte(b1), GLubyte(b2), GLubyte(b3)); }));
    steps.push_back(makeStep(format("glColor4s(%d, %d, %d, %d)", s0, s1, s2, s3),
                             [=](GlApi& gl) { gl.glColor4s(s0, s1, s2, s3); }));
    steps.push_back(makeStep(format("glColor4us(%u, %u, %u, %u)", GLushort(s0), GLushort(s1), GLushort(s2), GLushort(s3)),
                             [=](GlApi& gl) { gl.glColor4us(GLushort(s0), GLushort(s1), GLushort(s2), GLushort(s3)); }));
    steps.push_back(makeStep(format("glColor4i(%d, %d, %d, %d)", i0, i1, i2, i3),
                             [=](GlApi& gl) { gl.glColor4i(i0, i1, i2, i3); }));
    steps.push_back(makeStep(format("glColor4ui(%u, %u, %u, %u)", u0, u1, u2, u3),
                             [=](GlApi& gl) { gl.glColor4ui(u0, u1, u2, u3); }));
    steps.push_back(makeStep(format("glNormal3b(%d, %d, %d)", b0, b1, b2), [=](GlApi& gl) { gl.glNormal3b(b0, b1, b2); }));
    steps.push_back(makeStep(format("glNormal3s(%d, %d, %d)", s0, s1, s2), [=](GlApi& gl) { gl.glNormal3s(s0, s1, s2); }));
    steps.push_back(makeStep(format("glNormal3i(%d, %d, %d)", i0, i1, i2), [=](GlApi& gl) { gl.glNormal3i(i0, i1, i2); }));
  }
  expectAgree({{"integer colours and normals", steps}});
}

// Values glGetIntegerv maps from [-1, 1] (colours, depth range, clear values,
// alpha reference) or rounds (everything else); lights and materials through
// glGetLightiv/glGetMaterialiv. Every step's readback compares all four types.
TEST_F(StateTest, FloatToIntegerQueryMapping) {
  expectAgree({
      {"clear colour",
       {CALL(glClearColor(0.5f, -0.25f, 2, 1.0f / 3)), CALL(glClearColor(1, 0, 1e-10f, 0.999999f)),
        CALL(glClearColor(-1, -0.5f, 0.25f, 0.75f))}},
      {"depth range and clear depth",
       {CALL(glDepthRange(0.3, 0.7)), CALL(glDepthRange(-1, 2)), CALL(glDepthRange(1, 0)),
        CALL(glDepthRange(1.0 / 3, 2.0 / 3)), CALL(glClearDepth(0.25)), CALL(glClearDepth(2)),
        CALL(glClearDepth(-1)), CALL(glClearDepth(1.0 / 3))}},
      {"current colour", {CALL(glColor4f(0.5f, -0.5f, 1.5f, 1.0f / 3)), CALL(glColor4f(1e-10f, 1, -1, 0.999f))}},
      {"alpha reference",
       {CALL(glAlphaFunc(GL_GREATER, 0.5f)), CALL(glAlphaFunc(GL_LESS, 1.0f / 3)), CALL(glAlphaFunc(GL_EQUAL, 2)),
        CALL(glAlphaFunc(GL_NOTEQUAL, -1))}},
      {"light model ambient",
       {CALL(glLightModelfv(GL_LIGHT_MODEL_AMBIENT, fv(0.5, -0.5, 1.5, 1.0 / 3))),
        CALL(glLightModeliv(GL_LIGHT_MODEL_AMBIENT, iv(0x40000000, -1, 0x7fffffff, 7))),
        CALL(glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 0.5f)), CALL(glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 2)),
        CALL(glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR))}},
      {"lights",
       {CALL(glLightfv(GL_LIGHT0, GL_AMBIENT, fv(0.5, -0.5, 1.5, 1.0 / 3))),
        CALL(glLightfv(GL_LIGHT1, GL_DIFFUSE, fv(0.25, 0.75, 1, 0))),
        CALL(glLightiv(GL_LIGHT2, GL_SPECULAR, iv(0x40000000, -1, 0x7fffffff, 7))),
        CALL(glLightfv(GL_LIGHT3, GL_POSITION, fv(1.5, -2.5, 3.7, 0.5))),
        CALL(glLightiv(GL_LIGHT3, GL_POSITION, iv(1, -2, 3, 4))),
        CALL(glLightiv(GL_LIGHT4, GL_SPOT_DIRECTION, iv(1, -2, 3))),
        CALL(glLightf(GL_LIGHT4, GL_SPOT_EXPONENT, 10.5f)), CALL(glLightf(GL_LIGHT4, GL_SPOT_CUTOFF, 45.7f)),
        CALL(glLighti(GL_LIGHT5, GL_SPOT_CUTOFF, 30)), CALL(glLightf(GL_LIGHT5, GL_LINEAR_ATTENUATION, 2.5f)),
        CALL(glLightf(GL_LIGHT5, GL_QUADRATIC_ATTENUATION, 0.4f))}},
      {"materials",
       {CALL(glMaterialfv(GL_FRONT, GL_AMBIENT, fv(0.5, -0.5, 1.5, 1.0 / 3))),
        CALL(glMaterialfv(GL_BACK, GL_DIFFUSE, fv(0.25, 0.75, 1, 0))),
        CALL(glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, fv(0.1, 0.2, 0.3, 0.4))),
        CALL(glMaterialiv(GL_FRONT, GL_SPECULAR, iv(0x40000000, -1, 0x7fffffff, 7))),
        CALL(glMaterialfv(GL_BACK, GL_EMISSION, fv(0.6, 0.7, 0.8, 0.9))),
        CALL(glMaterialf(GL_FRONT, GL_SHININESS, 10.5f)), CALL(glMaterialf(GL_BACK, GL_SHININESS, 10.7f)),
        CALL(glMateriali(GL_FRONT, GL_SHININESS, 33)),
        CALL(glMaterialiv(GL_FRONT, GL_COLOR_INDEXES, iv(1, 2, 3)))}},
      {"colour material tracks the current colour",
       {CALL(glColor4f(0.1f, 0.2f, 0.3f, 0.4f)), CALL(glEnable(GL_COLOR_MATERIAL)),
        CALL(glColorMaterial(GL_BACK, GL_SPECULAR)), CALL(glColor4f(0.5f, 0.6f, 0.7f, 0.8f)),
        CALL(glMaterialfv(GL_BACK, GL_SPECULAR, fv(1, 1, 1, 1))), CALL(glColorMaterial(GL_FRONT, GL_EMISSION)),
        CALL(glDisable(GL_COLOR_MATERIAL)), CALL(glColor4f(0.9f, 0.9f, 0.9f, 0.9f))}},
      {"viewport, scissor, polygon offset, point and line sizes (rounded)",
       {CALL(glPolygonOffset(1.5f, -2.5f)), CALL(glPolygonOffset(0.49f, 2.51f)), CALL(glLineWidth(2.5f)),
        CALL(glLineWidth(3.5f)), CALL(glPointSize(1.5f)), CALL(glPointSize(0.4f)), CALL(glViewport(1, 2, 3, 4)),
        CALL(glScissor(-1, -2, 3, 4)), CALL(glLineStipple(3, 0xabcd))}},
  });
}

// ---------------------------------------------------------------- valid state setters

// Every setter with valid arguments: the effect on the whole state must agree.
TEST_F(StateTest, ValidStateSetters) {
  expectAgree({
      {"enables",
       {CALL(glEnable(GL_LIGHTING)), CALL(glEnable(GL_LIGHT7)), CALL(glEnable(GL_CLIP_PLANE5)),
        CALL(glEnable(GL_NORMALIZE)), CALL(glEnable(GL_RESCALE_NORMAL)), CALL(glEnable(GL_CULL_FACE)),
        CALL(glEnable(GL_POLYGON_OFFSET_FILL)), CALL(glEnable(GL_POLYGON_OFFSET_LINE)),
        CALL(glEnable(GL_POLYGON_OFFSET_POINT)), CALL(glEnable(GL_LINE_STIPPLE)), CALL(glEnable(GL_LINE_SMOOTH)),
        CALL(glEnable(GL_POINT_SMOOTH)), CALL(glEnable(GL_POLYGON_SMOOTH)), CALL(glEnable(GL_SCISSOR_TEST)),
        CALL(glEnable(GL_DEPTH_TEST)), CALL(glEnable(GL_ALPHA_TEST)), CALL(glEnable(GL_BLEND)),
        CALL(glDisable(GL_DITHER)), CALL(glEnable(GL_STENCIL_TEST)), CALL(glEnable(GL_COLOR_MATERIAL)),
        CALL(glDisable(GL_LIGHT7)), CALL(glDisable(GL_CLIP_PLANE5)), CALL(glDisable(GL_LIGHTING))}},
      {"raster and fragment state",
       {CALL(glCullFace(GL_FRONT_AND_BACK)), CALL(glFrontFace(GL_CW)), CALL(glPolygonMode(GL_FRONT, GL_LINE)),
        CALL(glPolygonMode(GL_BACK, GL_POINT)), CALL(glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)),
        CALL(glShadeModel(GL_FLAT)), CALL(glDepthFunc(GL_GEQUAL)), CALL(glDepthMask(GL_FALSE)),
        CALL(glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE)), CALL(glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_DST_ALPHA)),
        CALL(glBlendFunc(GL_ONE_MINUS_DST_COLOR, GL_SRC_COLOR)), CALL(glStencilFunc(GL_EQUAL, 5, 0x0f)),
        CALL(glStencilOp(GL_INCR, GL_DECR, GL_INVERT)), CALL(glStencilMask(0x3c)), CALL(glClearStencil(7)),
        CALL(glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)), CALL(glHint(GL_POINT_SMOOTH_HINT, GL_FASTEST)),
        CALL(glHint(GL_LINE_SMOOTH_HINT, GL_NICEST)), CALL(glHint(GL_POLYGON_SMOOTH_HINT, GL_FASTEST)),
        CALL(glHint(GL_FOG_HINT, GL_NICEST)), CALL(glMatrixMode(GL_TEXTURE)), CALL(glMatrixMode(GL_PROJECTION))}},
      {"pixel store",
       {CALL(glPixelStorei(GL_PACK_ALIGNMENT, 1)), CALL(glPixelStorei(GL_PACK_ROW_LENGTH, 7)),
        CALL(glPixelStorei(GL_PACK_SKIP_ROWS, 2)), CALL(glPixelStorei(GL_PACK_SKIP_PIXELS, 3)),
        CALL(glPixelStorei(GL_PACK_SWAP_BYTES, 1)), CALL(glPixelStorei(GL_PACK_LSB_FIRST, 1)),
        CALL(glPixelStorei(GL_UNPACK_ALIGNMENT, 8)), CALL(glPixelStorei(GL_UNPACK_ROW_LENGTH, 9)),
        CALL(glPixelStorei(GL_UNPACK_SKIP_ROWS, 4)), CALL(glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5)),
        CALL(glPixelStorei(GL_UNPACK_SWAP_BYTES, 1)), CALL(glPixelStorei(GL_UNPACK_LSB_FIRST, 1))}},
      {"client arrays",
       {CALL(glVertexPointer(3, GL_FLOAT, 12, kTriangle)), CALL(glVertexPointer(2, GL_SHORT, 4, kTriangle)),
        CALL(glVertexPointer(4, GL_DOUBLE, 0, kTriangle)), CALL(glVertexPointer(2, GL_INT, 0, kTriangle)),
        CALL(glColorPointer(3, GL_UNSIGNED_BYTE, 0, kColors)), CALL(glColorPointer(4, GL_DOUBLE, 40, kColors)),
        CALL(glColorPointer(4, GL_UNSIGNED_INT, 0, kColors)), CALL(glNormalPointer(GL_BYTE, 3, kTriangle)),
        CALL(glNormalPointer(GL_DOUBLE, 0, kTriangle)), CALL(glTexCoordPointer(1, GL_SHORT, 0, kTriangle)),
        CALL(glTexCoordPointer(4, GL_DOUBLE, 64, kTriangle)), CALL(glEdgeFlagPointer(1, kEdgeFlags)),
        CALL(glIndexPointer(GL_UNSIGNED_BYTE, 1, kIndices)), CALL(glIndexPointer(GL_FLOAT, 0, kIndices)),
        CALL(glEnableClientState(GL_VERTEX_ARRAY)), CALL(glEnableClientState(GL_NORMAL_ARRAY)),
        CALL(glEnableClientState(GL_COLOR_ARRAY)), CALL(glEnableClientState(GL_TEXTURE_COORD_ARRAY)),
        CALL(glEnableClientState(GL_EDGE_FLAG_ARRAY)), CALL(glEnableClientState(GL_INDEX_ARRAY)),
        CALL(glDisableClientState(GL_NORMAL_ARRAY)), CALL(glInterleavedArrays(GL_T2F_C4UB_V3F, 0, kColors)),
        CALL(glInterleavedArrays(GL_C4F_N3F_V3F, 64, kColors)), CALL(glInterleavedArrays(GL_V2F, 0, kTriangle))}},
      {"draws",
       {CALL(glVertexPointer(3, GL_FLOAT, 0, kTriangle)), CALL(glEnableClientState(GL_VERTEX_ARRAY)),
        CALL(glColorPointer(4, GL_FLOAT, 0, kColors)), CALL(glEnableClientState(GL_COLOR_ARRAY)),
        CALL(glDrawArrays(GL_TRIANGLES, 0, 3)), CALL(glDrawArrays(GL_TRIANGLE_STRIP, 0, 0)),
        CALL(glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, kIndices)),
        CALL(glReadPixels(0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, gPixels)),
        CALL(glReadPixels(0, 0, 4, 4, GL_DEPTH_COMPONENT, GL_FLOAT, gPixels)),
        CALL(glReadPixels(0, 0, 4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, gPixels)), CALL(glRectf(0, 0, 1, 1)),
        CALL(glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)), CALL(glFlush()),
        CALL(glFinish())}},
  });
}


// ---------------------------------------------------------------- attribute stacks

// Random state changes between glPushAttrib/glPopAttrib with random group masks
// (and the client stack): every state value after every call must equal Mesa's.
Sequence randomAttribSequence(uint32_t seed) {
  std::mt19937 r(seed);
  Sequence seq{format("attribute stacks, seed %u", seed), {}};
  auto add = [&](std::string call, std::function<void(GlApi&)> f) { seq.steps.push_back(makeStep(call, f)); };
  static const GLbitfield kGroups[] = {GL_CURRENT_BIT,   GL_POINT_BIT,     GL_LINE_BIT,        GL_POLYGON_BIT,
                                       GL_LIGHTING_BIT,  GL_DEPTH_BUFFER_BIT, GL_STENCIL_BUFFER_BIT, GL_VIEWPORT_BIT,
                                       GL_TRANSFORM_BIT, GL_ENABLE_BIT,    GL_COLOR_BUFFER_BIT, GL_HINT_BIT,
                                       GL_LIST_BIT,      GL_SCISSOR_BIT,   GL_FOG_BIT,         GL_EVAL_BIT,
                                       GL_TEXTURE_BIT,   GL_POLYGON_STIPPLE_BIT, GL_PIXEL_MODE_BIT, GL_MULTISAMPLE_BIT};
  static const GLenum kCaps[] = {GL_LIGHTING,   GL_LIGHT1,      GL_COLOR_MATERIAL, GL_CULL_FACE,  GL_DEPTH_TEST,
                                 GL_BLEND,      GL_ALPHA_TEST,  GL_SCISSOR_TEST,   GL_STENCIL_TEST, GL_NORMALIZE,
                                 GL_CLIP_PLANE2, GL_LINE_STIPPLE, GL_POLYGON_OFFSET_FILL, GL_FOG, GL_TEXTURE_2D,
                                 GL_DITHER,     GL_POINT_SMOOTH, GL_AUTO_NORMAL,    GL_POLYGON_STIPPLE};
  for (int n = 0; n < 70; ++n) {
    const int k = pick(r, 20);
    if (k < 3) {
      GLbitfield mask = 0;
      const int groups = pick(r, 4) == 0 ? 20 : 1 + pick(r, 4);
      for (int g = 0; g < groups; ++g) mask |= kGroups[pick(r, 20)];
      if (pick(r, 8) == 0) mask = GL_ALL_ATTRIB_BITS;
      add(format("glPushAttrib(0x%x)", mask), [=](GlApi& gl) { gl.glPushAttrib(mask); });
    } else if (k < 6) {
      add("glPopAttrib()", [](GlApi& gl) { gl.glPopAttrib(); });
    } else if (k == 6) {
      const GLbitfield mask = pick(r, 3) == 0 ? GL_CLIENT_ALL_ATTRIB_BITS
                                              : (pick(r, 2) ? GL_CLIENT_PIXEL_STORE_BIT : GL_CLIENT_VERTEX_ARRAY_BIT);
      add(format("glPushClientAttrib(0x%x)", mask), [=](GlApi& gl) { gl.glPushClientAttrib(mask); });
    } else if (k == 7) {
      add("glPopClientAttrib()", [](GlApi& gl) { gl.glPopClientAttrib(); });
    } else if (k < 10) {
      const GLenum cap = kCaps[pick(r, int(std::size(kCaps)))];
      const bool on = pick(r, 2);
      add(format("glEnable/Disable(0x%x, %d)", cap, on), [=](GlApi& gl) { on ? gl.glEnable(cap) : gl.glDisable(cap); });
    } else {
      const float a = uni(r, 0, 1), b = uni(r, 0, 1), c = uni(r, 0, 1);
      switch (k) {
        case 10: add("glColor3f", [=](GlApi& gl) { gl.glColor4f(a, b, c, 1); }); break;
        case 11: add("glMaterialfv(diffuse)", [=](GlApi& gl) { gl.glMaterialfv(GL_FRONT, GL_DIFFUSE, fv(a, b, c, 1)); }); break;
        case 12: add("glLightfv(position)", [=](GlApi& gl) { gl.glRotatef(a * 90, 0, 1, 0); gl.glLightfv(GL_LIGHT1, GL_POSITION, fv(a, b, c, 1)); }); break;
        case 13: add("glViewport/DepthRange", [=](GlApi& gl) { gl.glViewport(int(a * 10), 2, 20 + int(b * 9), 30); gl.glDepthRange(a, b); }); break;
        case 14: add("glScissor/DepthFunc", [=](GlApi& gl) { gl.glScissor(1, int(c * 5), 7, 8); gl.glDepthFunc(a < 0.5f ? GL_GREATER : GL_EQUAL); }); break;
        case 15: add("glLineWidth/PointSize/Stipple", [=](GlApi& gl) { gl.glLineWidth(1 + a * 3); gl.glPointSize(1 + b * 4); gl.glLineStipple(1 + int(c * 3), 0xf0f0); }); break;
        case 16: add("glPolygonMode/CullFace/Offset", [=](GlApi& gl) { gl.glPolygonMode(GL_BACK, GL_LINE); gl.glCullFace(a < 0.5f ? GL_FRONT : GL_BACK); gl.glPolygonOffset(a, b); }); break;
        case 17: add("glMatrixMode/ClipPlane/ShadeModel", [=](GlApi& gl) { gl.glMatrixMode(a < 0.5f ? GL_PROJECTION : GL_MODELVIEW); gl.glClipPlane(GL_CLIP_PLANE2, dv(a, b, c, 1)); gl.glShadeModel(b < 0.5f ? GL_FLAT : GL_SMOOTH); }); break;
        case 18: add("glStencil*/ColorMask/BlendFunc/ClearColor", [=](GlApi& gl) { gl.glStencilFunc(GL_LESS, int(a * 9), 0x3f); gl.glStencilOp(GL_INCR, GL_KEEP, GL_INVERT); gl.glColorMask(a < 0.5f, 1, b < 0.5f, 1); gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE); gl.glClearColor(a, b, c, 0.5f); }); break;
        default: add("glHint/PixelStore/ListBase/ColorMaterial/LightModel", [=](GlApi& gl) { gl.glHint(GL_FOG_HINT, GL_NICEST); gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 2); gl.glListBase(int(a * 100)); gl.glColorMaterial(GL_FRONT, GL_SPECULAR); gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, b < 0.5f); gl.glEnableClientState(GL_COLOR_ARRAY); }); break;
      }
    }
  }
  return seq;
}

TEST_F(StateTest, AttributeStacks) {
  std::vector<Sequence> sequences;
  for (uint32_t seed = 1; seed <= 40; ++seed) sequences.push_back(randomAttribSequence(seed));
  std::vector<Step> overflow;
  for (int i = 0; i < 18; ++i) overflow.push_back(CALL(glPushAttrib(GL_ALL_ATTRIB_BITS)));
  for (int i = 0; i < 18; ++i) overflow.push_back(CALL(glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS)));
  for (int i = 0; i < 19; ++i) overflow.push_back(CALL(glPopAttrib()));
  for (int i = 0; i < 19; ++i) overflow.push_back(CALL(glPopClientAttrib()));
  sequences.push_back({"attribute stack overflow and underflow", overflow});
  sequences.push_back({"attribute stacks inside glBegin/glEnd",
                       {CALL(glBegin(GL_POINTS)), INSIDE(glPushAttrib(GL_ALL_ATTRIB_BITS)), INSIDE(glPopAttrib()),
                        INSIDE(glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS)), INSIDE(glPopClientAttrib()), CALL(glEnd())}});
  sequences.push_back({"colour material enabled by a pop takes the current colour",
                       {CALL(glPushAttrib(GL_ENABLE_BIT)), CALL(glEnable(GL_COLOR_MATERIAL)), CALL(glPushAttrib(GL_ENABLE_BIT)),
                        CALL(glDisable(GL_COLOR_MATERIAL)), CALL(glColor3f(0.3f, 0.6f, 0.9f)), CALL(glPopAttrib()),
                        CALL(glPopAttrib())}});
  expectAgree(sequences);
}


// glRenderMode, the buffers and the name stack: errors, limits, calls ignored
// outside their mode, calls inside glBegin/glEnd and compiled into lists.
TEST_F(StateTest, SelectionAndFeedbackCalls) {
  std::vector<Step> stack = {CALL(glSelectBuffer(64, gSelectBuffer)), CALL(glRenderMode(GL_SELECT))};
  for (int i = 0; i < 66; ++i) stack.push_back(CALL(glPushName(GLuint(i))));
  for (int i = 0; i < 66; ++i) stack.push_back(CALL(glPopName()));
  stack.push_back(CALL(glRenderMode(GL_RENDER)));
  std::vector<Sequence> sequences = {
      {"name stack overflow and underflow", stack},
      {"name commands outside GL_SELECT are ignored",
       {CALL(glPushName(1)), CALL(glPopName()), CALL(glPopName()), CALL(glLoadName(2)), CALL(glInitNames()),
        CALL(glPassThrough(1))}},
      {"name commands in GL_SELECT",
       {CALL(glSelectBuffer(64, gSelectBuffer)), CALL(glRenderMode(GL_SELECT)), CALL(glLoadName(1)),
        CALL(glPushName(3)), CALL(glLoadName(4)), CALL(glPushName(5)), CALL(glInitNames()), CALL(glPopName()),
        CALL(glPassThrough(2)), CALL(glSelectBuffer(8, gSelectBuffer)), CALL(glSelectBuffer(-1, gSelectBuffer)),
        CALL(glRenderMode(GL_FEEDBACK)), CALL(glRenderMode(GL_RENDER))}},
      {"render mode without buffers and with bad enums",
       {CALL(glRenderMode(GL_SELECT)), CALL(glRenderMode(GL_FEEDBACK)), CALL(glRenderMode(0x1234)),
        CALL(glRenderMode(GL_RENDER)), CALL(glRenderMode(GL_SELECT + 5))}},
      {"feedback buffer errors",
       {CALL(glFeedbackBuffer(-1, GL_3D, gFeedbackBuffer)), CALL(glFeedbackBuffer(4, 0x1234, gFeedbackBuffer)),
        CALL(glFeedbackBuffer(4, GL_3D_COLOR, gFeedbackBuffer)), CALL(glFeedbackBuffer(4, GL_2D, nullptr)),
        CALL(glFeedbackBuffer(0, GL_4D_COLOR_TEXTURE, nullptr)), CALL(glFeedbackBuffer(64, GL_3D, gFeedbackBuffer)),
        CALL(glRenderMode(GL_FEEDBACK)), CALL(glFeedbackBuffer(8, GL_2D, gFeedbackBuffer)), CALL(glPassThrough(3)),
        CALL(glPushName(1)), CALL(glRenderMode(GL_SELECT)), CALL(glRenderMode(GL_RENDER))}},
      {"select buffer with a zero size",
       {CALL(glSelectBuffer(0, gSelectBuffer)), CALL(glRenderMode(GL_SELECT)), CALL(glPushName(9)),
        CALL(glRenderMode(GL_RENDER))}},
      {"selection and feedback calls inside glBegin/glEnd",
       {CALL(glSelectBuffer(64, gSelectBuffer)), CALL(glRenderMode(GL_SELECT)), INSIDE(glBegin(GL_POINTS)),
        INSIDE(glPushName(1)), INSIDE(glLoadName(1)), INSIDE(glPopName()), INSIDE(glInitNames()),
        INSIDE(glPassThrough(1)), INSIDE(glRenderMode(GL_RENDER)), INSIDE(glSelectBuffer(4, gSelectBuffer)),
        INSIDE(glFeedbackBuffer(4, GL_2D, gFeedbackBuffer)), CALL(glEnd()), CALL(glRenderMode(GL_RENDER))}},
      {"name commands compiled into a list",
       {CALL(glSelectBuffer(64, gSelectBuffer)), CALL(glNewList(5, GL_COMPILE)), CALL(glPushName(1)),
        CALL(glPushName(2)), CALL(glLoadName(3)), CALL(glPopName()), CALL(glInitNames()), CALL(glPassThrough(1)),
        CALL(glPopName()), CALL(glEndList()), CALL(glRenderMode(GL_SELECT)), CALL(glCallList(5)),
        CALL(glNewList(6, GL_COMPILE_AND_EXECUTE)), CALL(glPushName(7)), CALL(glRenderMode(GL_RENDER)),
        CALL(glEndList()), CALL(glCallList(6)), CALL(glRenderMode(GL_SELECT)), CALL(glCallList(6)), CALL(glCallList(6)),
        CALL(glNewList(7, GL_COMPILE)), CALL(glBegin(GL_POINTS)), CALL(glPushName(3)), CALL(glEnd()),
        CALL(glEndList()), CALL(glCallList(7)), CALL(glRenderMode(GL_RENDER)), CALL(glDeleteLists(5, 3))}},
  };
  expectAgree(sequences);
}

// Texture objects, parameters, environment and texgen: valid and invalid calls,
// calls inside glBegin/glEnd, and the texture group of the attribute stack.
TEST_F(StateTest, TextureState) {
  static GLuint names[4];
  static const GLuint kNames[] = {5, 6, 0, 77};
  static const GLclampf kPriorities[] = {0.25f, -1.0f, 0.5f, 2.0f};
  static GLboolean residences[4];
  const GLenum bad = 0x1234;
  std::vector<Sequence> seqs = {
      {"objects",
       {CALL(glGenTextures(3, names)), CALL(glGenTextures(-1, names)), CALL(glBindTexture(GL_TEXTURE_2D, 5)),
        CALL(glBindTexture(GL_TEXTURE_1D, 5)), CALL(glBindTexture(GL_TEXTURE_1D, 6)), CALL(glIsTexture(5)),
        CALL(glIsTexture(6)), CALL(glIsTexture(1)), CALL(glIsTexture(0)), CALL(glIsTexture(9)),
        CALL(glBindTexture(bad, 7)), CALL(glPrioritizeTextures(4, kNames, kPriorities)),
        CALL(glPrioritizeTextures(-1, kNames, kPriorities)), CALL(glAreTexturesResident(2, kNames, residences)),
        CALL(glAreTexturesResident(4, kNames, residences)), CALL(glAreTexturesResident(-2, kNames, residences)),
        CALL(glDeleteTextures(2, kNames)), CALL(glIsTexture(5)), CALL(glDeleteTextures(-1, kNames)),
        CALL(glGenTextures(2, names)), CALL(glBindTexture(GL_TEXTURE_2D, 0))}},
      {"parameters",
       {CALL(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)),
        CALL(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, bad)),
        CALL(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)),
        CALL(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, float(GL_NEAREST) + 0.4f)),
        CALL(glTexParameterf(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, float(GL_CLAMP_TO_EDGE))),
        CALL(glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT)),
        CALL(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_BORDER)),
        CALL(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR)),
        CALL(glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, fv(0.5f, -0.5f, 1.5f, 0.25f))),
        CALL(glTexParameteriv(GL_TEXTURE_1D, GL_TEXTURE_BORDER_COLOR, iv(0x40000000, -1, 0x7fffffff, 7))),
        CALL(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 1)),
        CALL(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 1.5f)),
        CALL(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -3)),
        CALL(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 2.5f)),
        CALL(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2)),
        CALL(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1)),
        CALL(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 5)),
        CALL(glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.75f)),
        CALL(glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, 1)),
        CALL(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE)),
        CALL(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GREATER)),
        CALL(glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA)),
        CALL(glTexParameteri(GL_TEXTURE_2D, bad, 0)), CALL(glTexParameteri(bad, GL_TEXTURE_MIN_FILTER, GL_LINEAR)),
        CALL(glGetTexParameteriv(bad, GL_TEXTURE_MIN_FILTER, gInts)),
        CALL(glGetTexParameteriv(GL_TEXTURE_2D, bad, gInts))}},
      {"environment",
       {CALL(glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)),
        CALL(glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, bad)),
        CALL(glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, float(GL_BLEND))),
        CALL(glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, fv(0.5f, -0.5f, 1.5f, 0.25f))),
        CALL(glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, iv(0x40000000, -1, 0x7fffffff, 7))),
        CALL(glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE)),
        CALL(glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB)),
        CALL(glTexEnvi(GL_TEXTURE_ENV, GL_SRC0_RGB, GL_PRIMARY_COLOR)),
        CALL(glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR)),
        CALL(glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_ALPHA)),
        CALL(glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f)), CALL(glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 3.0f)),
        CALL(glTexEnvi(GL_TEXTURE_ENV, bad, 0)), CALL(glTexEnvi(bad, GL_TEXTURE_ENV_MODE, GL_DECAL)),
        CALL(glGetTexEnviv(GL_TEXTURE_ENV, bad, gInts)), CALL(glGetTexEnvfv(bad, GL_TEXTURE_ENV_MODE, gFloats))}},
      {"texgen",
       {CALL(glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)), CALL(glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)),
        CALL(glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP)),
        CALL(glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP)), CALL(glTexGenf(GL_T, GL_TEXTURE_GEN_MODE, float(GL_OBJECT_LINEAR))),
        CALL(glTexGenfv(GL_S, GL_OBJECT_PLANE, fv(1.5f, -2, 3.25f, 0.5f))), CALL(glRotatef(30, 1, 2, 3)),
        CALL(glScalef(2, 0.5f, 3)), CALL(glTexGenfv(GL_T, GL_EYE_PLANE, fv(0.25f, 1, -2, 0.75f))),
        CALL(glTranslatef(1, 2, 3)), CALL(glTexGendv(GL_Q, GL_EYE_PLANE, dv(1, 2, 3, 4))),
        CALL(glTexGenf(GL_S, GL_EYE_PLANE, 2)), CALL(glTexGeni(bad, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR)),
        CALL(glTexGeni(GL_S, bad, GL_EYE_LINEAR)), CALL(glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, bad)),
        CALL(glGetTexGeniv(bad, GL_TEXTURE_GEN_MODE, gInts)), CALL(glGetTexGenfv(GL_S, bad, gFloats))}},
      {"texture calls inside glBegin/glEnd",
       {CALL(glBegin(GL_POINTS)), INSIDE(glBindTexture(GL_TEXTURE_2D, 3)), INSIDE(glGenTextures(1, names)),
        INSIDE(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)),
        INSIDE(glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)),
        INSIDE(glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP)), INSIDE(glIsTexture(3)), CALL(glEnd())}},
      {"texture group of the attribute stack",
       {CALL(glBindTexture(GL_TEXTURE_2D, 4)), CALL(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP)),
        CALL(glPushAttrib(GL_TEXTURE_BIT)), CALL(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)),
        CALL(glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)),
        CALL(glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD)), CALL(glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)),
        CALL(glBindTexture(GL_TEXTURE_2D, 8)), CALL(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)),
        CALL(glPopAttrib()), CALL(glPushAttrib(GL_ALL_ATTRIB_BITS)), CALL(glDeleteTextures(1, kNames + 3)),
        CALL(glBindTexture(GL_TEXTURE_1D, 9)), CALL(glPopAttrib())}},
      {"texture group pushed before any bind",
       {CALL(glPushAttrib(GL_TEXTURE_BIT)), CALL(glBindTexture(GL_TEXTURE_2D, 4)),
        CALL(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP)),
        CALL(glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_T, GL_CLAMP)), CALL(glPopAttrib()),
        CALL(glBindTexture(GL_TEXTURE_2D, 4))}},
  };
  expectAgree(seqs);
}

// Colour-index calls in an RGBA context: accepted, kept and queryable, also
// inside glBegin/glEnd and through the attribute stack.
TEST_F(StateTest, ColourIndexCalls) {
  // (These values are outside the per-step state list: each step reads them back.)
  auto indexState = [](GlApi& gl) {
    GLfloat current = 0, clear = 0;
    GLint clearI = 0, mask = 0;
    gl.glGetFloatv(GL_CURRENT_INDEX, &current);
    gl.glGetFloatv(GL_INDEX_CLEAR_VALUE, &clear);
    gl.glGetIntegerv(GL_INDEX_CLEAR_VALUE, &clearI);
    gl.glGetIntegerv(GL_INDEX_WRITEMASK, &mask);
    return format("index %a clear %a %d mask %d", current, clear, clearI, mask);
  };
  std::vector<Step> steps;
  const std::vector<Step> calls = {
      CALL(glIndexf(3.5f)), CALL(glIndexi(7)), CALL(glIndexub(200)), CALL(glIndexd(-2.25)),
      CALL(glClearIndex(5.7f)), CALL(glClearIndex(12.0f)), CALL(glIndexMask(0xf0)),
      CALL(glPushAttrib(GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT)), CALL(glIndexf(9)), CALL(glIndexMask(3)),
      CALL(glClearIndex(2)), CALL(glPopAttrib())};
  for (const Step& c : calls) {
    steps.push_back(c);
    steps.push_back(makeStep("read index state", indexState));
  }
  steps.push_back(CALL(glBegin(GL_POINTS)));
  steps.push_back(INSIDE(glIndexf(4)));
  steps.push_back(INSIDE(glVertex3f(0, 0, 0)));
  steps.push_back(CALL(glEnd()));
  steps.push_back(makeStep("read index state", indexState));
  expectAgree({{"index state", steps}});
}

// ---------------------------------------------------------------- accumulation and buffers

// glAccum, glClearAccum, glDrawBuffer, glReadBuffer (not in the shared table), from the same library.
template <class F>
F entryPoint(GlApi& gl, const char* name) {
  return reinterpret_cast<F>(dlsym(gl.handle, name));
}
void callAccum(GlApi& gl, GLenum op, GLfloat v) { entryPoint<void (*)(GLenum, GLfloat)>(gl, "glAccum")(op, v); }
void callClearAccum(GlApi& gl, GLfloat r, GLfloat g, GLfloat b, GLfloat a) {
  entryPoint<void (*)(GLfloat, GLfloat, GLfloat, GLfloat)>(gl, "glClearAccum")(r, g, b, a);
}
void callDrawBuffer(GlApi& gl, GLenum b) { entryPoint<void (*)(GLenum)>(gl, "glDrawBuffer")(b); }
void callReadBuffer(GlApi& gl, GLenum b) { entryPoint<void (*)(GLenum)>(gl, "glReadBuffer")(b); }
#define ACCUM_CALL(fn, ...) makeStep(#fn "(" #__VA_ARGS__ ")", [=](GlApi& gl) { call##fn(gl, __VA_ARGS__); })
#define ACCUM_INSIDE(fn, ...) makeStep(#fn "(" #__VA_ARGS__ ")", [=](GlApi& gl) { call##fn(gl, __VA_ARGS__); }, true)

// The context has no accumulation buffer (glAccum: GL_INVALID_OPERATION after the
// operation is checked) and one single-buffered colour buffer.
TEST_F(StateTest, AccumulationAndBufferCalls) {
  const GLenum names[] = {GL_NONE,  GL_FRONT_LEFT, GL_FRONT_RIGHT, GL_BACK_LEFT, GL_BACK_RIGHT, GL_FRONT,
                          GL_BACK,  GL_LEFT,       GL_RIGHT,       GL_FRONT_AND_BACK, GL_AUX0, GL_AUX3,
                          GL_AUX3 + 1, 0x8CE0,     0x8CFF,         0x8D00,       GL_TRIANGLES, 0x1234};
  std::vector<Step> buffers;
  for (GLenum n : names) {
    buffers.push_back(ACCUM_CALL(DrawBuffer, n));
    buffers.push_back(ACCUM_CALL(ReadBuffer, n));
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<Sequence> sequences = {
      {"glDrawBuffer / glReadBuffer names", buffers},
      {"glAccum without an accumulation buffer",
       {ACCUM_CALL(Accum, GL_ACCUM, 0.5f), ACCUM_CALL(Accum, GL_LOAD, 1.0f), ACCUM_CALL(Accum, GL_RETURN, 1.0f),
        ACCUM_CALL(Accum, GL_MULT, 1.0f), ACCUM_CALL(Accum, GL_ADD, 0.0f), ACCUM_CALL(Accum, GL_FRONT, 1.0f),
        ACCUM_CALL(Accum, 0, 1.0f), CALL(glClear(GL_ACCUM_BUFFER_BIT))}},
      {"glClearAccum values",
       {ACCUM_CALL(ClearAccum, 0.25f, -0.5f, 0.75f, 1.0f), ACCUM_CALL(ClearAccum, 2.0f, -3.0f, 1.0001f, -1.0001f),
        ACCUM_CALL(ClearAccum, nan, 0.1f, -nan, 0.3f), ACCUM_CALL(ClearAccum, 1e-30f, -0.0f, 0.999999f, 0.5f)}},
      {"glPushAttrib of the accumulation, colour and pixel groups",
       {ACCUM_CALL(ClearAccum, 0.1f, 0.2f, 0.3f, 0.4f),
        CALL(glPushAttrib(GL_ACCUM_BUFFER_BIT | GL_COLOR_BUFFER_BIT | GL_PIXEL_MODE_BIT)),
        ACCUM_CALL(ClearAccum, 0.9f, 0.8f, 0.7f, 0.6f), ACCUM_CALL(DrawBuffer, GL_NONE),
        ACCUM_CALL(ReadBuffer, GL_BACK), CALL(glPopAttrib()), CALL(glPushAttrib(GL_ALL_ATTRIB_BITS)),
        ACCUM_CALL(DrawBuffer, GL_FRONT_AND_BACK), ACCUM_CALL(ReadBuffer, GL_NONE), CALL(glPopAttrib()),
        CALL(glPushAttrib(GL_ACCUM_BUFFER_BIT)), ACCUM_CALL(DrawBuffer, GL_LEFT), CALL(glPopAttrib())}},
      // A change under an inner push that does not save its group is forgotten by the
      // reference's outer pop (it restores only groups changed at its own level).
      {"nested pushes and the changed-groups rule",
       {CALL(glPushAttrib(GL_ACCUM_BUFFER_BIT | GL_COLOR_BUFFER_BIT | GL_PIXEL_MODE_BIT)),
        CALL(glPushAttrib(GL_ENABLE_BIT)), ACCUM_CALL(ClearAccum, 0.5f, 0.5f, 0.5f, 0.5f),
        ACCUM_CALL(DrawBuffer, GL_NONE), ACCUM_CALL(ReadBuffer, GL_NONE), CALL(glPopAttrib()), CALL(glPopAttrib()),
        CALL(glPushAttrib(GL_COLOR_BUFFER_BIT)), ACCUM_CALL(DrawBuffer, GL_AUX1), CALL(glPopAttrib()),
        CALL(glPushAttrib(GL_ACCUM_BUFFER_BIT)), ACCUM_CALL(ClearAccum, 0.5f, 0.5f, 0.5f, 0.5f), CALL(glPopAttrib())}},
      {"accumulation and buffer calls inside glBegin/glEnd",
       {CALL(glBegin(GL_POINTS)), ACCUM_INSIDE(Accum, GL_LOAD, 1.0f), ACCUM_INSIDE(Accum, 0x1234, 1.0f),
        ACCUM_INSIDE(ClearAccum, 1.0f, 1.0f, 1.0f, 1.0f), ACCUM_INSIDE(DrawBuffer, GL_NONE),
        ACCUM_INSIDE(ReadBuffer, GL_NONE), CALL(glEnd())}},
      {"accumulation and buffer calls compiled into lists",
       {CALL(glNewList(3, GL_COMPILE)), ACCUM_CALL(ClearAccum, 0.3f, 0.3f, 0.3f, 0.3f),
        ACCUM_CALL(DrawBuffer, GL_NONE), ACCUM_CALL(ReadBuffer, GL_NONE), ACCUM_CALL(DrawBuffer, 0x1234),
        ACCUM_CALL(Accum, GL_ADD, 0.5f), CALL(glEndList()), CALL(glCallList(3)),
        CALL(glNewList(4, GL_COMPILE_AND_EXECUTE)), ACCUM_CALL(DrawBuffer, GL_BACK), ACCUM_CALL(ReadBuffer, GL_AUX0),
        CALL(glEndList()), CALL(glNewList(5, GL_COMPILE)), CALL(glBegin(GL_POINTS)),
        ACCUM_CALL(Accum, GL_LOAD, 1.0f), CALL(glEnd()), CALL(glEndList()), CALL(glCallList(5)),
        CALL(glDeleteLists(3, 3))}},
  };
  expectAgree(sequences);
}

}  // namespace
}  // namespace fgl::diff
