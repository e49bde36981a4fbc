// White-box tests of single pipeline stages and of the fgl::Context API.
// (The differential tests compare whole pipelines with Mesa; these pin down
// each stage's contract with hand-checked values.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "clip/clipper.hpp"
#include "core/engine.hpp"
#include "fixedgl/context.hpp"
#include "fragment/fragment_state.hpp"
#include "lighting/reference_math.hpp"
#include "raster/triangle_setup.hpp"

namespace fgl {
namespace {

using raster::RasterPrim;
using raster::SetupVertex;

SetupVertex at(float x, float y) {
  SetupVertex v;
  v.x = x;
  v.y = y;
  return v;
}

bool covers(const RasterPrim& p, int px, int py) {
  for (int e = 0; e < p.numEdges; ++e)
    if (p.edges[static_cast<size_t>(e)].at(px, py) <= 0) return false;
  return true;
}

// --------------------------------------------------------------- raster

TEST(TriangleSetup, SnapsToEightSubpixelBitsWithRoundHalfEven) {
  EXPECT_EQ(raster::snapToFixed(0.5f), 0);            // pixel centre -> multiple of 256
  EXPECT_EQ(raster::snapToFixed(1.5f), 256);
  EXPECT_EQ(raster::snapToFixed(0.5f + 1.0f / 512), 0);  // exactly half a subpixel: ties to even
  EXPECT_EQ(raster::snapToFixed(0.5f + 3.0f / 512), 2);
  EXPECT_EQ(raster::snapToFixed(NAN), INT32_MIN);
}

TEST(TriangleSetup, BottomLeftFillRuleInYDownSpace) {
  // A square with corners on pixel centres 1.5 .. 3.5 (two triangles) covers x = 1..2 and
  // GL rows 1..2: left and bottom (GL) edges are drawn, right and top are not.
  const int height = 8;
  auto gy = [&](float glY) { return float(height) - glY; };  // GL y to the Y-down space
  raster::TriangleState st;
  RasterPrim a, b;
  ASSERT_TRUE(raster::setupTriangle(at(1.5f, gy(1.5f)), at(3.5f, gy(1.5f)), at(3.5f, gy(3.5f)), st, a));
  ASSERT_TRUE(raster::setupTriangle(at(1.5f, gy(1.5f)), at(3.5f, gy(3.5f)), at(1.5f, gy(3.5f)), st, b));
  for (int glRow = 0; glRow < height; ++glRow)
    for (int x = 0; x < 6; ++x) {
      const int py = height - 1 - glRow;
      const int hits = int(covers(a, x, py)) + int(covers(b, x, py));
      const bool inside = x >= 1 && x <= 2 && glRow >= 1 && glRow <= 2;
      EXPECT_EQ(hits, inside ? 1 : 0) << "pixel " << x << "," << glRow;
    }
}

TEST(TriangleSetup, ZeroAreaAndCulledTrianglesDrawNothing) {
  raster::TriangleState st;
  RasterPrim p;
  EXPECT_FALSE(raster::setupTriangle(at(1, 1), at(5, 5), at(9, 9), st, p));  // collinear
  st.cullBack = true;
  // Y-down coordinates: top-left -> top-right -> bottom-left turns clockwise as seen on
  // the screen, so it is a back face when CCW is front.
  EXPECT_FALSE(raster::setupTriangle(at(1, 1), at(9, 1), at(1, 9), st, p));
  EXPECT_TRUE(raster::setupTriangle(at(1, 1), at(1, 9), at(9, 1), st, p));
}

TEST(TriangleSetup, FlatVaryingsTakeTheProvokingVertexExactly) {
  SetupVertex v0 = at(1, 1), v1 = at(9, 1), v2 = at(1, 9);
  v0.v[0] = 0.1f;
  v1.v[0] = 0.2f;
  v2.v[0] = 0.3f;
  raster::TriangleState st;
  st.flatMask = 1u;
  st.numVaryings = 1;
  RasterPrim p;
  ASSERT_TRUE(raster::setupTriangle(v0, v1, v2, st, p));
  EXPECT_EQ(p.planes[0].a0, 0.3f);
  EXPECT_EQ(p.planes[0].dadx, 0.0f);
  EXPECT_EQ(p.planes[0].dady, 0.0f);
}

// --------------------------------------------------------------- clipping

ProcessedVertex clipVertex(float x, float y, float z, float w, const ViewportTransform& vp) {
  ProcessedVertex v{};
  v.clip[0] = x;
  v.clip[1] = y;
  v.clip[2] = z;
  v.clip[3] = w;
  v.clipMask = computeClipMask(v.clip, {}, 0);
  vp.applyFused(v.clip, v.window);
  v.edgeFlag = true;
  return v;
}

TEST(Clipper, ClipMaskBitsFollowTheFrustumPlanes) {
  const std::array<std::array<float, 4>, kMaxUserPlanes> none{};
  const float inside[4] = {0, 0, 0, 1}, right[4] = {2, 0, 0, 1}, left[4] = {-2, 0, 0, 1};
  const float nearOut[4] = {0, 0, -2, 1}, farOut[4] = {0, 0, 2, 1};
  EXPECT_EQ(computeClipMask(inside, none, 0), 0u);
  EXPECT_EQ(computeClipMask(right, none, 0), 1u << 0);
  EXPECT_EQ(computeClipMask(left, none, 0), 1u << 1);
  EXPECT_EQ(computeClipMask(nearOut, none, 0), 1u << 4);
  EXPECT_EQ(computeClipMask(farOut, none, 0), 1u << 5);
}

TEST(Clipper, TriangleCrossingOnePlaneBecomesAQuadFan) {
  const ViewportTransform vp = ViewportTransform::make(0, 0, 64, 64, 0, 1, 64);
  Clipper c;
  c.configure(vp, {}, 0, false);
  const ProcessedVertex a = clipVertex(-0.5f, -0.5f, 0, 1, vp), b = clipVertex(2.0f, -0.5f, 0, 1, vp),
                        d = clipVertex(-0.5f, 0.5f, 0, 1, vp);
  const bool edges[3] = {true, true, true};
  int triangles = 0;
  c.clipTriangle(a, b, d, edges, [&](const ClipTriangle& t) {
    ++triangles;
    for (const ProcessedVertex* v : t.v) EXPECT_LE(v->clip[0], v->clip[3] * 1.000001f);
  });
  EXPECT_EQ(triangles, 2);  // one vertex outside x = w: a quadrilateral, fanned into two triangles
}

TEST(Clipper, NonFiniteDistancesDropTheTriangle) {
  const ViewportTransform vp = ViewportTransform::make(0, 0, 64, 64, 0, 1, 64);
  Clipper c;
  c.configure(vp, {}, 0, false);
  ProcessedVertex a = clipVertex(0, 0, 0, 1, vp), b = clipVertex(2, 0, 0, 1, vp), d = clipVertex(0, NAN, 0, 1, vp);
  b.clipMask |= 1;
  const bool edges[3] = {true, true, true};
  int triangles = 0;
  c.clipTriangle(a, b, d, edges, [&](const ClipTriangle&) { ++triangles; });
  EXPECT_EQ(triangles, 0);
}

// --------------------------------------------------------------- reference arithmetic

TEST(ReferenceMath, PowOfZeroIsZeroAndOtherwiseCloseToLibm) {
  EXPECT_EQ(refmath::powLlvmpipe(0.0f, 0.0f), 0.0f);  // llvmpipe: pow(0, y) = 0 even for y = 0
  for (float x : {0.1f, 0.5f, 0.9f, 0.99f})
    for (float y : {1.0f, 10.0f, 50.0f, 128.0f})
      EXPECT_NEAR(refmath::powLlvmpipe(x, y), std::pow(x, y), 2e-5f * std::max(1.0f, std::pow(x, y))) << x << "^" << y;
}

TEST(ReferenceMath, VertexClampSendsNanToOneAndFragmentConversionToZero) {
  EXPECT_EQ(refmath::clampVertexColor(NAN), 1.0f);
  EXPECT_EQ(refmath::clampVertexColor(-2.0f), 0.0f);
  EXPECT_EQ(refmath::floatToUnorm8(NAN), 0);
  EXPECT_EQ(refmath::floatToUnorm8(0.5f), 128);   // 127.5 ties to even
  EXPECT_EQ(refmath::floatToUnorm8(0.3f), 76);    // 0.3f * 255 rounds to 76.5 in float, then even
  EXPECT_EQ(depthToZ24(1.0f), 0xffffffu);
  EXPECT_EQ(depthToZ24(-1.0f), 0u);
}

TEST(Blending, Unorm8MultiplyMatchesTheReferenceFormula) {
  for (uint32_t a = 0; a < 256; ++a)
    for (uint32_t b = 0; b < 256; b += 17) {
      const uint32_t exact = (a * b + 127) / 255;  // round(a*b/255)
      const uint32_t got = mulUnorm8(a, b);
      EXPECT_LE(got > exact ? got - exact : exact - got, 1u) << a << "*" << b;
    }
  EXPECT_EQ(mulUnorm8(255, 255), 255u);
  EXPECT_EQ(mulUnorm8(0, 200), 0u);
}

// --------------------------------------------------------------- context API

TEST(ContextApi, OwnsABufferOrRendersIntoTheCallers) {
  std::vector<uint8_t> mine(16 * 8 * 4, 7);
  ContextOptions o;
  o.width = 16;
  o.height = 8;
  o.colorBuffer = mine.data();
  Context ctx(o);
  ctx.makeCurrent();
  EXPECT_EQ(Context::current(), &ctx);
  Engine& e = ctx.engine();
  e.clearColor(1, 0, 0, 1);
  e.clear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(ctx.colorBuffer(), mine.data());
  EXPECT_EQ(mine[0], 255);
  EXPECT_EQ(mine[1], 0);
  // The viewport and scissor box start as the buffer's size.
  GLint vp[4];
  e.getIntegerv(GL_VIEWPORT, vp);
  EXPECT_EQ(vp[2], 16);
  EXPECT_EQ(vp[3], 8);
  Context::releaseCurrent();
  EXPECT_EQ(Context::current(), nullptr);
}

TEST(ContextApi, ModeOptionOverridesTheEnvironment) {
  ContextOptions o;
  o.width = 4;
  o.height = 4;
  o.mode = Mode::Exact;
  Context ctx(o);
  EXPECT_EQ(ctx.mode(), Mode::Exact);
  ctx.makeCurrent();
  EXPECT_NE(ctx.pipelineKey().find("mode=exact"), std::string::npos);
  Context::releaseCurrent();
}

TEST(ContextApi, PipelineKeyNamesOnlyWhatTheStateUses) {
  ContextOptions o;
  o.width = 4;
  o.height = 4;
  Context ctx(o);
  ctx.makeCurrent();
  Engine& e = ctx.engine();
  EXPECT_NE(ctx.pipelineKey().find("unlit"), std::string::npos);
  e.setEnabled(GL_LIGHTING, true);
  e.setEnabled(GL_LIGHT0, true);
  // One directional light and no specular material: the directional kernel without specular.
  EXPECT_NE(ctx.pipelineKey().find("light[dir-nospec]"), std::string::npos) << ctx.pipelineKey();
  const float pos[4] = {0, 0, 1, 1};
  e.light(GL_LIGHT0, GL_POSITION, pos, true);
  const float cutoff = 30;
  e.light(GL_LIGHT0, GL_SPOT_CUTOFF, &cutoff, false);
  EXPECT_NE(ctx.pipelineKey().find("light[pos+spot]"), std::string::npos) << ctx.pipelineKey();
  Context::releaseCurrent();
}

TEST(ContextApi, ErrorsLeaveStateUnchanged) {
  ContextOptions o;
  o.width = 4;
  o.height = 4;
  Context ctx(o);
  ctx.makeCurrent();
  Engine& e = ctx.engine();
  e.depthFunc(0x1234);
  EXPECT_EQ(e.getError(), GLenum(GL_INVALID_ENUM));
  GLint f = 0;
  e.getIntegerv(GL_DEPTH_FUNC, &f);
  EXPECT_EQ(f, GL_LESS);
  e.begin(GL_TRIANGLES);
  e.depthFunc(GL_GREATER);  // not allowed between Begin and End
  e.end();
  EXPECT_EQ(e.getError(), GLenum(GL_INVALID_OPERATION));
  e.getIntegerv(GL_DEPTH_FUNC, &f);
  EXPECT_EQ(f, GL_LESS);
  for (int i = 0; i < 40; ++i) e.pushMatrix();
  EXPECT_EQ(e.getError(), GLenum(GL_STACK_OVERFLOW));
  GLint depth = 0;
  e.getIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
  EXPECT_EQ(depth, 32);
  Context::releaseCurrent();
}

}  // namespace
}  // namespace fgl
