// Writes the hand-made seed inputs of fuzz_gl_calls, one per group of GL
// calls, in the encoding of fuzz_input.hpp:  make_fuzz_corpus tests/fuzz/corpus
// (the files are committed; rerun this after changing the encoding).
#include <cmath>
#include <initializer_list>
#include <cstdio>
#include <limits>
#include <string>

#include "fuzz_input.hpp"

using namespace fglfuzz;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr int32_t kIntMin = std::numeric_limits<int32_t>::min();

// Header: rng seed, arena size/fill, context options, width and height selectors.
// Dimension selectors index {1,2,3,4,5,7,8,15,16,17,31,32,33,48,63,64,100,128}.
Writer header(uint8_t arena = 2, uint8_t options = 0, uint8_t w = 15, uint8_t h = 15) {
  Writer s;
  s.u32(0x1234567u).u8(arena).u8(options).u8(w).u8(h);
  return s;
}

Writer& triangle(Writer& s) {
  s.op(kBegin).e(kPrims, GL_TRIANGLES);
  const float v[3][2] = {{-0.75f, -0.5f}, {0.75f, -0.25f}, {0.0f, 0.75f}};
  for (const auto& p : v) s.op(kVertex).u8(6).f(p[0]).f(p[1]);  // glVertex2f
  return s.op(kEnd);
}

// kBurst: mode, count selector, attribute bits, pattern, scale, special, every, seed.
Writer& burst(Writer& s, GLenum mode, uint8_t countSel, uint8_t attrs, uint8_t pattern, float scale = 1.0f,
              float special = 0.0f, uint8_t every = 0) {
  return s.op(kBurst).e(kPrims, mode).u8(countSel).u8(attrs).u8(pattern).f(scale).f(special).u8(every).u32(0xabcdef1u);
}

bool save(const std::string& dir, const char* name, const Writer& w) {
  const std::string path = dir + "/" + name;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(w.bytes.data(), 1, w.bytes.size(), f) == w.bytes.size();
  return std::fclose(f) == 0 && ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  bool ok = true;

  {  // Every state setter, with NaN / Inf / INT_MIN / invalid enums among the values.
    Writer s = header();
    for (GLenum cap : {GL_DEPTH_TEST, GL_BLEND, GL_ALPHA_TEST, GL_CULL_FACE, GL_STENCIL_TEST, GL_SCISSOR_TEST,
                       GL_LINE_STIPPLE, GL_POLYGON_OFFSET_FILL, GL_FOG, GL_CLIP_PLANE0 + 8, GL_LIGHT0 + 8})
      s.op(kEnable).e(kCaps, cap);
    s.op(kDisable).u8(kSelRaw32).u32(0xdeadbeef).op(kIsEnabled).e(kCaps, GL_MULTISAMPLE);
    s.op(kCullFace).e(kFaces, GL_FRONT_AND_BACK).op(kFrontFace).e(kFrontFaces, GL_CW);
    s.op(kPolygonMode).e(kFaces, GL_LEFT).e(kPolygonModes, GL_LINE);
    s.op(kPolygonOffset).f(kNaN).f(kInf).op(kLineWidth).f(-1.0f).op(kLineWidth).f(kNaN);
    burst(s, GL_LINE_LOOP, 7, 0x00, 0, 1.0f);  // NaN width draws 1 pixel wide (regression: undefined conversion)
    s.op(kPointSize).f(kNaN);
    burst(s, GL_POINTS, 7, 0x00, 0, 1.0f);     // NaN size: 1 pixel
    s.op(kLineStipple).i(kIntMin).u16(0xa5a5).op(kPointSize).f(kInf);
    s.op(kHint).e(kHintTargets, GL_FOG_HINT).e(kHintModes, GL_NICEST);
    s.op(kDepthFunc).e(kCompareFuncs, GL_GEQUAL).op(kDepthMask).u8(2).op(kClearDepth).f(kNaN);
    s.op(kClearColor).f(kInf).f(-kInf).f(kNaN).f(2.0f).op(kClearStencil).i(kIntMin);
    s.op(kColorMask).u8(0x2b).op(kAlphaFunc).e(kCompareFuncs, GL_LESS).f(kNaN);
    s.op(kBlendFunc).e(kBlendFactors, GL_SRC_ALPHA_SATURATE).e(kBlendFactors, GL_CONSTANT_ALPHA);
    s.op(kStencilFunc).e(kCompareFuncs, GL_NOTEQUAL).i(std::numeric_limits<int32_t>::max()).u32(0xffffffffu);
    s.op(kStencilOp).e(kStencilOps, GL_INCR_WRAP).e(kStencilOps, GL_INVERT).e(kStencilOps, GL_DECR);
    s.op(kStencilMask).u32(0x80000001u);
    s.op(kLightModel).u8(0).e(kLightModelParams, GL_LIGHT_MODEL_COLOR_CONTROL).u8(255).f(kNaN);
    s.op(kLightModel).u8(1).e(kLightModelParams, GL_LIGHT_MODEL_COLOR_CONTROL).u8(0).e(kColorControl, GL_SEPARATE_SPECULAR_COLOR);
    // An empty scissor box at INT_MIN (regression: the clear and the rasteriser wrapped to the whole buffer).
    s.op(kScissor).i(kIntMin).i(kIntMin).i(0).i(0).op(kClear).u8(7);
    triangle(s);
    s.op(kScissor).i(-16384).i(3).i(std::numeric_limits<int32_t>::max()).i(5).op(kClear).u8(1);
    triangle(s).op(kGetError).op(kFlush).u8(0);
    ok &= save(dir, "state_setters.bin", s);
  }
  {  // Matrices: every stack, NaN / huge / singular matrices, overflow and underflow.
    Writer s = header();
    for (GLenum mode : {GL_PROJECTION, GL_TEXTURE, GL_MODELVIEW, GL_COLOR}) {
      s.op(kMatrixMode).e(kMatrixModes, mode);
      s.op(kPush).u8(39).op(kPop).u8(39).op(kPop).u8(0);
    }
    s.op(kLoadMatrix).u8(0).u16(0x0421).f(kNaN).f(1e30f).f(0.0f);
    triangle(s);
    s.op(kLoadMatrix).u8(1).u16(0xffff);
    for (int i = 0; i < 16; ++i) s.u8(kSelDouble).u8(static_cast<uint8_t>(i));
    triangle(s);
    s.op(kLoadIdentity).op(kMultMatrix).u8(0).u16(0x8000).f(1e-40f);  // w scale: w near 0
    triangle(s);
    s.op(kLoadIdentity).op(kTranslate).u8(1).f(0.25f).f(kInf).f(0.0f);
    s.op(kRotate).u8(0).f(1e30f).f(0.0f).f(0.0f).f(0.0f).op(kRotate).u8(1).f(30.0f).f(1.0f).f(kNaN).f(0.0f);
    s.op(kScale).u8(0).f(1e-30f).f(2.0f).f(0.0f);
    triangle(s);
    s.op(kMatrixMode).e(kMatrixModes, GL_PROJECTION).op(kLoadIdentity);
    s.op(kFrustum).f(-1.0f).f(1.0f).f(-1.0f).f(1.0f).f(0.0f).f(10.0f);   // near 0: invalid
    s.op(kFrustum).f(-1.0f).f(1.0f).f(-1.0f).f(1.0f).f(1e-30f).f(1e30f);
    s.op(kOrtho).f(0.0f).f(0.0f).f(-1.0f).f(1.0f).f(-1.0f).f(1.0f);      // l == r: invalid
    s.op(kOrtho).u8(kSelDouble).u8(0).u8(kSelDouble).u8(1).f(-1.0f).f(1.0f).f(-1.0f).f(1.0f);
    s.op(kMatrixMode).e(kMatrixModes, GL_MODELVIEW);
    burst(s, GL_TRIANGLES, 20, 0x22, 5, 2.0f);
    s.op(kGetError);
    ok &= save(dir, "matrices.bin", s);
  }
  {  // Lights and materials: every pname and call form, invalid pnames and faces, queries.
    Writer s = header();
    s.op(kEnable).e(kCaps, GL_LIGHTING).op(kEnable).e(kCaps, GL_LIGHT0).op(kEnable).e(kCaps, GL_LIGHT1);
    s.op(kEnable).e(kCaps, GL_NORMALIZE).op(kEnable).e(kCaps, GL_COLOR_MATERIAL);
    for (GLenum pname : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
                         GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION,
                         GL_EMISSION}) {
      for (uint8_t variant = 0; variant < 4; ++variant) {
        s.op(kLight).u8(variant).e(kLights, GL_LIGHT1).e(kLightParams, pname).u8(255);
        for (int i = 0; i < lightParamCount(pname); ++i) {
          if (variant & 1) s.i(i == 0 ? 90 : 1); else s.f(i == 1 ? kNaN : 128.0f);
        }
      }
    }
    s.op(kLight).u8(2).e(kLights, GL_LIGHT0 + 8).e(kLightParams, GL_DIFFUSE).u8(255).f(1.0f).f(1.0f).f(1.0f).f(1.0f);
    for (GLenum pname : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS, GL_AMBIENT_AND_DIFFUSE,
                         GL_COLOR_INDEXES, GL_SPOT_EXPONENT, GL_POSITION}) {
      for (uint8_t variant = 0; variant < 4; ++variant) {
        s.op(kMaterial).u8(variant).e(kFaces, variant == 2 ? GL_LEFT : GL_FRONT_AND_BACK).e(kLightParams, pname).u8(255);
        for (int i = 0; i < lightParamCount(pname); ++i) {
          if (variant & 1) s.i(std::numeric_limits<int32_t>::max()); else s.f(i == 0 ? 128.0f : kInf);
        }
      }
      // Queries, including an invalid pname for materials (regression: glGetMaterialiv wrote 4 ints).
      s.op(kGetLight).u8(1).e(kLights, GL_LIGHT1).e(kLightParams, pname);
      s.op(kGetMaterial).u8(1).e(kFaces, GL_BACK).e(kLightParams, pname);
      s.op(kGetMaterial).u8(0).e(kFaces, GL_FRONT_AND_BACK).e(kLightParams, pname);
    }
    s.op(kColorMaterial).e(kFaces, GL_BACK).e(kLightParams, GL_SPECULAR).op(kShadeModel).e(kShadeModels, GL_FLAT);
    s.op(kLightModel).u8(3).e(kLightModelParams, GL_LIGHT_MODEL_TWO_SIDE).u8(255).i(1);
    s.op(kLightModel).u8(2).e(kLightModelParams, GL_LIGHT_MODEL_AMBIENT).u8(255).f(kNaN).f(1e30f).f(-1.0f).f(1.0f);
    burst(s, GL_TRIANGLE_STRIP, 20, 0x13, 0, 1.0f);
    burst(s, GL_QUADS, 16, 0x33, 1, 1.0f, kNaN, 5);
    ok &= save(dir, "lighting.bin", s);
  }
  {  // Immediate mode: every glVertex/glColor/glNormal/glTexCoord/glRect form; Begin/End misuse.
    Writer s = header();
    s.op(kEnd);                                                     // glEnd without glBegin
    s.op(kBegin).e(kPrims, GL_POLYGON).op(kBegin).e(kPrims, GL_LINES);  // nested glBegin
    s.op(kEnable).e(kCaps, GL_BLEND).op(kViewport).i(0).i(0).i(8).i(8).op(kPush).u8(0);  // errors inside Begin/End
    for (uint8_t v = 0; v < 32; ++v) {
      s.op(kColor).u8(v);  // glColor{3,4}{b,ub,s,us,i,ui,f,d}[v]
      for (int i = 0; i < ((v & 1) ? 4 : 3); ++i) (v >> 2) < 6 ? s.i(i == 0 ? kIntMin : 255) : s.f(i == 2 ? kNaN : 0.5f);
      s.op(kNormal).u8(static_cast<uint8_t>(v % 10));  // glNormal3{b,s,i,f,d}[v]
      for (int i = 0; i < 3; ++i) (v % 10) / 2 < 3 ? s.i(32767) : s.f(i == 0 ? 0.0f : 1e-40f);
      s.op(kTexCoord).u8(v);  // glTexCoord{1,2,3,4}{s,i,f,d}[v]
      for (int i = 0; i < 1 + (v & 3); ++i) (v >> 3) < 2 ? s.i(-2) : s.f(0.25f);
      s.op(kEdgeFlag).u8(static_cast<uint8_t>(v * 37));
      if (v >= 24) continue;
      s.op(kVertex).u8(v);  // glVertex{2,3,4}{s,i,f,d}[v]
      const int type = (v / 3) % 4;
      for (int i = 0; i < 2 + v % 3; ++i) {
        if (type < 2) s.i(i == 3 ? 1 : (v & 1 ? 32767 : -2)); else s.f(i == 3 ? (v & 4 ? -1.0f : 1.0f) : 0.5f * float(i) - 0.5f);
      }
    }
    s.op(kEnd);
    for (GLenum mode : std::initializer_list<GLenum>{GL_POINTS, GL_LINES, GL_LINE_LOOP, GL_LINE_STRIP, GL_TRIANGLES, GL_TRIANGLE_STRIP,
                        GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON, GL_LINES_ADJACENCY,
                        GL_TRIANGLE_STRIP_ADJACENCY, GL_PATCHES, 0xFFFFFFFFu})
      burst(s, mode, 13, 0x0f, 0, 1.5f, kInf, 4);
    for (uint8_t v = 0; v < 8; ++v) {
      s.op(kRect).u8(v);
      for (int i = 0; i < 4; ++i) (v >> 1) < 2 ? s.i(i < 2 ? -1 : 1) : s.f(i == 1 ? kNaN : 0.5f * float(i) - 0.75f);
    }
    burst(s, GL_TRIANGLES, 12, 0x80, 4, 1.0f);  // a forgotten glEnd, then the context is destroyed
    ok &= save(dir, "immediate.bin", s);
  }
  {  // 100 000 vertices on a small framebuffer: a fan around one point, w <= 0, 1e-38 .. 1e38.
    Writer s = header(1, 0, 8, 8);
    s.op(kEnable).e(kCaps, GL_DEPTH_TEST).op(kEnable).e(kCaps, GL_BLEND).op(kBlendFunc).e(kBlendFactors, GL_ONE).e(kBlendFactors, GL_ONE);
    burst(s, GL_TRIANGLE_FAN, 239, 0x01, 1, 0.9f);        // 100 000 vertices
    burst(s, GL_TRIANGLES, 213, 0x20, 5, 3.0f);           // 4096 vertices, w in [-1, 1]
    burst(s, GL_LINE_STRIP, 233, 0x20, 6, 1.0f, 0.0f, 7); // 4096 vertices, magnitudes 1e-38 .. 1e38
    burst(s, GL_POINTS, 231, 0x40, 3, 1.0f, kNaN, 2);     // 1024 vertices
    ok &= save(dir, "big_draws.bin", s);
  }
  {  // Client arrays: every pointer call, negative and huge strides, interleaved arrays with NULL.
    Writer s = header(1, 0, 16, 16);
    s.op(kInterleaved).e(kInterleavedFormats, GL_T4F_C4F_N3F_V4F).i(0).u8(0);  // NULL base (regression: UB offset)
    s.op(kGetPointer).e(kPointerNames, GL_NORMAL_ARRAY_POINTER);
    s.op(kInterleaved).e(kInterleavedFormats, GL_C4UB_V3F).i(0).u8(4);
    s.op(kDrawArrays).e(kPrims, GL_TRIANGLES).i(0).u8(10);                    // the largest count that fits
    s.op(kArrayPointer).u8(0).i(3).u8(255).e(kArrayTypes, GL_SHORT).i(-6).u8(2).u32(6);  // negative stride from the end
    s.op(kDrawArrays).e(kPrims, GL_LINE_STRIP).i(0).u8(10);
    s.op(kArrayPointer).u8(2).i(0).u8(0).e(kArrayTypes, GL_UNSIGNED_BYTE).i(0).u8(1).u32(3);  // GL_BGRA colours
    s.op(kArrayPointer).u8(1).i(0).u8(255).e(kArrayTypes, GL_BYTE).i(std::numeric_limits<int32_t>::max()).u8(4);
    s.op(kClientState).u8(1).e(kClientArrays, GL_NORMAL_ARRAY).op(kDrawArrays).e(kPrims, GL_POINTS).i(0).u8(10);
    s.op(kClientState).u8(0).e(kClientArrays, GL_NORMAL_ARRAY);
    s.op(kArrayPointer).u8(0).i(4).u8(255).e(kArrayTypes, GL_DOUBLE).i(0).u8(4);
    s.op(kArrayPointer).u8(3).i(1).u8(255).e(kArrayTypes, GL_INT).i(64).u8(1).u32(100);
    s.op(kArrayPointer).u8(4).i(0).u8(255).e(kArrayTypes, GL_BYTE).i(1).u8(4);
    s.op(kArrayPointer).u8(5).i(0).u8(255).e(kArrayTypes, GL_FLOAT).i(-1).u8(4);
    s.op(kArenaWrite).u8(3).u32(0).u8(255);  // interesting floats
    s.op(kClientState).u8(1).e(kClientArrays, GL_EDGE_FLAG_ARRAY).op(kPolygonMode).e(kFaces, GL_FRONT_AND_BACK).e(kPolygonModes, GL_LINE);
    for (GLenum type : {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_INT})
      for (uint8_t sel : {uint8_t{4}, uint8_t{5}, uint8_t{6}, uint8_t{0}})
        s.op(kDrawElements).e(kPrims, GL_QUADS).e(kIndexTypes, type).u8(16).u8(sel).u32(99);
    s.op(kArrayElement).i(0).op(kArrayElement).i(-1).op(kArrayElement).i(kIntMin);
    s.op(kBegin).e(kPrims, GL_TRIANGLES).op(kArrayElement).i(1).op(kArrayElement).i(2).op(kArrayElement).i(3).op(kEnd);
    s.op(kDrawArrays).e(kPrims, GL_TRIANGLES).i(-5).u8(100).op(kDrawArrays).e(kPrims, GL_TRIANGLES).i(0).u8(2);
    ok &= save(dir, "arrays.bin", s);
  }
  {  // glReadPixels with every format and type, pack row length / skips / alignment.
    Writer s = header(2, 0, 10, 9);
    triangle(s);
    s.op(kPixelStore).u8(0).e(kPixelStoreParams, GL_PACK_ALIGNMENT).i(8);
    s.op(kPixelStore).u8(0).e(kPixelStoreParams, GL_PACK_ROW_LENGTH).i(33);
    s.op(kPixelStore).u8(0).e(kPixelStoreParams, GL_PACK_SKIP_ROWS).i(2);
    s.op(kPixelStore).u8(0).e(kPixelStoreParams, GL_PACK_SKIP_PIXELS).i(3);
    s.op(kPixelStore).u8(1).e(kPixelStoreParams, GL_PACK_SWAP_BYTES).f(1.0f);
    s.op(kPixelStore).u8(0).e(kPixelStoreParams, GL_PACK_ALIGNMENT).i(3);   // invalid
    s.op(kPixelStore).u8(1).e(kPixelStoreParams, GL_PACK_ROW_LENGTH).f(kNaN);
    for (GLenum format : {GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                          GL_DEPTH_COMPONENT, GL_STENCIL_INDEX, GL_COLOR_INDEX})
      for (GLenum type : {GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_INT, GL_FLOAT, GL_UNSIGNED_SHORT_5_6_5,
                          GL_UNSIGNED_INT_2_10_10_10_REV, GL_HALF_FLOAT})
        s.op(kReadPixels).i(-3).i(-2).i(33).i(17).e(kPixelFormats, format).e(kPixelTypes, type);
    s.op(kPixelStore).u8(0).e(kPixelStoreParams, GL_PACK_ROW_LENGTH).i(0);
    s.op(kPixelStore).u8(0).e(kPixelStoreParams, GL_PACK_ALIGNMENT).i(1);
    s.op(kReadPixels).i(kIntMin).i(std::numeric_limits<int32_t>::max()).i(7).i(5).e(kPixelFormats, GL_RGB).e(kPixelTypes, GL_UNSIGNED_BYTE);
    s.op(kReadPixels).i(0).i(0).i(-1).i(5).e(kPixelFormats, GL_RGBA).e(kPixelTypes, GL_UNSIGNED_BYTE);
    s.op(kReadPixels).i(0).i(0).i(100000).i(1).e(kPixelFormats, GL_RGBA).e(kPixelTypes, GL_FLOAT);
    ok &= save(dir, "read_pixels.bin", s);
  }
  {  // Contexts: resize (1x1, 2048x2048, caller buffers with row lengths, y-down), release, recreate.
    Writer s = header(0, 0x40, 4, 4);  // 5x5 caller buffer
    // kResize dimensions: u8(s < 16) picks {0, -1, 1, 2, INT_MIN, 3, 1, 2048}; u8(16) u8(i) picks kDims[i].
    // Then sel: sel % 6 row length (0, w, w + 1 + sel/8, 2w, w/2, negative), 0x40 y-down, 0x80 caller buffer.
    triangle(s);
    s.op(kResize).u8(2).u8(2).u8(0x81).u8(1);              // 1x1 caller buffer, row length 2
    triangle(s);
    s.op(kResize).u8(0).u8(4).u8(0x80).u8(1);              // 0 x INT_MIN caller buffer
    triangle(s);
    s.op(kResize).u8(7).u8(16).u8(3).u8(0x03).u8(1);       // 2048 x 4, owned, row length 2w
    s.op(kClear).u8(3);
    triangle(s);
    s.op(kResize).u8(16).u8(8).u8(16).u8(8).u8(0xc2).u8(1);  // 16x16 caller, row length w + 25, y-down
    triangle(s);
    s.op(kResize).u8(16).u8(8).u8(16).u8(8).u8(0x04).u8(1);  // owned, row length shorter than the width (regression)
    s.op(kClear).u8(1);
    triangle(s);
    s.op(kResize).u8(16).u8(8).u8(16).u8(8).u8(0x05).u8(1);  // owned, row length INT_MAX (ignored)
    s.op(kClear).u8(1);
    triangle(s);
    s.op(kResize).u8(16).u8(9).u8(16).u8(10).u8(0xc4).u8(1); // caller, row length w/2 (overlapping rows)
    triangle(s);
    s.op(kBegin).e(kPrims, GL_TRIANGLES).op(kReleaseCurrent).u8(1).op(kEnd);
    s.op(kReleaseCurrent).u8(0);
    triangle(s);                                    // no current context: ignored
    s.op(kResize).u8(16).u8(3).u8(16).u8(3).u8(0).u8(1);
    for (uint8_t options : {uint8_t{1}, uint8_t{2}, uint8_t{0x1c}, uint8_t{0x66}}) {
      s.op(kBegin).e(kPrims, GL_TRIANGLES).op(kVertex).u8(6).f(0.0f).f(0.0f);  // destroyed inside glBegin
      s.op(kRecreate).u8(options).u8(15).u8(16);
      burst(s, GL_TRIANGLES, 12, 0x07, 0, 1.0f);
      s.op(kEnable).e(kCaps, GL_DEPTH_TEST).op(kReadPixels).i(0).i(0).i(4).i(4).e(kPixelFormats, GL_DEPTH_COMPONENT).e(kPixelTypes, GL_FLOAT);
    }
    ok &= save(dir, "contexts.bin", s);
  }
  {  // Clip planes, polygon modes, stipple, giant viewports and depth ranges.
    Writer s = header(2, 0, 15, 14);
    s.op(kClipPlane).e(kClipPlanes, GL_CLIP_PLANE0).f(1.0f).f(0.5f).f(0.0f).f(0.25f);
    s.op(kClipPlane).e(kClipPlanes, GL_CLIP_PLANE0 + 7).f(kNaN).f(0.0f).f(1.0f).f(0.0f);
    s.op(kClipPlane).e(kClipPlanes, GL_CLIP_PLANE0 + 8).f(1.0f).f(0.0f).f(0.0f).f(0.0f);
    s.op(kGetClipPlane).e(kClipPlanes, GL_CLIP_PLANE0 + 7);
    s.op(kEnable).e(kCaps, GL_CLIP_PLANE0).op(kEnable).e(kCaps, GL_CLIP_PLANE0 + 7);
    burst(s, GL_TRIANGLE_STRIP, 16, 0x21, 0, 1.5f);
    s.op(kDisable).e(kCaps, GL_CLIP_PLANE0 + 7);
    s.op(kPolygonMode).e(kFaces, GL_FRONT).e(kPolygonModes, GL_LINE).op(kPolygonMode).e(kFaces, GL_BACK).e(kPolygonModes, GL_POINT);
    s.op(kEnable).e(kCaps, GL_LINE_STIPPLE).op(kLineStipple).i(3).u16(0x3c3c).op(kLineWidth).f(255.0f).op(kPointSize).f(1e30f);
    s.op(kEnable).e(kCaps, GL_POLYGON_OFFSET_LINE).op(kPolygonOffset).f(1e30f).f(-1e30f);
    burst(s, GL_POLYGON, 12, 0x29, 1, 1.2f);
    burst(s, GL_QUAD_STRIP, 16, 0x21, 2, 0.9f);
    s.op(kViewport).i(-32768).i(std::numeric_limits<int32_t>::max()).i(std::numeric_limits<int32_t>::max()).i(65536);
    burst(s, GL_TRIANGLES, 12, 0x00, 0, 1.0f);
    s.op(kViewport).i(0).i(0).i(-1).i(0).op(kDepthRange).f(kNaN).f(1e30f).op(kDepthRange).f(1.0f).f(0.0f);
    s.op(kViewport).i(kIntMin).i(kIntMin).i(16384).i(16385);
    burst(s, GL_LINES, 12, 0x00, 6, 1.0f);
    s.op(kViewport).i(-8).i(-8).i(32).i(32);
    burst(s, GL_LINE_LOOP, 12, 0x20, 5, 1.0f);
    ok &= save(dir, "clip_raster.bin", s);
  }
  {  // Queries: glGet* in all four types, glGetString, glIsEnabled, glGetError, glGetPointerv.
    Writer s = header();
    for (int i = 0; i < countOf(kQueries); ++i)
      s.op(kGet).u8(static_cast<uint8_t>(i % 4)).u8(0).u8(static_cast<uint8_t>(i));
    for (int i = 0; i < countOf(kCaps); i += 3) s.op(kGet).u8(static_cast<uint8_t>(i % 4)).u8(1).u8(static_cast<uint8_t>(i));
    for (int i = 0; i < countOf(kStrings); ++i) s.op(kGetString).u8(static_cast<uint8_t>(i));
    for (int i = 0; i < countOf(kPointerNames); ++i) s.op(kGetPointer).u8(static_cast<uint8_t>(i));
    s.op(kBegin).e(kPrims, GL_POINTS).op(kGet).u8(1).u8(0).u8(0).op(kGetString).u8(0).op(kGetError).op(kEnd).op(kGetError);
    ok &= save(dir, "queries.bin", s);
  }
  if (!ok) {
    std::fprintf(stderr, "%s: could not write every file in %s\n", argv[0], dir.c_str());
    return 1;
  }
  return 0;
}
