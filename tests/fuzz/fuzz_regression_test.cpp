// Regression tests for the bugs fuzz_gl_calls found (and one found while
// reviewing its findings), each at the smallest input that showed it. Under
// build-asan (ASan + UBSan) the old code fails here with a sanitizer report;
// in the release build the behavioural checks still apply.
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "fixedgl/context.hpp"
#include "raster/line_setup.hpp"
#include "raster/point_setup.hpp"
#include "raster/triangle_setup.hpp"

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr int kIntMin = std::numeric_limits<int>::min();

struct Surface {
  explicit Surface(int w = 16, int h = 16) : ctx([&] {
    fgl::ContextOptions o;
    o.width = w;
    o.height = h;
    return o;
  }()) {
    ctx.makeCurrent();
  }
  ~Surface() { fgl::Context::releaseCurrent(); }
  int lit() const {  // pixels that are not black
    int n = 0;
    const uint8_t* c = ctx.colorBuffer();
    for (int i = 0; i < ctx.width() * ctx.height(); ++i) n += (c[4 * i] | c[4 * i + 1] | c[4 * i + 2]) != 0;
    return n;
  }
  fgl::Context ctx;
};

// glScissor(INT_MIN, INT_MIN, 0, 0): x + width - 1 wrapped to INT_MAX, so glClear
// and the rasteriser treated the empty box as the whole (and more than the) buffer.
TEST(FuzzRegression, EmptyScissorBoxAtIntMinDrawsNothing) {
  Surface s;
  glEnable(GL_SCISSOR_TEST);
  glScissor(kIntMin, kIntMin, 0, 0);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1, -1); glVertex2f(3, -1); glVertex2f(-1, 3);
  glEnd();
  glFinish();
  EXPECT_EQ(s.lit(), 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// glInterleavedArrays(fmt, 0, NULL) offset a null pointer (undefined behaviour).
TEST(FuzzRegression, InterleavedArraysWithNullPointer) {
  Surface s;
  glInterleavedArrays(GL_T4F_C4F_N3F_V4F, 0, nullptr);
  void* p = nullptr;
  glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(p), 44u);  // NULL + (16 + 16 + 12), as with a buffer object
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

// glGetMaterialiv with a pname that is not a material parameter wrote 4 ints
// (a stack overflow for `GLint v; glGetMaterialiv(GL_FRONT, GL_SPOT_EXPONENT, &v)`).
TEST(FuzzRegression, GetMaterialivAndGetLightivWriteNothingOnError) {
  Surface s;
  GLint v[4] = {-7, -7, -7, -7};
  glGetMaterialiv(GL_FRONT, GL_SPOT_EXPONENT, v);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glGetMaterialiv(GL_FRONT_AND_BACK, GL_DIFFUSE, v);  // invalid face for the query
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glGetLightiv(GL_LIGHT0 + 8, GL_DIFFUSE, v);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glGetLightiv(GL_LIGHT0, GL_SHININESS, v);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  for (GLint x : v) EXPECT_EQ(x, -7);
  glGetMaterialiv(GL_BACK, GL_SHININESS, v);
  EXPECT_EQ(v[0], 0);
  EXPECT_EQ(v[1], -7);
}

// glMaterialiv with an invalid pname read 4 ints from a 1-int argument.
TEST(FuzzRegression, MaterialivInvalidPnameIsAnErrorOnly) {
  Surface s;
  const GLint one = 5;
  glMaterialiv(GL_FRONT, GL_SPOT_EXPONENT, &one);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glMaterialiv(GL_FRONT, GL_SHININESS, &one);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  GLfloat shininess = 0;
  glGetMaterialfv(GL_FRONT, GL_SHININESS, &shininess);
  EXPECT_EQ(shininess, 5.0f);
}

// GL_LIGHT_MODEL_COLOR_CONTROL converted its float to GLenum first: undefined for
// NaN or huge values, and 33273.5 was accepted as GL_SEPARATE_SPECULAR_COLOR.
TEST(FuzzRegression, ColorControlComparesFloats) {
  Surface s;
  glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, kNaN);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, 1e30f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL, float(GL_SEPARATE_SPECULAR_COLOR) + 0.5f);
  EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  GLint v = 0;
  glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &v);
  EXPECT_EQ(v, GL_SEPARATE_SPECULAR_COLOR);
}

// NaN widths and sizes pass glLineWidth / glPointSize (as in Mesa) and then
// reached float-to-int conversions; Mesa draws them 1 pixel wide.
TEST(FuzzRegression, NaNLineWidthAndPointSizeDrawOnePixel) {
  auto drawLine = [](float width) {
    Surface s(32, 32);
    glLineWidth(width);
    glBegin(GL_LINES);
    glVertex2f(-0.53f, 0.11f); glVertex2f(0.61f, 0.37f);
    glEnd();
    glFinish();
    return std::vector<uint8_t>(s.ctx.colorBuffer(), s.ctx.colorBuffer() + 32 * 32 * 4);
  };
  EXPECT_EQ(drawLine(kNaN), drawLine(1.0f));
  auto drawPoint = [](float size) {
    Surface s(32, 32);
    glPointSize(size);
    glBegin(GL_POINTS);
    glVertex2f(0.13f, 0.11f);
    glEnd();
    glFinish();
    return s.lit();
  };
  EXPECT_EQ(drawPoint(kNaN), 1);
}

// Line and point set-up snapped NaN/Inf or far-out window coordinates (the
// clipper's float rounding turns 1e30-scale coordinates into ~1e21 pixels) with
// undefined float-to-int conversions.
TEST(FuzzRegression, SetupRejectsNonFiniteAndFarCoordinates) {
  using namespace fgl::raster;
  LineState ls;
  ls.numVaryings = 4;
  PointState ps;
  ps.numVaryings = 4;
  RasterPrim prim;
  SetupVertex a, b;
  a.x = 3; a.y = 4; b.x = 10; b.y = 5;
  EXPECT_TRUE(setupLine(a, b, ls, prim));
  for (const float bad : {kNaN, INFINITY, -2.36118e21f, 1048576.0f * 2}) {
    SetupVertex c = b;
    c.x = bad;
    EXPECT_FALSE(setupLine(a, c, ls, prim)) << bad;
    EXPECT_FALSE(setupPoint(c, ps, prim)) << bad;
    LineStipple stipple;
    std::vector<LineSegment> segments;
    stippleLine(a, c, ls, true, stipple, segments);
    EXPECT_TRUE(segments.empty()) << bad;
  }
  EXPECT_TRUE(setupPoint(a, ps, prim));
}

// Triangle set-up with vertices near the ends of the 32-bit fixed-point range
// (again only reachable through clipper rounding) overflowed its 64-bit area
// and edge products. Accepted triangles must keep every product in range.
TEST(FuzzRegression, TriangleSetupNeverOverflows) {
  using namespace fgl::raster;
  TriangleState st;
  st.numVaryings = 4;
  RasterPrim prim;
  SetupVertex v[3];
  v[0].x = 8.38e6f; v[0].y = 8.38e6f;
  v[1].x = -1e10f;  v[1].y = -1e10f;
  v[2].x = 8.38e6f; v[2].y = -1e10f;
  EXPECT_FALSE(setupTriangle(v[0], v[1], v[2], st, prim));
  std::mt19937 rng(7);
  const float extremes[] = {1e10f, -1e10f, 2097151.0f, -2097151.0f, 2097152.5f, 0.5f, 16383.0f, 65536.0f, -65536.0f};
  std::uniform_real_distribution<float> any(-2.2e6f, 2.2e6f);
  int accepted = 0;
  for (int it = 0; it < 200000; ++it) {
    for (auto& p : v) {
      p.x = rng() % 3 == 0 ? extremes[rng() % 9] : any(rng);
      p.y = rng() % 3 == 0 ? extremes[rng() % 9] : any(rng);
    }
    if (!setupTriangle(v[0], v[1], v[2], st, prim)) continue;
    ++accepted;
    // The pixel stage evaluates c + stepY*py + stepX*px over the framebuffer.
    for (int e = 0; e < 3; ++e)
      for (const int64_t py : {int64_t(0), int64_t(16383)})
        for (const int64_t px : {int64_t(0), int64_t(16383)}) {
          const EdgeFn& f = prim.edges[static_cast<size_t>(e)];
          int64_t t1, t2, t3, t4;
          const bool overflow = __builtin_mul_overflow(f.stepY, py, &t1) || __builtin_add_overflow(f.c, t1, &t2) ||
                                __builtin_mul_overflow(f.stepX, px, &t3) || __builtin_add_overflow(t2, t3, &t4);
          ASSERT_FALSE(overflow) << "edge " << e << " of an accepted triangle overflows";
        }
  }
  EXPECT_GT(accepted, 1000);
}

// An owned colour buffer with a row length shorter than the width was
// allocated row length x height and written width x height (heap overflow).
TEST(FuzzRegression, OwnedBufferIgnoresRowLength) {
  fgl::Context ctx;
  ctx.attachColorBuffer(nullptr, 16, 16, 8);
  ctx.makeCurrent();
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  const uint8_t* c = ctx.colorBuffer();
  EXPECT_EQ(c[(15 * 16 + 15) * 4], 255);  // the last pixel, rows of 16
  ctx.attachColorBuffer(nullptr, 4, 4, std::numeric_limits<int>::max());  // was a 32 GiB allocation
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  EXPECT_EQ(ctx.colorBuffer()[(3 * 4 + 3) * 4], 255);
  fgl::Context::releaseCurrent();
}

}  // namespace
