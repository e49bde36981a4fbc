// The byte encoding of fuzz_gl_calls inputs, shared by the fuzzer (decoding) and
// make_corpus (encoding the hand-made seeds).
//
// An input is: one options byte (context set-up), then a sequence of commands.
// A command is one opcode byte (taken modulo kOpCount) followed by its
// arguments. Every argument is read with a "selector" byte first, so a short
// input can reach the interesting values (NaN, ±Inf, denormals, INT_MIN, ...)
// and a longer one can spell any raw value. Reading past the end yields zeros:
// every input is valid.
#pragma once

#include <GL/gl.h>

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace fglfuzz {

// ------------------------------------------------------------------ commands
enum Op : uint8_t {
  kEnable, kDisable, kIsEnabled,
  kBegin, kEnd, kVertex, kColor, kNormal, kTexCoord, kEdgeFlag, kRect, kBurst,
  kMatrixMode, kLoadIdentity, kLoadMatrix, kMultMatrix, kTranslate, kRotate, kScale, kFrustum, kOrtho, kPush, kPop,
  kViewport, kDepthRange, kClipPlane, kGetClipPlane,
  kLight, kLightModel, kMaterial, kColorMaterial, kShadeModel, kGetLight, kGetMaterial,
  kCullFace, kFrontFace, kPolygonMode, kPolygonOffset, kLineWidth, kLineStipple, kPointSize, kHint,
  kScissor, kDepthFunc, kDepthMask, kClearDepth, kClearColor, kClearStencil, kColorMask, kAlphaFunc, kBlendFunc,
  kStencilFunc, kStencilOp, kStencilMask, kClear,
  kPixelStore, kReadPixels,
  kArrayPointer, kInterleaved, kClientState, kArrayElement, kDrawArrays, kDrawElements, kGetPointer, kArenaWrite,
  kGet, kGetError, kGetString, kFlush,
  kResize, kReleaseCurrent, kRecreate,
  kOpCount
};

// ------------------------------------------------------------------ value tables
inline const float kFloats[] = {
    0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 2.0f, -2.0f, 0.25f,
    std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::quiet_NaN(),
    std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
    std::numeric_limits<float>::min(), -std::numeric_limits<float>::min(),
    std::numeric_limits<float>::denorm_min(), 1e-40f /* denormal */,
    std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(),
    1e30f, -1e30f, 1e-30f, -1e-30f, 1e10f, -1e10f,
    90.0f, 180.0f, 128.0f, 128.0001f, 90.0001f, 255.0f, 256.0f, 1e-4f,
    0.9999999f, 1.0000001f, 16384.0f, 16385.0f, 3e9f, -3e9f, 8388608.5f, 0.49999997f,
    45.0f, 10.0f, 100.0f, -100.0f, 1e6f, 1e20f, 7.0f, 0.1f,
};
inline constexpr int kFloatCount = sizeof(kFloats) / sizeof(kFloats[0]);

inline const double kDoubles[] = {
    1e300, -1e300, 1e-300, std::numeric_limits<double>::denorm_min(), 3.5e38, -3.5e38, 1e39, 0.1,
};
inline constexpr int kDoubleCount = sizeof(kDoubles) / sizeof(kDoubles[0]);

inline const int32_t kInts[] = {
    0, 1, -1, 2, 3, 4, 7, 8,
    16, 255, 256, 1000, 4096, 16383, 16384, 16385,
    32767, 32768, 65535, 65536, 1 << 24, std::numeric_limits<int32_t>::max(), std::numeric_limits<int32_t>::min(),
    std::numeric_limits<int32_t>::max() - 1, std::numeric_limits<int32_t>::min() + 1, -16384, -32768, -2,
    1 << 30, -(1 << 30), 2048, 100000,
};
inline constexpr int kIntCount = sizeof(kInts) / sizeof(kInts[0]);

// Float selectors: [0, kFloatCount) table; kSelRaw32: 4 bytes of bits;
// kSelRaw64: 8 bytes (double); kSelScaled: int8 mantissa * 2^int8; kSelDouble:
// kDoubles[next byte] (doubles only); otherwise (s - 144) / 8 in [-12, 12).
inline constexpr uint8_t kSelRaw32 = 0xF0, kSelRaw64 = 0xF1, kSelScaled = 0xF2, kSelDouble = 0xF3;
inline constexpr uint8_t kSmallFloatBase = 144;
// Int selectors: [0, kIntCount) table; kSelRaw32 raw; otherwise s - 128.
inline constexpr uint8_t kSmallIntBase = 128;
// Enum selectors: < kEnumCategoryLimit: category[s % size]; kSelGlobalEnum:
// any enum of the global table (u16 index); kSelRaw32: raw; kSelNearEnum:
// category entry + int8 delta.
inline constexpr uint8_t kEnumCategoryLimit = 0xE0, kSelGlobalEnum = 0xE1, kSelNearEnum = 0xE2;

// Enum categories (the fuzzer mostly draws a command's enum from its own category).
inline const GLenum kCaps[] = {
    GL_LIGHTING, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_CULL_FACE, GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_LINE_STIPPLE, GL_LINE_SMOOTH, GL_POINT_SMOOTH,
    GL_POLYGON_SMOOTH, GL_SCISSOR_TEST, GL_DEPTH_TEST, GL_ALPHA_TEST, GL_BLEND, GL_DITHER, GL_STENCIL_TEST,
    GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7, GL_LIGHT0 + 8,
    GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2, GL_CLIP_PLANE3, GL_CLIP_PLANE4, GL_CLIP_PLANE5,
    GL_CLIP_PLANE0 + 6, GL_CLIP_PLANE0 + 7, GL_CLIP_PLANE0 + 8, GL_FOG, GL_TEXTURE_2D, GL_VERTEX_ARRAY,
    GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY, GL_INDEX_ARRAY,
    GL_COLOR_LOGIC_OP, GL_POLYGON_STIPPLE, 0x809D /*GL_MULTISAMPLE*/, 0x8458 /*GL_COLOR_SUM*/, GL_AUTO_NORMAL,
};
inline const GLenum kPrims[] = {
    GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
    GL_QUADS, GL_QUAD_STRIP, GL_POLYGON, GL_LINES_ADJACENCY, GL_LINE_STRIP_ADJACENCY, GL_TRIANGLES_ADJACENCY,
    GL_TRIANGLE_STRIP_ADJACENCY, GL_PATCHES, 0x000F, 0xFFFFFFFFu,
};
inline const GLenum kMatrixModes[] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE, GL_COLOR};
inline const GLenum kLights[] = {GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4,
                                 GL_LIGHT5, GL_LIGHT6, GL_LIGHT7, GL_LIGHT0 + 8, GL_LIGHT0 - 1};
inline const GLenum kClipPlanes[] = {GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2, GL_CLIP_PLANE3,
                                     GL_CLIP_PLANE4, GL_CLIP_PLANE5, GL_CLIP_PLANE0 + 6, GL_CLIP_PLANE0 + 7,
                                     GL_CLIP_PLANE0 + 8, GL_CLIP_PLANE0 - 1};
inline const GLenum kLightParams[] = {
    GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF,
    GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION, GL_EMISSION, GL_SHININESS,
    GL_AMBIENT_AND_DIFFUSE, GL_COLOR_INDEXES,
};
inline const GLenum kLightModelParams[] = {GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_LOCAL_VIEWER,
                                           GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHT_MODEL_COLOR_CONTROL};
inline const GLenum kColorControl[] = {GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR};
inline const GLenum kFaces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_LEFT, GL_NONE};
inline const GLenum kShadeModels[] = {GL_FLAT, GL_SMOOTH};
inline const GLenum kFrontFaces[] = {GL_CW, GL_CCW};
inline const GLenum kPolygonModes[] = {GL_POINT, GL_LINE, GL_FILL};
inline const GLenum kHintTargets[] = {GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
                                      GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT, GL_GENERATE_MIPMAP_HINT};
inline const GLenum kHintModes[] = {GL_FASTEST, GL_NICEST, GL_DONT_CARE};
inline const GLenum kCompareFuncs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
inline const GLenum kBlendFactors[] = {
    GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA,
    GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE, GL_CONSTANT_COLOR,
    GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA,
};
inline const GLenum kStencilOps[] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};
inline const GLenum kPixelStoreParams[] = {
    GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS,
    GL_PACK_ALIGNMENT, GL_UNPACK_SWAP_BYTES, GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH, GL_PACK_IMAGE_HEIGHT,
};
inline const GLenum kPixelFormats[] = {
    GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
    GL_DEPTH_COMPONENT, GL_STENCIL_INDEX, GL_COLOR_INDEX, GL_DEPTH_STENCIL,
};
inline const GLenum kPixelTypes[] = {
    GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT,
    GL_UNSIGNED_BYTE_3_3_2, GL_UNSIGNED_BYTE_2_3_3_REV, GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_SHORT_5_6_5_REV,
    GL_UNSIGNED_SHORT_4_4_4_4, GL_UNSIGNED_SHORT_4_4_4_4_REV, GL_UNSIGNED_SHORT_5_5_5_1,
    GL_UNSIGNED_SHORT_1_5_5_5_REV, GL_UNSIGNED_INT_8_8_8_8, GL_UNSIGNED_INT_8_8_8_8_REV,
    GL_UNSIGNED_INT_10_10_10_2, GL_UNSIGNED_INT_2_10_10_10_REV, GL_BITMAP, GL_HALF_FLOAT, GL_DOUBLE,
};
inline const GLenum kArrayTypes[] = {GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT,
                                     GL_UNSIGNED_INT, GL_FLOAT, GL_DOUBLE, GL_HALF_FLOAT, GL_BGRA};
inline const GLenum kIndexTypes[] = {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
inline const GLenum kClientArrays[] = {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY,
                                       GL_EDGE_FLAG_ARRAY, GL_INDEX_ARRAY, GL_FOG_COORD_ARRAY, GL_LIGHTING};
inline const GLenum kInterleavedFormats[] = {
    GL_V2F, GL_V3F, GL_C4UB_V2F, GL_C4UB_V3F, GL_C3F_V3F, GL_N3F_V3F, GL_C4F_N3F_V3F, GL_T2F_V3F, GL_T4F_V4F,
    GL_T2F_C4UB_V3F, GL_T2F_C3F_V3F, GL_T2F_N3F_V3F, GL_T2F_C4F_N3F_V3F, GL_T4F_C4F_N3F_V4F, GL_T4F_C4F_N3F_V4F + 1,
};
inline const GLenum kPointerNames[] = {
    GL_VERTEX_ARRAY_POINTER, GL_NORMAL_ARRAY_POINTER, GL_COLOR_ARRAY_POINTER, GL_TEXTURE_COORD_ARRAY_POINTER,
    GL_EDGE_FLAG_ARRAY_POINTER, GL_INDEX_ARRAY_POINTER, GL_FEEDBACK_BUFFER_POINTER,
};
inline const GLenum kStrings[] = {GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS, 0x8B8C /*GLSL version*/};
// glGet pnames (with the caps above also valid).
inline const GLenum kQueries[] = {
    GL_MATRIX_MODE, GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX, GL_MODELVIEW_STACK_DEPTH,
    GL_PROJECTION_STACK_DEPTH, GL_TEXTURE_STACK_DEPTH, GL_MAX_MODELVIEW_STACK_DEPTH, GL_VIEWPORT, GL_DEPTH_RANGE,
    GL_ALIASED_POINT_SIZE_RANGE, GL_ALIASED_LINE_WIDTH_RANGE, GL_MAX_VIEWPORT_DIMS, GL_BLEND_COLOR,
    GL_CURRENT_COLOR, GL_CURRENT_SECONDARY_COLOR, GL_CURRENT_NORMAL, GL_CURRENT_TEXTURE_COORDS, GL_EDGE_FLAG,
    GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_COLOR_CONTROL, GL_COLOR_MATERIAL_FACE, GL_COLOR_MATERIAL_PARAMETER,
    GL_SHADE_MODEL, GL_CULL_FACE_MODE, GL_FRONT_FACE, GL_POLYGON_MODE, GL_POLYGON_OFFSET_FACTOR,
    GL_POLYGON_OFFSET_UNITS, GL_LINE_WIDTH, GL_LINE_WIDTH_RANGE, GL_LINE_STIPPLE_PATTERN, GL_LINE_STIPPLE_REPEAT,
    GL_POINT_SIZE, GL_POINT_SIZE_RANGE, GL_SCISSOR_BOX, GL_DEPTH_FUNC, GL_DEPTH_WRITEMASK, GL_DEPTH_CLEAR_VALUE,
    GL_ALPHA_TEST_FUNC, GL_ALPHA_TEST_REF, GL_BLEND_SRC, GL_BLEND_DST, GL_COLOR_WRITEMASK, GL_COLOR_CLEAR_VALUE,
    GL_STENCIL_FUNC, GL_STENCIL_REF, GL_STENCIL_VALUE_MASK, GL_STENCIL_WRITEMASK, GL_STENCIL_FAIL,
    GL_STENCIL_PASS_DEPTH_FAIL, GL_STENCIL_PASS_DEPTH_PASS, GL_STENCIL_CLEAR_VALUE, GL_RED_BITS, GL_DEPTH_BITS,
    GL_STENCIL_BITS, GL_SUBPIXEL_BITS, GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS,
    GL_PACK_SKIP_PIXELS, GL_PACK_SWAP_BYTES, GL_UNPACK_ALIGNMENT, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE,
    GL_VERTEX_ARRAY_STRIDE, GL_COLOR_ARRAY_SIZE, GL_NORMAL_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY_STRIDE,
    GL_EDGE_FLAG_ARRAY_STRIDE, GL_INDEX_ARRAY_TYPE, GL_PERSPECTIVE_CORRECTION_HINT, GL_FOG_HINT,
    GL_TRANSPOSE_MODELVIEW_MATRIX, GL_TRANSPOSE_PROJECTION_MATRIX, GL_MAX_LIGHTS, GL_MAX_CLIP_PLANES,
    GL_MAX_TEXTURE_SIZE, GL_MAX_ELEMENTS_VERTICES, GL_RENDER_MODE, GL_DRAW_BUFFER, GL_RGBA_MODE,
    GL_CURRENT_RASTER_POSITION, GL_FOG_COLOR, GL_ACCUM_CLEAR_VALUE,
};

template <class T, size_t N>
constexpr int countOf(const T (&)[N]) {
  return static_cast<int>(N);
}

// Number of values glGet* returns for a pname (what GL says the caller's array must hold).
inline int queryValueCount(GLenum pname) {
  switch (pname) {
    case GL_MODELVIEW_MATRIX: case GL_PROJECTION_MATRIX: case GL_TEXTURE_MATRIX: case GL_COLOR_MATRIX:
    case GL_TRANSPOSE_MODELVIEW_MATRIX: case GL_TRANSPOSE_PROJECTION_MATRIX: case GL_TRANSPOSE_TEXTURE_MATRIX:
    case GL_TRANSPOSE_COLOR_MATRIX:
      return 16;
    case GL_VIEWPORT: case GL_SCISSOR_BOX: case GL_BLEND_COLOR: case GL_CURRENT_COLOR: case GL_CURRENT_SECONDARY_COLOR:
    case GL_CURRENT_TEXTURE_COORDS: case GL_LIGHT_MODEL_AMBIENT: case GL_COLOR_WRITEMASK: case GL_COLOR_CLEAR_VALUE:
    case GL_CURRENT_RASTER_POSITION: case GL_CURRENT_RASTER_COLOR: case GL_CURRENT_RASTER_SECONDARY_COLOR:
    case GL_CURRENT_RASTER_TEXTURE_COORDS: case GL_FOG_COLOR: case GL_ACCUM_CLEAR_VALUE:
      return 4;
    case GL_CURRENT_NORMAL:
      return 3;
    case GL_DEPTH_RANGE: case GL_ALIASED_POINT_SIZE_RANGE: case GL_ALIASED_LINE_WIDTH_RANGE: case GL_MAX_VIEWPORT_DIMS:
    case GL_POLYGON_MODE: case GL_LINE_WIDTH_RANGE: case GL_POINT_SIZE_RANGE:
      return 2;
    default:
      return 1;
  }
}

// Values glLight*v / glMaterial*v read and glGetLight / glGetMaterial write for a
// pname; 4 (the most any pname takes) when the pname is not one of them.
inline int lightParamCount(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: case GL_EMISSION: case GL_AMBIENT_AND_DIFFUSE:
    case GL_LIGHT_MODEL_AMBIENT:
      return 4;
    case GL_SPOT_DIRECTION: case GL_COLOR_INDEXES:
      return 3;
    case GL_SPOT_EXPONENT: case GL_SPOT_CUTOFF: case GL_CONSTANT_ATTENUATION: case GL_LINEAR_ATTENUATION:
    case GL_QUADRATIC_ATTENUATION: case GL_SHININESS: case GL_LIGHT_MODEL_LOCAL_VIEWER: case GL_LIGHT_MODEL_TWO_SIDE:
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      return 1;
    default:
      return 4;
  }
}

// ------------------------------------------------------------------ decoding
class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : p_(data), end_(data + size) {}
  bool empty() const { return p_ >= end_; }
  size_t remaining() const { return static_cast<size_t>(end_ - p_); }

  uint8_t u8() { return p_ < end_ ? *p_++ : 0; }
  uint16_t u16() { return static_cast<uint16_t>(u8() | (u8() << 8)); }
  uint32_t u32() { return static_cast<uint32_t>(u16()) | (static_cast<uint32_t>(u16()) << 16); }
  uint64_t u64() { return static_cast<uint64_t>(u32()) | (static_cast<uint64_t>(u32()) << 32); }
  bool flag() { return (u8() & 1) != 0; }

  float f32() {
    const uint8_t s = u8();
    if (s < kFloatCount) return kFloats[s];
    if (s == kSelRaw32) return std::bit_cast<float>(u32());
    if (s == kSelRaw64) return static_cast<float>(std::bit_cast<double>(u64()));
    if (s == kSelScaled) {
      const int mant = static_cast<int8_t>(u8());
      const int exp = static_cast<int8_t>(u8());
      return std::ldexp(static_cast<float>(mant), exp);
    }
    if (s == kSelDouble) return static_cast<float>(kDoubles[u8() % kDoubleCount]);
    return (static_cast<float>(s) - kSmallFloatBase) / 8.0f;
  }
  double f64() {
    const uint8_t s = u8();
    if (s < kFloatCount) return kFloats[s];
    if (s == kSelRaw32) return std::bit_cast<float>(u32());
    if (s == kSelRaw64) return std::bit_cast<double>(u64());
    if (s == kSelScaled) {
      const int mant = static_cast<int8_t>(u8());
      const int exp = static_cast<int8_t>(u8());
      return std::ldexp(static_cast<double>(mant), exp * 8);
    }
    if (s == kSelDouble) return kDoubles[u8() % kDoubleCount];
    return (static_cast<double>(s) - kSmallFloatBase) / 8.0;
  }
  int32_t i32() {
    const uint8_t s = u8();
    if (s < kIntCount) return kInts[s];
    if (s == kSelRaw32) return static_cast<int32_t>(u32());
    return static_cast<int32_t>(s) - kSmallIntBase;
  }
  template <size_t N>
  GLenum glEnum(const GLenum (&category)[N]) {
    const uint8_t s = u8();
    if (s < kEnumCategoryLimit) return category[s % N];
    if (s == kSelGlobalEnum) return globalEnum(u16());
    if (s == kSelRaw32) return u32();
    if (s == kSelNearEnum) return category[u8() % N] + static_cast<GLenum>(static_cast<int8_t>(u8()));
    return category[s % N];
  }

 private:
  static GLenum globalEnum(uint16_t i);
  const uint8_t* p_;
  const uint8_t* end_;
};

inline GLenum Reader::globalEnum(uint16_t i) {
  static const std::vector<GLenum> all = [] {
    std::vector<GLenum> v;
    auto add = [&v](const auto& table) { v.insert(v.end(), std::begin(table), std::end(table)); };
    add(kCaps); add(kPrims); add(kClipPlanes); add(kMatrixModes); add(kLights); add(kLightParams); add(kLightModelParams);
    add(kFaces); add(kShadeModels); add(kFrontFaces); add(kPolygonModes); add(kHintTargets); add(kHintModes);
    add(kCompareFuncs); add(kBlendFactors); add(kStencilOps); add(kPixelStoreParams); add(kPixelFormats);
    add(kPixelTypes); add(kArrayTypes); add(kClientArrays); add(kInterleavedFormats); add(kPointerNames);
    add(kStrings); add(kQueries);
    return v;
  }();
  return all[i % all.size()];
}

// ------------------------------------------------------------------ encoding (seed corpus)
class Writer {
 public:
  std::vector<uint8_t> bytes;
  Writer& op(Op o) { return u8(static_cast<uint8_t>(o)); }
  Writer& u8(uint8_t v) { bytes.push_back(v); return *this; }
  Writer& u16(uint16_t v) { return u8(static_cast<uint8_t>(v)).u8(static_cast<uint8_t>(v >> 8)); }
  Writer& u32(uint32_t v) { return u16(static_cast<uint16_t>(v)).u16(static_cast<uint16_t>(v >> 16)); }
  // A float: from the table when it is there, a small multiple of 1/8 when it
  // fits, raw bits otherwise.
  Writer& f(float v) {
    for (int i = 0; i < kFloatCount; ++i)
      if (std::bit_cast<uint32_t>(kFloats[i]) == std::bit_cast<uint32_t>(v)) return u8(static_cast<uint8_t>(i));
    const float scaled = v * 8.0f + kSmallFloatBase;
    if (scaled == std::floor(scaled) && scaled >= kFloatCount && scaled < kSelRaw32)
      return u8(static_cast<uint8_t>(scaled));
    return u8(kSelRaw32).u32(std::bit_cast<uint32_t>(v));
  }
  Writer& d(double v) { return u8(kSelRaw64).u32(static_cast<uint32_t>(std::bit_cast<uint64_t>(v))).u32(static_cast<uint32_t>(std::bit_cast<uint64_t>(v) >> 32)); }
  Writer& i(int32_t v) {
    for (int k = 0; k < kIntCount; ++k)
      if (kInts[k] == v) return u8(static_cast<uint8_t>(k));
    if (v + kSmallIntBase >= kIntCount && v + kSmallIntBase < kSelRaw32) return u8(static_cast<uint8_t>(v + kSmallIntBase));
    return u8(kSelRaw32).u32(static_cast<uint32_t>(v));
  }
  // An enum of a category: its index, or raw.
  template <size_t N>
  Writer& e(const GLenum (&category)[N], GLenum v) {
    for (size_t k = 0; k < N; ++k)
      if (category[k] == v) return u8(static_cast<uint8_t>(k));
    return u8(kSelRaw32).u32(v);
  }
};

}  // namespace fglfuzz
