// Evaluators on fixedgl against Mesa (llvmpipe): Bezier curves and surfaces
// drawn with glEvalCoord / glEvalPoint / glEvalMesh, compared bit for bit
// (colour and depth), plus the evaluator state and errors compared call by call.
#include <sstream>
#include <string>
#include <vector>

#include "diff_harness.hpp"

namespace fgl::diff {
namespace {

void orthoSetup(GlApi& gl) {
  gl.glClearColor(0, 0, 0, 0);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glOrtho(-1, 1, -1, 1, -1, 1);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
}

// Random control points of `order` points with `comps` components, spread over the view.
std::vector<float> curvePoints(std::mt19937& r, int order, int comps) {
  std::vector<float> p;
  for (int i = 0; i < order; ++i)
    for (int k = 0; k < comps; ++k)
      p.push_back(k == 3 ? uni(r, 0.6f, 1.6f) : k == 2 ? uni(r, -0.8f, 0.8f) : uni(r, -0.9f, 0.9f));
  return p;
}

std::vector<float> colourPoints(std::mt19937& r, int order) {
  std::vector<float> p;
  for (int i = 0; i < order * 4; ++i) p.push_back(uni(r, 0, 1));
  return p;
}

// A bumpy patch over [-0.9, 0.9]^2, z in front of the perspective camera; w varies for 4 components.
std::vector<float> patchPoints(std::mt19937& r, int uorder, int vorder, int comps) {
  std::vector<float> p;
  for (int i = 0; i < uorder; ++i)
    for (int j = 0; j < vorder; ++j) {
      const float w = comps == 4 ? uni(r, 0.7f, 1.4f) : 1.0f;
      const float x = uorder > 1 ? -0.9f + 1.8f * float(i) / float(uorder - 1) : 0.0f;
      const float y = vorder > 1 ? -0.9f + 1.8f * float(j) / float(vorder - 1) : 0.0f;
      p.push_back(w * (x + uni(r, -0.1f, 0.1f)));
      p.push_back(w * (y + uni(r, -0.1f, 0.1f)));
      p.push_back(w * (-4.0f + uni(r, -0.8f, 0.8f)));
      if (comps == 4) p.push_back(w);
    }
  return p;
}

// ---------------------------------------------------------------- curves

TEST_F(Differential, EvalCurvesEveryOrder) {
  for (int order = 1; order <= 8; ++order)
    for (int variant = 0; variant < 4; ++variant) {
      const bool four = variant & 1, colour = variant & 2;
      const Diff d = compareScene([&](GlApi& gl) {
        orthoSetup(gl);
        std::mt19937 r(unsigned(order * 31 + variant));
        const int comps = four ? 4 : 3;
        const std::vector<float> p = curvePoints(r, order, comps);
        const GLenum target = four ? GL_MAP1_VERTEX_4 : GL_MAP1_VERTEX_3;
        gl.glMap1f(target, 0, 1, comps, order, p.data());
        gl.glEnable(target);
        gl.glColor3f(0.9f, 0.8f, 0.2f);
        if (colour) {
          const std::vector<float> c = colourPoints(r, order);
          gl.glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, order, c.data());
          gl.glEnable(GL_MAP1_COLOR_4);
        }
        const std::vector<float> t = curvePoints(r, order, 2);
        gl.glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 1, 2, order, t.data());
        gl.glEnable(GL_MAP1_TEXTURE_COORD_2);
        // A strip by glEvalCoord, a mesh by glEvalMesh1 in both modes.
        gl.glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= 40; ++i) gl.glEvalCoord1f(float(i) / 40.0f);
        gl.glEnd();
        gl.glMapGrid1f(23, 0.0f, 1.0f);
        gl.glTranslatef(0.03f, -0.05f, 0);
        gl.glEvalMesh1(GL_LINE, 0, 23);
        gl.glPointSize(3);
        gl.glTranslatef(0.03f, 0.1f, 0);
        gl.glEvalMesh1(GL_POINT, 2, 20);
      });
      if (order > 1) {
        EXPECT_GT(d.drawn, 40u) << "order " << order << " variant " << variant;
      }
      EXPECT_IDENTICAL(d, "curve order " << order << " variant " << variant);
    }
}

// ---------------------------------------------------------------- surfaces

struct SurfaceCase {
  int uorder, vorder, comps;
  GLenum meshMode;
  bool lit, autoNormal, colour;
};

void drawSurface(GlApi& gl, const SurfaceCase& c, uint32_t seed) {
  perspectiveSetup(gl);
  gl.glEnable(GL_DEPTH_TEST);
  std::mt19937 r(seed);
  if (c.lit) {
    LightingConfig{seed}.apply(gl);
  }
  const std::vector<float> p = patchPoints(r, c.uorder, c.vorder, c.comps);
  const GLenum target = c.comps == 4 ? GL_MAP2_VERTEX_4 : GL_MAP2_VERTEX_3;
  gl.glMap2f(target, 0, 1, c.comps * c.vorder, c.uorder, 0, 1, c.comps, c.vorder, p.data());
  gl.glEnable(target);
  if (c.autoNormal) gl.glEnable(GL_AUTO_NORMAL);
  if (c.colour) {
    std::vector<float> col;
    for (int i = 0; i < c.uorder * c.vorder * 4; ++i) col.push_back(uni(r, 0, 1));
    gl.glMap2f(GL_MAP2_COLOR_4, 0, 1, 4 * c.vorder, c.uorder, 0, 1, 4, c.vorder, col.data());
    gl.glEnable(GL_MAP2_COLOR_4);
  } else {
    gl.glColor3f(0.3f, 0.7f, 0.9f);
  }
  gl.glPointSize(2);
  gl.glMapGrid2f(13, 0.0f, 1.0f, 9, 0.0f, 1.0f);
  gl.glEvalMesh2(c.meshMode, 0, 13, 0, 9);
}

TEST_F(Differential, EvalSurfacesMeshModes) {
  const int orders[][2] = {{2, 2}, {3, 3}, {4, 4}, {2, 5}, {5, 2}, {3, 6}, {6, 3}, {4, 7}, {8, 5}};
  int caseIndex = 0;
  for (const auto& o : orders)
    for (GLenum mode : {GL_POINT, GL_LINE, GL_FILL})
      for (int variant = 0; variant < 4; ++variant) {
        const SurfaceCase c{o[0], o[1], (variant & 1) ? 4 : 3, mode, variant >= 2, variant >= 2, variant == 1};
        const uint32_t seed = uint32_t(100 + caseIndex++);
        const Diff d = compareScene([&](GlApi& gl) { drawSurface(gl, c, seed); });
        EXPECT_GT(d.drawn, 20u) << "orders " << o[0] << "x" << o[1] << " mode " << mode << " variant " << variant;
        EXPECT_IDENTICAL(d, "surface " << o[0] << "x" << o[1] << " mode " << mode << " variant " << variant);
      }
}

// Degenerate orders (a curve in one direction) without GL_AUTO_NORMAL.
TEST_F(Differential, EvalSurfacesOrderOneDirection) {
  const int orders[][2] = {{1, 4}, {4, 1}, {1, 1}, {1, 2}, {3, 1}};
  for (const auto& o : orders) {
    const SurfaceCase c{o[0], o[1], 3, GL_LINE, false, false, true};
    const Diff d = compareScene([&](GlApi& gl) {
      drawSurface(gl, c, 7);
      gl.glPointSize(4);
      gl.glEvalMesh2(GL_POINT, 0, 13, 0, 9);
    });
    EXPECT_IDENTICAL(d, "surface " << o[0] << "x" << o[1]);
  }
}

// A GL_MAP2_NORMAL map lights the surface; with GL_AUTO_NORMAL too, the automatic normal wins.
TEST_F(Differential, EvalNormalMap) {
  for (int variant = 0; variant < 3; ++variant) {
    const Diff d = compareScene([&](GlApi& gl) {
      const SurfaceCase c{4, 4, 3, GL_FILL, true, variant == 2, false};
      perspectiveSetup(gl);
      std::mt19937 r(55u + unsigned(variant));
      std::vector<float> n;
      for (int i = 0; i < 3 * 3 * 3; ++i) n.push_back(uni(r, -1, 1) + (i % 3 == 2 ? 1.5f : 0.0f));
      gl.glMap2f(GL_MAP2_NORMAL, 0, 1, 9, 3, 0, 1, 3, 3, n.data());
      gl.glEnable(GL_MAP2_NORMAL);
      if (variant == 1) gl.glEnable(GL_NORMALIZE);
      gl.glNormal3f(0.2f, 0.1f, 1.0f);  // the current normal, unchanged by the evaluation
      drawSurface(gl, c, 77u + unsigned(variant));
    });
    EXPECT_GT(d.drawn, 500u) << "variant " << variant;
    EXPECT_IDENTICAL(d, "normal map variant " << variant);
  }
}

// ---------------------------------------------------------------- mixed, domains, lists

// glEvalCoord / glEvalPoint between ordinary vertices: they take the current
// colour and normal where no map gives one, and leave the current values alone.
TEST_F(Differential, EvalMixedWithImmediateVertices) {
  for (int variant = 0; variant < 4; ++variant) {
    const Diff d = compareScene([&](GlApi& gl) {
      orthoSetup(gl);
      std::mt19937 r(900u + unsigned(variant));
      const std::vector<float> p = curvePoints(r, 4, 3), c = colourPoints(r, 4);
      gl.glMap1f(GL_MAP1_VERTEX_3, -1, 2, 3, 4, p.data());
      gl.glEnable(GL_MAP1_VERTEX_3);
      if (variant & 1) {
        gl.glMap1f(GL_MAP1_COLOR_4, -1, 2, 4, 4, c.data());
        gl.glEnable(GL_MAP1_COLOR_4);
      }
      if (variant & 2) gl.glShadeModel(GL_FLAT);
      gl.glMapGrid1f(10, -1, 2);
      gl.glBegin(variant & 2 ? GL_TRIANGLE_FAN : GL_LINE_LOOP);
      gl.glColor3f(1, 0, 0);
      gl.glVertex2f(-0.9f, -0.9f);
      for (int i = 0; i <= 10; i += 2) gl.glEvalPoint1(i);
      gl.glColor3f(0, 1, 0);
      gl.glVertex2f(0.9f, -0.8f);
      gl.glEvalCoord1f(0.25f);
      gl.glVertex2f(0.8f, 0.9f);  // still green
      gl.glEnd();
      gl.glBegin(GL_QUADS);  // after the block: the current colour is the last glColor
      gl.glVertex2f(-0.2f, -0.2f);
      gl.glVertex2f(0.0f, -0.2f);
      gl.glVertex2f(0.0f, 0.0f);
      gl.glVertex2f(-0.2f, 0.0f);
      gl.glEnd();
    });
    EXPECT_GT(d.drawn, 30u) << "variant " << variant;
    EXPECT_IDENTICAL(d, "mixed variant " << variant);
  }
}

// Domains other than [0, 1] (reversed, offset, a grid over part of it), doubles.
TEST_F(Differential, EvalDomainsAndDoubles) {
  for (int variant = 0; variant < 4; ++variant) {
    const Diff d = compareScene([&](GlApi& gl) {
      perspectiveSetup(gl);
      gl.glEnable(GL_DEPTH_TEST);
      gl.glEnable(GL_LIGHTING);
      gl.glEnable(GL_LIGHT0);
      gl.glEnable(GL_AUTO_NORMAL);
      std::mt19937 r(300u + unsigned(variant));
      const std::vector<float> pf = patchPoints(r, 4, 3, 3);
      const std::vector<double> pd(pf.begin(), pf.end());
      const double u1 = variant & 1 ? 5.0 : -2.5, u2 = variant & 1 ? -1.0 : 3.25;
      const double v1 = 0.3, v2 = variant & 2 ? -7.0 : 11.0;
      gl.glMap2d(GL_MAP2_VERTEX_3, u1, u2, 9, 4, v1, v2, 3, 3, pd.data());
      gl.glEnable(GL_MAP2_VERTEX_3);
      gl.glMapGrid2d(17, u1 + 0.3 * (u2 - u1), u2, 11, v1, v1 + 0.8 * (v2 - v1));
      gl.glEvalMesh2(GL_FILL, 0, 17, 0, 11);
      gl.glDisable(GL_LIGHTING);
      gl.glBegin(GL_POINTS);
      const double uv[2] = {u1, v2};
      gl.glEvalCoord2dv(uv);
      gl.glEvalPoint2(3, 4);
      gl.glEnd();
    });
    EXPECT_GT(d.drawn, 300u) << "variant " << variant;
    EXPECT_IDENTICAL(d, "domains variant " << variant);
  }
}

// Maps, grids and meshes compiled into lists (the points copied at compile
// time), glEvalCoord inside a compiled glBegin/glEnd, GL_COMPILE_AND_EXECUTE.
TEST_F(Differential, EvalInDisplayLists) {
  for (int variant = 0; variant < 2; ++variant) {
    const Diff d = compareScene([&](GlApi& gl) {
      perspectiveSetup(gl);
      gl.glEnable(GL_DEPTH_TEST);
      gl.glEnable(GL_LIGHTING);
      gl.glEnable(GL_LIGHT0);
      gl.glEnable(GL_COLOR_MATERIAL);
      std::mt19937 r(500u + unsigned(variant));
      std::vector<float> p = patchPoints(r, 3, 4, 3);
      std::vector<float> c;
      for (int i = 0; i < 3 * 4 * 4; ++i) c.push_back(uni(r, 0, 1));
      const GLenum mode = variant ? GL_COMPILE_AND_EXECUTE : GL_COMPILE;
      gl.glNewList(1, mode);
      gl.glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 3, 0, 1, 3, 4, p.data());
      gl.glMap2f(GL_MAP2_COLOR_4, 0, 1, 16, 3, 0, 1, 4, 4, c.data());
      gl.glEnable(GL_MAP2_VERTEX_3);
      gl.glEnable(GL_MAP2_COLOR_4);
      gl.glEnable(GL_AUTO_NORMAL);
      gl.glMapGrid2f(8, 0, 1, 6, 0, 1);
      gl.glEvalMesh2(GL_FILL, 0, 8, 1, 6);
      gl.glEndList();
      // Changing the caller's arrays and the maps after compiling changes nothing in the list.
      for (float& x : p) x *= 0.5f;
      gl.glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 3, 0, 1, 3, 4, p.data());
      // GL_COMPILE only: glEvalCoord inside a GL_COMPILE_AND_EXECUTE glBegin/glEnd
      // recurses without end in the list compiler's executed fallback (engine_lists.cpp).
      // glColor4f, not glColor3f: after a 3-component colour the reference's first
      // evaluated colour widens its vertex and leaves the current alpha at a stale value.
      gl.glNewList(2, GL_COMPILE);
      gl.glDisable(GL_LIGHTING);
      gl.glBegin(GL_LINE_STRIP);
      gl.glColor4f(1, 1, 1, 1);
      gl.glVertex3f(-0.9f, -0.9f, -3);
      for (int i = 0; i <= 8; ++i) gl.glEvalCoord2f(float(i) / 8.0f, 0.5f);
      gl.glEvalPoint2(2, 2);
      gl.glVertex3f(0.9f, 0.9f, -3);
      gl.glEnd();
      gl.glEnable(GL_LIGHTING);
      gl.glEndList();
      gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      gl.glTranslatef(0.1f, 0, 0);
      gl.glCallList(1);
      gl.glTranslatef(-0.2f, 0.1f, 0);
      gl.glCallList(2);
    });
    EXPECT_GT(d.drawn, 300u) << "variant " << variant;
    EXPECT_IDENTICAL(d, "list variant " << variant);
  }
}

// ---------------------------------------------------------------- state and errors

// Runs `steps` on a context of `gl`, logging each step's GL error and the queries it adds.
std::string stateLog(GlApi& gl, const std::function<void(GlApi&, std::ostringstream&)>& steps) {
  Surface s(gl, 16, 16);
  std::ostringstream log;
  steps(gl, log);
  return log.str();
}

void logError(GlApi& gl, std::ostringstream& log, const char* what) { log << what << ": 0x" << std::hex << gl.glGetError() << std::dec << "\n"; }

void logMap(GlApi& gl, std::ostringstream& log, GLenum target) {
  float f[1024];
  double d[1024];
  GLint i[1024];
  for (GLenum q : {GL_ORDER, GL_DOMAIN, GL_COEFF}) {
    std::fill(std::begin(f), std::end(f), -77.0f);
    std::fill(std::begin(d), std::end(d), -77.0);
    std::fill(std::begin(i), std::end(i), -77);
    gl.glGetMapfv(target, q, f);
    gl.glGetMapdv(target, q, d);
    gl.glGetMapiv(target, q, i);
    log << "map 0x" << std::hex << target << " q 0x" << q << std::dec << ":";
    for (int k = 0; k < 1024 && (f[k] != -77.0f || d[k] != -77.0 || i[k] != -77); ++k)
      log << " " << f[k] << "/" << d[k] << "/" << i[k];
    log << "\n";
  }
  logError(gl, log, "getmap");
}

void logGrid(GlApi& gl, std::ostringstream& log) {
  for (GLenum q : {GL_MAP1_GRID_DOMAIN, GL_MAP1_GRID_SEGMENTS, GL_MAP2_GRID_DOMAIN, GL_MAP2_GRID_SEGMENTS, GL_MAX_EVAL_ORDER,
                   GL_AUTO_NORMAL, GL_MAP1_VERTEX_3, GL_MAP2_TEXTURE_COORD_4}) {
    float f[4] = {-9, -9, -9, -9};
    GLint i[4] = {-9, -9, -9, -9};
    GLboolean b[4] = {7, 7, 7, 7};
    gl.glGetFloatv(q, f);
    gl.glGetIntegerv(q, i);
    gl.glGetBooleanv(q, b);
    log << "get 0x" << std::hex << q << std::dec << ":";
    for (int k = 0; k < 4; ++k) log << " " << f[k] << "/" << i[k] << "/" << int(b[k]);
    log << " enabled " << int(gl.glIsEnabled(q)) << "\n";
    gl.glGetError();  // glIsEnabled of a non-capability
  }
}

TEST_F(Differential, EvalStateAndErrors) {
  auto steps = [](GlApi& gl, std::ostringstream& log) {
    logGrid(gl, log);
    for (GLenum t : {GL_MAP1_VERTEX_3, GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_TEXTURE_COORD_3, GL_MAP2_VERTEX_4,
                     GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1})
      logMap(gl, log, t);
    static const float pts[64] = {1.25f, -2.5f, 3.75f, 0.5f, 4.5f, -5.5f, 6.49f, 7.51f, 8.5f, -9.5f, 10, 11, 12, 13, 14, 15};
    const double dpts[16] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6};
    gl.glMap1f(GL_MAP1_VERTEX_3, -1.5f, 2.5f, 4, 3, pts);
    logError(gl, log, "map1 ok stride 4");
    logMap(gl, log, GL_MAP1_VERTEX_3);
    gl.glMap1d(GL_MAP1_COLOR_4, 0.5, -2.5, 4, 2, dpts);
    logError(gl, log, "map1d ok");
    logMap(gl, log, GL_MAP1_COLOR_4);
    gl.glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 2, 2, 2, -1, 1, 4, 3, pts);
    logError(gl, log, "map2 ok swapped strides");
    logMap(gl, log, GL_MAP2_TEXTURE_COORD_2);
    gl.glMap2d(GL_MAP2_INDEX, 1, 2, 3, 2, 3, 4, 1, 3, dpts);
    logError(gl, log, "map2d index");
    logMap(gl, log, GL_MAP2_INDEX);
    // Errors, each alone.
    gl.glMap1f(GL_MAP1_VERTEX_3, 1, 1, 3, 2, pts);
    logError(gl, log, "map1 u1 == u2");
    gl.glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, pts);
    logError(gl, log, "map1 order 0");
    gl.glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 31, pts);
    logError(gl, log, "map1 order 31");
    gl.glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 30, nullptr);
    logError(gl, log, "map1 null");
    gl.glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, pts);
    logError(gl, log, "map1 stride");
    gl.glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, pts);
    logError(gl, log, "map1 with map2 target");
    gl.glMap1f(GL_TRIANGLES, 0, 1, 3, 2, pts);
    logError(gl, log, "map1 bad target");
    gl.glMap1f(0x1234, 1, 1, 0, 0, nullptr);
    logError(gl, log, "map1 all bad");
    gl.glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 2, 2, 3, 2, pts);
    logError(gl, log, "map2 v1 == v2");
    gl.glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 3, 40, pts);
    logError(gl, log, "map2 vorder");
    gl.glMap2f(GL_MAP2_VERTEX_3, 0, 1, 2, 2, 0, 1, 3, 2, pts);
    logError(gl, log, "map2 ustride");
    gl.glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, -3, 2, pts);
    logError(gl, log, "map2 vstride");
    gl.glMap2f(GL_MAP1_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, pts);
    logError(gl, log, "map2 with map1 target");
    gl.glGetMapfv(GL_TRIANGLES, GL_COEFF, nullptr);
    logError(gl, log, "getmap bad target");
    float f[8];
    gl.glGetMapfv(GL_MAP1_VERTEX_3, GL_VERTEX_ARRAY, f);
    logError(gl, log, "getmap bad query");
    gl.glMapGrid1f(0, 0, 1);
    logError(gl, log, "grid1 0");
    gl.glMapGrid2f(3, 0, 1, -1, 0, 1);
    logError(gl, log, "grid2 vn");
    gl.glMapGrid1d(7, -2.5, 4.25);
    gl.glMapGrid2f(5, 0.49f, -3.5f, 9, 2.5f, 1.5f);
    logError(gl, log, "grids ok");
    logGrid(gl, log);
    gl.glEvalMesh1(GL_FILL, 0, 3);
    logError(gl, log, "mesh1 fill");
    gl.glEvalMesh2(GL_TRIANGLES, 0, 3, 0, 3);
    logError(gl, log, "mesh2 bad mode");
    gl.glEvalMesh2(GL_FILL, 5, 0, 3, 0);
    logError(gl, log, "mesh2 empty, map disabled");
    gl.glEnable(GL_MAP1_VERTEX_3);
    gl.glEnable(GL_AUTO_NORMAL);
    gl.glEnable(GL_MAP2_INDEX);
    logGrid(gl, log);
    gl.glEvalMesh1(GL_LINE, 3, 1);
    logError(gl, log, "mesh1 empty");
    // Inside glBegin/glEnd: the coordinates and points are allowed, the rest is not.
    float cur[4];
    gl.glColor4f(0.25f, 0.5f, 0.75f, 1);
    gl.glEnable(GL_MAP1_COLOR_4);
    gl.glBegin(GL_POINTS);
    gl.glEvalCoord1f(0.3f);
    gl.glEvalPoint1(2);
    gl.glEvalCoord1d(0.7);
    const float one = 0.1f;
    gl.glEvalCoord1fv(&one);
    gl.glEvalCoord2f(0.2f, 0.4f);
    gl.glEvalPoint2(1, 1);
    logError(gl, log, "evalcoord inside begin");
    gl.glEvalMesh1(GL_POINT, 0, 2);
    logError(gl, log, "mesh inside begin");
    gl.glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, pts);
    logError(gl, log, "map inside begin");
    gl.glMapGrid1f(4, 0, 1);
    logError(gl, log, "grid inside begin");
    gl.glGetMapfv(GL_MAP1_VERTEX_3, GL_ORDER, f);
    logError(gl, log, "getmap inside begin");
    gl.glEnd();
    gl.glGetFloatv(GL_CURRENT_COLOR, cur);
    log << "current colour " << cur[0] << " " << cur[1] << " " << cur[2] << " " << cur[3] << "\n";
    gl.glEvalCoord1f(0.5f);  // outside glBegin/glEnd
    logError(gl, log, "evalcoord outside");
    // A list compiles the calls without checking them; execution raises the errors.
    gl.glNewList(3, GL_COMPILE);
    gl.glMap1f(0x1234, 0, 1, 3, 2, pts);
    gl.glMap1f(GL_MAP1_NORMAL, 0, 1, 1, 3, pts);
    gl.glMap2f(GL_MAP2_NORMAL, 0, 1, 1, 2, 0, 1, 1, 2, pts);
    gl.glMapGrid1f(-1, 0, 1);
    gl.glBegin(GL_POINTS);
    gl.glEvalMesh2(GL_POINT, 0, 1, 0, 1);
    gl.glEnd();
    gl.glEndList();
    logError(gl, log, "compile");
    gl.glCallList(3);
    logError(gl, log, "call 1");
    logError(gl, log, "call 2");
    logMap(gl, log, GL_MAP1_NORMAL);
    logMap(gl, log, GL_MAP2_NORMAL);
    // Huge meshes.
    gl.glEnable(GL_MAP2_VERTEX_3);
    gl.glEvalMesh2(GL_FILL, 0, 10, 5, 5);
    logError(gl, log, "single row");
  };
  const std::string m = stateLog(apis().mesa, steps), f = stateLog(apis().fixed, steps);
  EXPECT_EQ(m, f);
  if (m != f) std::fprintf(stderr, "Mesa:\n%s\nfixedgl:\n%s\n", m.c_str(), f.c_str());
}

// Absurd arguments do not crash or hang (fixedgl reports GL_OUT_OF_MEMORY where Mesa would draw for ever).
TEST_F(Differential, EvalHugeArgumentsAreSafe) {
  GlApi& gl = apis().fixed;
  Surface s(gl, 16, 16);
  static const float pts[12] = {0, 0, 0, 1, 1, 0, 0, 1, 0, 1, 1, 0};
  gl.glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, pts);
  gl.glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, pts);
  gl.glEnable(GL_MAP1_VERTEX_3);
  gl.glEnable(GL_MAP2_VERTEX_3);
  gl.glMapGrid1f(1 << 30, 0, 1);
  gl.glEvalMesh1(GL_LINE, -2147483647 - 1, 2147483647);
  EXPECT_EQ(gl.glGetError(), GLenum(GL_OUT_OF_MEMORY));
  gl.glEvalMesh2(GL_POINT, 0, 1 << 20, 0, 1 << 20);
  EXPECT_EQ(gl.glGetError(), GLenum(GL_OUT_OF_MEMORY));
  gl.glEvalMesh2(GL_LINE, -2147483647 - 1, 2147483647, -2147483647 - 1, 2147483647);
  EXPECT_EQ(gl.glGetError(), GLenum(GL_OUT_OF_MEMORY));
  gl.glEvalMesh2(GL_FILL, 0, 5, 5, -2147483647 - 1);  // no strips: nothing to do
  EXPECT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR));
  const float nan = std::nanf("");
  gl.glMap1f(GL_MAP1_VERTEX_3, nan, nan, 3, 2, pts);  // NaN != NaN: accepted, as by the reference
  EXPECT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR));
  gl.glMapGrid2f(3, nan, 1, 3, 0, nan);
  gl.glEvalMesh1(GL_LINE, 0, 3);
  gl.glEvalMesh2(GL_FILL, 0, 3, 0, 3);
  gl.glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, nullptr);  // accepted, evaluates nothing
  gl.glEnable(GL_AUTO_NORMAL);
  gl.glEvalMesh2(GL_FILL, 0, 3, 0, 3);
  gl.glFinish();
  EXPECT_EQ(gl.glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace fgl::diff
