// Debian's unmodified libGLU.so.1 on fixedgl's libGL.so.1, against the same
// libGLU on Mesa's libOSMesa (llvmpipe), in one process (see glu_side.hpp):
// quadrics, the tessellator and the matrix helpers must give identical
// colour and depth buffers and identical matrices.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "glu_side.hpp"

using fgl::diff::Surface;
using fgl::glutest::GluSide;

namespace {

struct Frame {
  std::basic_string<unsigned char> color;
  std::basic_string<GLuint> depth;
  GLenum error = GL_NO_ERROR;
};

constexpr int kW = 160, kH = 160;

class GluTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (GluSide* s : {&fixedgl(), &mesa()}) ASSERT_TRUE(s->error.empty()) << s->name << ": " << s->error;
  }
  static GluSide& fixedgl() { return fgl::glutest::fixedglSide(); }
  static GluSide& mesa() { return fgl::glutest::mesaSide(); }

  // Runs draw on a fresh context of one side; returns its buffers and the first GL error.
  static Frame render(GluSide& s, const std::function<void(GluSide&)>& draw, int w = kW, int h = kH) {
    Surface surface(s.gl, w, h);
    EXPECT_TRUE(surface.ok()) << s.name;
    Frame f;
    if (!surface.ok()) return f;
    s.gl.glViewport(0, 0, w, h);
    s.gl.glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    s.gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw(s);
    f.error = s.gl.glGetError();
    f.color = surface.readColor();
    f.depth = surface.readDepth();
    return f;
  }

  // Both sides draw; colour and depth must be identical, and the picture must
  // not be empty (an empty one on both sides would mean GLU drew nowhere).
  static void expectSame(const std::string& what, const std::function<void(GluSide&)>& draw, int minCovered = 50) {
    const Frame a = render(fixedgl(), draw), b = render(mesa(), draw);
    EXPECT_EQ(a.error, GLenum(GL_NO_ERROR)) << what << ": fixedgl GL error";
    EXPECT_EQ(b.error, GLenum(GL_NO_ERROR)) << what << ": Mesa GL error";
    ASSERT_EQ(a.color.size(), b.color.size());
    int differ = 0, covered = 0, first = -1;
    for (size_t p = 0; p < a.color.size() / 4; ++p) {
      const bool d = std::memcmp(&a.color[p * 4], &b.color[p * 4], 4) != 0 || a.depth[p] != b.depth[p];
      if (d && first < 0) first = int(p);
      differ += d;
      covered += (b.color[p * 4] | b.color[p * 4 + 1] | b.color[p * 4 + 2]) != 0;
    }
    EXPECT_EQ(differ, 0) << what << ": " << differ << " pixels differ, first at x=" << first % kW
                         << " y=" << first / kW;
    EXPECT_GE(covered, minCovered) << what << ": too little drawn";
  }

  static const unsigned char* pixel(const Frame& f, int x, int y) { return &f.color[(size_t(y) * kW + x) * 4]; }
};

// The number of pixels whose colour or depth differs between two frames.
int differing(const Frame& a, const Frame& b) {
  if (a.color.size() != b.color.size() || a.depth.size() != b.depth.size()) return -1;
  int n = 0;
  for (size_t p = 0; p < a.depth.size(); ++p)
    n += std::memcmp(&a.color[p * 4], &b.color[p * 4], 4) != 0 || a.depth[p] != b.depth[p];
  return n;
}

void lightScene(GluSide& s) {
  const GLfloat pos[] = {1.0f, 2.0f, 3.0f, 0.0f};
  const GLfloat diffuse[] = {0.9f, 0.6f, 0.3f, 1.0f};
  const GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
  s.gl.glMatrixMode(GL_PROJECTION);
  s.gl.glLoadIdentity();
  s.gluPerspective(40.0, 1.0, 1.0, 20.0);
  s.gl.glMatrixMode(GL_MODELVIEW);
  s.gl.glLoadIdentity();
  s.gluLookAt(0.0, 1.0, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  s.gl.glLightfv(GL_LIGHT0, GL_POSITION, pos);
  s.gl.glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  s.gl.glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  s.gl.glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
  s.gl.glEnable(GL_LIGHT0);
  s.gl.glEnable(GL_DEPTH_TEST);
}

// ------------------------------------------------------------------ quadrics
struct QuadricCase {
  GLenum style, normals, orientation;
};

std::string styleName(GLenum e) {
  switch (e) {
    case GLU_FILL: return "fill";
    case GLU_LINE: return "line";
    case GLU_SILHOUETTE: return "silhouette";
    case GLU_POINT: return "point";
    case GLU_NONE: return "none";
    case GLU_FLAT: return "flat";
    case GLU_SMOOTH: return "smooth";
    case GLU_OUTSIDE: return "outside";
    case GLU_INSIDE: return "inside";
    default: return std::to_string(e);
  }
}

void PrintTo(const QuadricCase& c, std::ostream* os) {
  *os << styleName(c.style) << "/" << styleName(c.normals) << "/" << styleName(c.orientation);
}

class GluQuadric : public GluTest, public ::testing::WithParamInterface<QuadricCase> {};

TEST_P(GluQuadric, EveryShapeMatchesMesa) {
  const QuadricCase c = GetParam();
  const std::string what = styleName(c.style) + "/" + styleName(c.normals) + "/" + styleName(c.orientation);
  auto draw = [&](GluSide& s) {
    lightScene(s);
    if (c.normals != GLU_NONE) s.gl.glEnable(GL_LIGHTING);
    s.gl.glShadeModel(c.normals == GLU_FLAT ? GL_FLAT : GL_SMOOTH);
    s.gl.glColor3f(0.3f, 0.9f, 0.6f);
    GLUquadric* q = s.gluNewQuadric();
    ASSERT_NE(q, nullptr);
    s.gluQuadricDrawStyle(q, c.style);
    s.gluQuadricNormals(q, c.normals);
    s.gluQuadricOrientation(q, c.orientation);
    s.gl.glPushMatrix();
    s.gl.glTranslatef(-1.2f, 1.1f, 0.0f);
    s.gl.glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    s.gluSphere(q, 0.9, 14, 9);
    s.gl.glPopMatrix();
    s.gl.glPushMatrix();
    s.gl.glTranslatef(1.2f, 0.6f, 0.0f);
    s.gl.glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    s.gluCylinder(q, 0.7, 0.3, 1.2, 12, 3);
    s.gl.glPopMatrix();
    s.gl.glPushMatrix();
    s.gl.glTranslatef(-1.2f, -1.2f, 0.0f);
    s.gl.glRotatef(-40.0f, 1.0f, 0.0f, 0.0f);
    s.gluDisk(q, 0.3, 0.9, 16, 3);
    s.gl.glPopMatrix();
    s.gl.glPushMatrix();
    s.gl.glTranslatef(1.2f, -1.2f, 0.0f);
    s.gl.glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    s.gluPartialDisk(q, 0.2, 0.9, 16, 3, 30.0, 250.0);
    s.gl.glPopMatrix();
    s.gluDeleteQuadric(q);
  };
  expectSame(what, draw, c.style == GLU_POINT ? 40 : 200);
}

std::vector<QuadricCase> quadricCases() {
  std::vector<QuadricCase> v;
  for (GLenum style : {GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT})
    for (GLenum normals : {GLU_NONE, GLU_FLAT, GLU_SMOOTH})
      for (GLenum orientation : {GLU_OUTSIDE, GLU_INSIDE}) {
        // Not comparable: with GLU_SILHOUETTE or GLU_POINT and GLU_FLAT, Debian's libGLU
        // sends uninitialised normals for the cylinder's and sphere's lines
        // (traced: glNormal3f(4.6e-41, 4.6e-41, 0), glNormal3f(-2.4e+32,
        // -4.9e+32, 0)), different in each GLU instance, so lit pictures differ
        // by GLU's input, not by the GL. (GLU_POINT: the count of differing
        // pixels changes from run to run, the sign of uninitialised input.)
        if ((style == GLU_SILHOUETTE || style == GLU_POINT) && normals == GLU_FLAT) continue;
        v.push_back({style, normals, orientation});
      }
  return v;
}

INSTANTIATE_TEST_SUITE_P(AllStyles, GluQuadric, ::testing::ValuesIn(quadricCases()),
                         [](const ::testing::TestParamInfo<QuadricCase>& i) {
                           return styleName(i.param.style) + "_" + styleName(i.param.normals) + "_" +
                                  styleName(i.param.orientation);
                         });

// Orientation must change what lighting does: the inside-out sphere is lit
// from the other side, so its picture differs (on both implementations).
TEST_F(GluTest, QuadricOrientationFlipsNormals) {
  auto sphere = [](GLenum orientation) {
    return [orientation](GluSide& s) {
      lightScene(s);
      s.gl.glEnable(GL_LIGHTING);
      GLUquadric* q = s.gluNewQuadric();
      s.gluQuadricOrientation(q, orientation);
      s.gluSphere(q, 1.5, 20, 12);
      s.gluDeleteQuadric(q);
    };
  };
  const Frame out = render(fixedgl(), sphere(GLU_OUTSIDE)), in = render(fixedgl(), sphere(GLU_INSIDE));
  EXPECT_GT(differing(out, in), 1000);
  // Facing the light (upper right, towards the viewer) the outside sphere is bright, the inside one dark.
  const unsigned char* o = pixel(out, kW / 2 + 10, kH / 2 + 10);
  const unsigned char* i = pixel(in, kW / 2 + 10, kH / 2 + 10);
  EXPECT_GT(o[0], 100);
  EXPECT_LT(i[0], 20);
  expectSame("outside", sphere(GLU_OUTSIDE));
  expectSame("inside", sphere(GLU_INSIDE));
}

// ------------------------------------------------------------------ tessellator
// Callbacks with polygon data: they call this side's glBegin/glColor/glVertex,
// as a program's callbacks call glBegin/glVertex.
struct TessRun {
  GluSide* side = nullptr;
  std::deque<std::array<GLdouble, 3>> combined;  // vertices made by the combine callback (stable addresses)
  int primitives = 0, vertices = 0, combines = 0;
  GLenum error = 0;
};

void GLAPIENTRY tessBegin(GLenum type, void* data) {
  auto* r = static_cast<TessRun*>(data);
  ++r->primitives;
  r->side->gl.glBegin(type);
}
void GLAPIENTRY tessVertex(void* vertex, void* data) {
  auto* r = static_cast<TessRun*>(data);
  const auto* v = static_cast<const GLdouble*>(vertex);
  ++r->vertices;
  // a colour from the position: smooth shading shows the triangulation
  r->side->gl.glColor3f(float(v[0] / 100.0), float(v[1] / 100.0), 0.6f);
  r->side->glVertex3d(v[0], v[1], v[2]);
}
void GLAPIENTRY tessEnd(void* data) { static_cast<TessRun*>(data)->side->gl.glEnd(); }
void GLAPIENTRY tessCombine(GLdouble coords[3], void* [4], GLfloat [4], void** out, void* data) {
  auto* r = static_cast<TessRun*>(data);
  ++r->combines;
  r->combined.push_back({coords[0], coords[1], coords[2]});
  *out = r->combined.back().data();
}
void GLAPIENTRY tessError(GLenum error, void* data) { static_cast<TessRun*>(data)->error = error; }

// A concave outline (a notch in its top edge, counter-clockwise), a square
// hole (clockwise: winding 0 inside) and a counter-clockwise square
// overlapping the solid part (winding 2 there), in pixel coordinates.
const std::vector<std::vector<std::array<GLdouble, 3>>> kContours = {
    {{10, 10, 0}, {90, 10, 0}, {90, 90, 0}, {70, 90, 0}, {50, 70, 0}, {30, 90, 0}, {10, 90, 0}},
    {{35, 25, 0}, {35, 50, 0}, {65, 50, 0}, {65, 25, 0}},
    {{70, 20, 0}, {85, 20, 0}, {85, 45, 0}, {70, 45, 0}},
};

TessRun tessellate(GluSide& s, GLdouble winding, bool boundaryOnly) {
  TessRun run;
  run.side = &s;
  s.gl.glMatrixMode(GL_PROJECTION);
  s.gl.glLoadIdentity();
  s.glOrtho(0.0, 100.0, 0.0, 100.0, -1.0, 1.0);
  s.gl.glMatrixMode(GL_MODELVIEW);
  s.gl.glLoadIdentity();
  s.gl.glShadeModel(GL_SMOOTH);
  GLUtesselator* t = s.gluNewTess();
  using Fn = void(GLAPIENTRY*)();
  s.gluTessCallback(t, GLU_TESS_BEGIN_DATA, reinterpret_cast<Fn>(tessBegin));
  s.gluTessCallback(t, GLU_TESS_VERTEX_DATA, reinterpret_cast<Fn>(tessVertex));
  s.gluTessCallback(t, GLU_TESS_END_DATA, reinterpret_cast<Fn>(tessEnd));
  s.gluTessCallback(t, GLU_TESS_COMBINE_DATA, reinterpret_cast<Fn>(tessCombine));
  s.gluTessCallback(t, GLU_TESS_ERROR_DATA, reinterpret_cast<Fn>(tessError));
  s.gluTessProperty(t, GLU_TESS_WINDING_RULE, winding);
  s.gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, boundaryOnly ? GL_TRUE : GL_FALSE);
  s.gluTessNormal(t, 0.0, 0.0, 1.0);  // counter-clockwise in the xy plane = positive winding
  // GLU keeps the pointers until gluTessEndPolygon: copies that live long enough.
  std::vector<std::vector<std::array<GLdouble, 3>>> data = kContours;
  s.gluTessBeginPolygon(t, &run);
  for (auto& contour : data) {
    s.gluTessBeginContour(t);
    for (auto& v : contour) s.gluTessVertex(t, v.data(), v.data());
    s.gluTessEndContour(t);
  }
  s.gluTessEndPolygon(t);
  s.gluDeleteTess(t);
  return run;
}

struct WindingCase {
  const char* name;
  GLdouble rule;
  bool winding1, winding2;  // filled where the winding number is 1 / 2
};

void PrintTo(const WindingCase& c, std::ostream* os) { *os << c.name; }

class GluTessWinding : public GluTest, public ::testing::WithParamInterface<WindingCase> {};

TEST_P(GluTessWinding, ConcavePolygonWithHole) {
  const WindingCase c = GetParam();
  TessRun runs[2];
  int k = 0;
  auto draw = [&](GluSide& s) { runs[k++] = tessellate(s, c.rule, false); };
  const Frame a = render(fixedgl(), draw, 100, 100);
  const Frame b = render(mesa(), draw, 100, 100);
  EXPECT_EQ(a.error, GLenum(GL_NO_ERROR));
  EXPECT_EQ(runs[0].error, 0u) << reinterpret_cast<const char*>(fixedgl().gluErrorString(runs[0].error));
  EXPECT_EQ(runs[0].primitives, runs[1].primitives);
  EXPECT_EQ(runs[0].vertices, runs[1].vertices);
  EXPECT_EQ(differing(a, b), 0) << c.name << ": pixels differ from Mesa";
  auto filled = [&](int x, int y) {
    const unsigned char* p = &a.color[(size_t(y) * 100 + x) * 4];
    return (p[0] | p[1] | p[2]) != 0;
  };
  EXPECT_EQ(filled(20, 20), c.winding1) << c.name << ": winding 1";
  EXPECT_EQ(filled(77, 32), c.winding2) << c.name << ": winding 2 (overlap)";
  EXPECT_FALSE(filled(50, 37)) << c.name << ": the hole (winding 0)";
  EXPECT_FALSE(filled(50, 85)) << c.name << ": the notch (outside)";
  EXPECT_FALSE(filled(5, 5)) << c.name << ": outside";
  if (c.winding1 || c.winding2) {
    EXPECT_GT(runs[0].primitives, 0);
  } else {
    EXPECT_EQ(runs[0].primitives, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Rules, GluTessWinding,
                         ::testing::Values(WindingCase{"odd", GLU_TESS_WINDING_ODD, true, false},
                                           WindingCase{"nonzero", GLU_TESS_WINDING_NONZERO, true, true},
                                           WindingCase{"positive", GLU_TESS_WINDING_POSITIVE, true, true},
                                           WindingCase{"negative", GLU_TESS_WINDING_NEGATIVE, false, false},
                                           WindingCase{"abs_geq_two", GLU_TESS_WINDING_ABS_GEQ_TWO, false, true}),
                         [](const ::testing::TestParamInfo<WindingCase>& i) { return std::string(i.param.name); });

TEST_F(GluTest, TessBoundaryOnlyDrawsOutlines) {
  TessRun runs[2];
  int k = 0;
  auto draw = [&](GluSide& s) { runs[k++] = tessellate(s, GLU_TESS_WINDING_ODD, true); };
  const Frame a = render(fixedgl(), draw, 100, 100);
  const Frame b = render(mesa(), draw, 100, 100);
  EXPECT_EQ(differing(a, b), 0);
  EXPECT_GE(runs[0].primitives, 3);  // line loops: outline, hole, and the split overlap square
  const unsigned char* inside = &a.color[(20 * 100 + 20) * 4];
  EXPECT_EQ(inside[0] | inside[1] | inside[2], 0) << "boundary only must not fill";
  int lit = 0;
  for (size_t p = 0; p < a.color.size(); p += 4) lit += (a.color[p] | a.color[p + 1] | a.color[p + 2]) != 0;
  EXPECT_GT(lit, 200);
}

// ------------------------------------------------------------------ matrices
std::array<GLfloat, 16> matrix(GluSide& s, GLenum which) {
  std::array<GLfloat, 16> m{};
  s.gl.glGetFloatv(which, m.data());
  return m;
}

// Runs setup on a fresh context of each side and returns both sides' matrix.
std::array<std::array<GLfloat, 16>, 2> bothMatrices(GLenum mode, GLenum which, const std::function<void(GluSide&)>& setup) {
  std::array<std::array<GLfloat, 16>, 2> out{};
  int k = 0;
  for (GluSide* s : {&fgl::glutest::fixedglSide(), &fgl::glutest::mesaSide()}) {
    Surface surface(s->gl, 64, 64);
    s->gl.glMatrixMode(mode);
    s->gl.glLoadIdentity();
    setup(*s);
    out[k++] = matrix(*s, which);
    EXPECT_EQ(s->gl.glGetError(), GLenum(GL_NO_ERROR)) << s->name;
  }
  return out;
}

void expectBitIdentical(const std::array<std::array<GLfloat, 16>, 2>& m, const char* what) {
  for (int i = 0; i < 16; ++i) {
    std::uint32_t a, b;
    std::memcpy(&a, &m[0][i], 4);
    std::memcpy(&b, &m[1][i], 4);
    EXPECT_EQ(a, b) << what << " element " << i << ": fixedgl " << m[0][i] << ", Mesa " << m[1][i];
  }
}

TEST_F(GluTest, LookAtMatchesMesaAndTheDefinition) {
  const double cases[][9] = {{0, 0, 5, 0, 0, 0, 0, 1, 0},
                             {3, 4, 5, 0.5, -1, 0.25, 0, 1, 0},
                             {-2, 7, 1, 1, 1, 1, 0.3, 0.2, 1},
                             {1e-3, 10, 1e-3, 0, 0, 0, 0, 0, -1}};
  for (const auto& c : cases) {
    const auto m = bothMatrices(GL_MODELVIEW, GL_MODELVIEW_MATRIX,
                                [&](GluSide& s) { s.gluLookAt(c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8]); });
    expectBitIdentical(m, "gluLookAt");
    // The eye maps to the origin and the centre onto the -z axis.
    const auto& a = m[0];
    for (int row = 0; row < 3; ++row) {
      const double eyeRow = a[row] * c[0] + a[4 + row] * c[1] + a[8 + row] * c[2] + a[12 + row];
      EXPECT_NEAR(eyeRow, 0.0, 1e-4);
    }
    const double cz = a[2] * c[3] + a[6] * c[4] + a[10] * c[5] + a[14];
    const double cx = a[0] * c[3] + a[4] * c[4] + a[8] * c[5] + a[12];
    EXPECT_LT(cz, 0.0);
    EXPECT_NEAR(cx, 0.0, 1e-4);
  }
}

TEST_F(GluTest, PerspectiveOrtho2DPickMatchMesa) {
  const double persp[][4] = {{45, 1.0, 1, 100}, {60, 4.0 / 3.0, 0.1, 20}, {30, 0.5, 2, 3}, {90, 1.7, 0.01, 1e4}};
  for (const auto& p : persp) {
    const auto m = bothMatrices(GL_PROJECTION, GL_PROJECTION_MATRIX, [&](GluSide& s) { s.gluPerspective(p[0], p[1], p[2], p[3]); });
    expectBitIdentical(m, "gluPerspective");
    const double f = 1.0 / std::tan(p[0] * M_PI / 360.0);
    EXPECT_NEAR(m[0][5], f, 1e-5 * f);
    EXPECT_NEAR(m[0][0], f / p[1], 1e-5 * f / p[1]);
    EXPECT_FLOAT_EQ(m[0][11], -1.0f);
  }
  const double ortho[][4] = {{0, 640, 0, 480}, {-1, 1, -1, 1}, {-3.5, 2.25, 10, -10}};
  for (const auto& o : ortho) {
    const auto m = bothMatrices(GL_PROJECTION, GL_PROJECTION_MATRIX, [&](GluSide& s) { s.gluOrtho2D(o[0], o[1], o[2], o[3]); });
    expectBitIdentical(m, "gluOrtho2D");
    // gluOrtho2D is glOrtho with near -1, far 1.
    const auto g = bothMatrices(GL_PROJECTION, GL_PROJECTION_MATRIX, [&](GluSide& s) { s.glOrtho(o[0], o[1], o[2], o[3], -1, 1); });
    expectBitIdentical({m[0], g[0]}, "gluOrtho2D = glOrtho(.., -1, 1)");
  }
  const GLint viewport[4] = {0, 0, 200, 150};
  const double picks[][4] = {{100, 75, 5, 5}, {10.5, 140.25, 3, 2}, {199, 1, 20, 20}};
  for (const auto& p : picks) {
    const auto m = bothMatrices(GL_PROJECTION, GL_PROJECTION_MATRIX, [&](GluSide& s) {
      GLint vp[4];
      std::memcpy(vp, viewport, sizeof vp);
      s.gluPickMatrix(p[0], p[1], p[2], p[3], vp);
      s.gluPerspective(50.0, 200.0 / 150.0, 1.0, 10.0);
    });
    expectBitIdentical(m, "gluPickMatrix");
  }
}

// The matrices drive rendering: a scene set up only with GLU matrix helpers.
TEST_F(GluTest, SceneThroughGluMatricesMatchesMesa) {
  expectSame("gluLookAt + gluPerspective scene", [](GluSide& s) {
    lightScene(s);
    s.gl.glEnable(GL_LIGHTING);
    GLUquadric* q = s.gluNewQuadric();
    s.gluCylinder(q, 1.0, 1.0, 2.0, 24, 4);
    s.gluDeleteQuadric(q);
  });
  // A pick region around the centre enlarges it to the whole viewport.
  expectSame("gluPickMatrix scene", [](GluSide& s) {
    GLint vp[4] = {0, 0, kW, kH};
    s.gl.glMatrixMode(GL_PROJECTION);
    s.gl.glLoadIdentity();
    s.gluPickMatrix(kW / 2.0, kH / 2.0, 40.0, 40.0, vp);
    s.gluPerspective(40.0, 1.0, 1.0, 20.0);
    s.gl.glMatrixMode(GL_MODELVIEW);
    s.gl.glLoadIdentity();
    s.gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    s.gl.glEnable(GL_DEPTH_TEST);
    GLUquadric* q = s.gluNewQuadric();
    s.gl.glColor3f(1.0f, 0.5f, 0.2f);
    s.gluQuadricDrawStyle(q, GLU_LINE);
    s.gluSphere(q, 1.0, 16, 12);
    s.gluDeleteQuadric(q);
  });
}

TEST_F(GluTest, ProjectUnProjectRoundTrips) {
  const GLdouble points[][3] = {{0, 0, 0}, {0.5, -0.25, 0.75}, {-1, 1, -1}, {0.9, 0.9, 0.1}, {-0.3, -0.8, 0.4}};
  struct Result {
    GLdouble win[5][3];
  } results[2]{};
  int k = 0;
  Frame frames[2];
  for (GluSide* s : {&fixedgl(), &mesa()}) {
    frames[k] = render(*s, [&](GluSide& side) {
      side.gl.glMatrixMode(GL_PROJECTION);
      side.gl.glLoadIdentity();
      side.gluPerspective(50.0, 1.0, 1.0, 20.0);
      side.gl.glMatrixMode(GL_MODELVIEW);
      side.gl.glLoadIdentity();
      side.gluLookAt(1.0, 2.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
      side.gl.glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
      GLdouble model[16], proj[16];
      GLint view[4];
      side.gl.glGetDoublev(GL_MODELVIEW_MATRIX, model);
      side.gl.glGetDoublev(GL_PROJECTION_MATRIX, proj);
      side.gl.glGetIntegerv(GL_VIEWPORT, view);
      side.gl.glColor3f(1.0f, 1.0f, 1.0f);
      side.gl.glBegin(GL_POINTS);
      for (int i = 0; i < 5; ++i) {
        GLdouble* w = results[k].win[i];
        ASSERT_EQ(side.gluProject(points[i][0], points[i][1], points[i][2], model, proj, view, &w[0], &w[1], &w[2]), GL_TRUE);
        GLdouble o[3];
        ASSERT_EQ(side.gluUnProject(w[0], w[1], w[2], model, proj, view, &o[0], &o[1], &o[2]), GL_TRUE);
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(o[j], points[i][j], 1e-5) << side.name << " point " << i;
        side.glVertex3d(points[i][0], points[i][1], points[i][2]);
      }
      side.gl.glEnd();
    });
    ++k;
  }
  EXPECT_EQ(differing(frames[0], frames[1]), 0);
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 3; ++j)
      EXPECT_EQ(results[0].win[i][j], results[1].win[i][j]) << "gluProject point " << i << " coordinate " << j;
    // The point GL drew is where gluProject said it would be.
    const int x = int(std::floor(results[0].win[i][0])), y = int(std::floor(results[0].win[i][1]));
    ASSERT_TRUE(x >= 0 && x < kW && y >= 0 && y < kH);
    EXPECT_EQ(pixel(frames[0], x, y)[0], 255) << "point " << i << " at " << x << "," << y;
  }
}

// ------------------------------------------------------------------ features fixedgl lacks yet
// These run GLU paths that need GL features fixedgl does not have yet. Each
// skips, naming the feature, while fixedgl's entry points still record
// GL_INVALID_OPERATION (the unimplemented-stub signature); once the feature
// lands the same test compares with Mesa without any edit.
TEST_F(GluTest, NurbsSurfaceMatchesMesa) {
  auto draw = [](GluSide& s) {
    lightScene(s);
    s.gl.glEnable(GL_LIGHTING);
    s.gl.glEnable(GL_AUTO_NORMAL);
    GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    GLfloat ctl[4][4][3];
    for (int u = 0; u < 4; ++u)
      for (int v = 0; v < 4; ++v) {
        ctl[u][v][0] = 0.8f * (float(u) - 1.5f);
        ctl[u][v][1] = 0.8f * (float(v) - 1.5f);
        ctl[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 1.5f : -0.5f;
      }
    GLUnurbs* n = s.gluNewNurbsRenderer();
    s.gluNurbsProperty(n, GLU_SAMPLING_TOLERANCE, 25.0f);
    s.gluNurbsProperty(n, GLU_DISPLAY_MODE, GLU_FILL);
    s.gluBeginSurface(n);
    s.gluNurbsSurface(n, 8, knots, 8, knots, 4 * 3, 3, &ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    s.gluEndSurface(n);
    s.gluDeleteNurbsRenderer(n);
  };
  const Frame probe = render(fixedgl(), draw);
  if (probe.error == GL_INVALID_OPERATION)
    GTEST_SKIP() << "fixedgl has no evaluators yet (glMap2f / glMapGrid2f / glEvalMesh2, which GLU's NURBS renderer uses)";
  expectSame("gluNurbsSurface", draw);
}

TEST_F(GluTest, Build2DMipmapsMatchesMesa) {
  auto draw = [](GluSide& s) {
    // A 20x12 checkerboard: not a power of two, so GLU rescales it, then builds every level.
    std::vector<GLubyte> image(20 * 12 * 3);
    for (int y = 0; y < 12; ++y)
      for (int x = 0; x < 20; ++x) {
        GLubyte* p = &image[size_t(y * 20 + x) * 3];
        const bool on = ((x / 4) + (y / 3)) % 2 == 0;
        p[0] = on ? 255 : 30;
        p[1] = on ? 200 : 60;
        p[2] = on ? 40 : 160;
      }
    GLuint tex = 0;
    s.glGenTextures(1, &tex);
    s.glBindTexture(GL_TEXTURE_2D, tex);
    ASSERT_EQ(s.gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 20, 12, GL_RGB, GL_UNSIGNED_BYTE, image.data()), 0);
    s.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    s.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    s.gl.glEnable(GL_TEXTURE_2D);
    s.gl.glMatrixMode(GL_PROJECTION);
    s.gl.glLoadIdentity();
    s.gluPerspective(60.0, 1.0, 0.5, 50.0);
    s.gl.glMatrixMode(GL_MODELVIEW);
    s.gl.glLoadIdentity();
    s.gl.glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);  // a receding floor: many mipmap levels in view
    s.gl.glBegin(GL_QUADS);
    s.glTexCoord2f(0, 0);
    s.gl.glVertex3f(-10, -10, -1);
    s.glTexCoord2f(8, 0);
    s.gl.glVertex3f(10, -10, -1);
    s.glTexCoord2f(8, 8);
    s.gl.glVertex3f(10, 10, -1);
    s.glTexCoord2f(0, 8);
    s.gl.glVertex3f(-10, 10, -1);
    s.gl.glEnd();
  };
  const Frame probe = render(fixedgl(), draw);
  if (probe.error == GL_INVALID_OPERATION)
    GTEST_SKIP() << "fixedgl has no textures yet (glTexImage2D / glBindTexture, which gluBuild2DMipmaps and the draw need)";
  expectSame("gluBuild2DMipmaps", draw);
}

}  // namespace
