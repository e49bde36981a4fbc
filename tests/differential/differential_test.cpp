// Differential tests: the same GL calls on fixedgl and on the real Mesa
// (llvmpipe), compared bit for bit, colour and depth. Random scenes use fixed
// seeds, so a failure reproduces.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <array>
#include <functional>
#include <memory>
#include <random>

#include "diff_harness.hpp"
#include "gl_api.hpp"

namespace fgl::diff {
namespace {


TEST_F(Differential, SmoothTriangle) {
  const Diff d = compareScene([](GlApi& gl) {
    perspectiveSetup(gl);
    gl.glTranslatef(0, 0, -4);
    gl.glBegin(GL_TRIANGLES);
    gl.glColor4f(1, 0, 0, 1);
    gl.glVertex3f(-1, -1, 0);
    gl.glColor4f(0, 1, 0, 1);
    gl.glVertex3f(1, -1, 0);
    gl.glColor4f(0, 0, 1, 1);
    gl.glVertex3f(0, 1, -1);
    gl.glEnd();
  });
  EXPECT_GT(d.drawn, 100u);
  EXPECT_IDENTICAL(d, "smooth triangle");
}

TEST_F(Differential, RandomLitSpheres) {
  int drawnScenes = 0;
  for (uint32_t seed = 1; seed <= 60; ++seed) {
    const LightingConfig cfg{seed};
    std::mt19937 r(seed * 7919u);
    const float sx = uni(r, 0.5f, 1.5f), sy = uni(r, 0.5f, 1.5f), sz = uni(r, 0.5f, 1.5f);
    const float angle = uni(r, 0, 360), ax = uni(r, -1, 1), ay = uni(r, -1, 1), az = uni(r, -1, 1);
    const bool scaled = pick(r, 2);
    const Diff d = compareScene([&](GlApi& gl) {
      perspectiveSetup(gl);
      gl.glEnable(GL_DEPTH_TEST);
      cfg.apply(gl);
      gl.glTranslatef(0, 0, -4);
      gl.glRotatef(angle, ax, ay, az);
      if (scaled) gl.glScalef(sx, sy, sz);
      gl.glColor4f(0.8f, 0.3f, 0.5f, 0.9f);
      sphere(gl, 16, 10, 1.2f);
    });
    if (d.drawn > 100) ++drawnScenes;
    EXPECT_IDENTICAL(d, "lighting seed " << seed);
  }
  EXPECT_GT(drawnScenes, 50);
}

TEST_F(Differential, RandomTrianglesDepthCullClip) {
  for (uint32_t seed = 1; seed <= 40; ++seed) {
    std::mt19937 r(seed);
    static const GLenum funcs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
    const GLenum func = funcs[pick(r, 8)];
    const int cull = pick(r, 4);
    const bool cw = pick(r, 2);
    const bool flat = pick(r, 2);
    const float spread = pick(r, 3) == 0 ? 3.0f : 1.0f;  // sometimes far outside the frustum: clipping
    std::vector<float> v;
    for (int i = 0; i < 30 * 3; ++i)
      for (int k = 0; k < 8; ++k) v.push_back(k < 3 ? uni(r, -spread, spread) : uni(r, 0, 1));
    const Diff d = compareScene([&](GlApi& gl) {
      gl.glClearDepth(0.5 + 0.5 * (seed % 2));
      perspectiveSetup(gl);
      gl.glEnable(GL_DEPTH_TEST);
      gl.glDepthFunc(func);
      if (cull) {
        gl.glEnable(GL_CULL_FACE);
        gl.glCullFace(cull == 1 ? GL_FRONT : cull == 2 ? GL_BACK : GL_FRONT_AND_BACK);
      }
      gl.glFrontFace(cw ? GL_CW : GL_CCW);
      if (flat) gl.glShadeModel(GL_FLAT);
      gl.glTranslatef(0, 0, -4);
      gl.glBegin(GL_TRIANGLES);
      for (size_t i = 0; i < v.size(); i += 8) {
        gl.glColor4f(v[i + 3], v[i + 4], v[i + 5], v[i + 6]);
        gl.glVertex3f(v[i], v[i + 1], v[i + 2]);
      }
      gl.glEnd();
    });
    EXPECT_IDENTICAL(d, "raster seed " << seed);
  }
}

TEST_F(Differential, EveryPrimitiveImmediateArraysElements) {
  static const GLenum modes[] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
                                 GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
  for (GLenum mode : modes)
    for (int path = 0; path < 3; ++path)
      for (int variant = 0; variant < 4; ++variant) {
        std::mt19937 r(mode * 100u + path * 10u + variant);
        const int n = 12;
        std::vector<float> pos, col;
        for (int i = 0; i < n; ++i) {
          // A convex-ish ring so polygons and fans are sensible; strips zig-zag.
          const float a = float(2 * M_PI * i / n);
          const float rad = (i % 2 ? 0.9f : 0.6f) * (variant == 3 ? 1.6f : 1.0f);
          pos.insert(pos.end(), {rad * std::cos(a) + uni(r, -0.05f, 0.05f), rad * std::sin(a), uni(r, -0.5f, 0.5f)});
          col.insert(col.end(), {uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), 1});
        }
        std::vector<GLushort> idx(n);
        for (int i = 0; i < n; ++i) idx[size_t(i)] = GLushort(i);
        const Diff d = compareScene([&](GlApi& gl) {
          perspectiveSetup(gl);
          gl.glTranslatef(0, 0, -3);
          if (variant == 1) gl.glShadeModel(GL_FLAT);
          if (variant == 2) {
            gl.glPointSize(3);
            gl.glLineWidth(2);
          }
          if (path == 0) {
            gl.glBegin(mode);
            for (int i = 0; i < n; ++i) {
              gl.glColor4f(col[size_t(4 * i)], col[size_t(4 * i + 1)], col[size_t(4 * i + 2)], 1);
              gl.glVertex3f(pos[size_t(3 * i)], pos[size_t(3 * i + 1)], pos[size_t(3 * i + 2)]);
            }
            gl.glEnd();
          } else {
            gl.glVertexPointer(3, GL_FLOAT, 0, pos.data());
            gl.glColorPointer(4, GL_FLOAT, 0, col.data());
            gl.glEnableClientState(GL_VERTEX_ARRAY);
            gl.glEnableClientState(GL_COLOR_ARRAY);
            if (path == 1)
              gl.glDrawArrays(mode, 0, n);
            else
              gl.glDrawElements(mode, n, GL_UNSIGNED_SHORT, idx.data());
          }
        });
        EXPECT_IDENTICAL(d, "mode " << mode << " path " << path << " variant " << variant);
      }
}

TEST_F(Differential, BlendAlphaScissorMask) {
  static const GLenum factors[] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
                                   GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
                                   GL_ONE_MINUS_DST_ALPHA, GL_SRC_ALPHA_SATURATE};
  for (uint32_t seed = 1; seed <= 40; ++seed) {
    std::mt19937 r(seed);
    const GLenum src = factors[pick(r, 11)];
    GLenum dst = factors[pick(r, 10)];
    const bool alphaTest = pick(r, 3) == 0;
    const float ref = uni(r, 0, 1);
    const bool scissor = pick(r, 2);
    const bool mask = pick(r, 3) == 0;
    const Diff d = compareScene([&](GlApi& gl) {
      perspectiveSetup(gl);
      gl.glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
      gl.glClear(GL_COLOR_BUFFER_BIT);
      gl.glTranslatef(0, 0, -3);
      gl.glBegin(GL_TRIANGLES);
      gl.glColor4f(1, 0, 0, 1);
      gl.glVertex3f(-1, -1, 0);
      gl.glColor4f(0, 1, 0, 0.5f);
      gl.glVertex3f(1, -0.5f, 0);
      gl.glColor4f(0, 0, 1, 0);
      gl.glVertex3f(0, 1, 0);
      gl.glEnd();
      gl.glEnable(GL_BLEND);
      gl.glBlendFunc(src, dst);
      if (alphaTest) {
        gl.glEnable(GL_ALPHA_TEST);
        gl.glAlphaFunc(GL_GREATER, ref);
      }
      if (scissor) {
        gl.glEnable(GL_SCISSOR_TEST);
        gl.glScissor(10, 5, 40, 30);
      }
      if (mask) gl.glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
      gl.glBegin(GL_TRIANGLES);
      gl.glColor4f(0.3f, 0.9f, 0.1f, 0.7f);
      gl.glVertex3f(-1, 1, 0);
      gl.glColor4f(0.9f, 0.2f, 0.6f, 0.2f);
      gl.glVertex3f(-0.8f, -1, 0);
      gl.glColor4f(0.5f, 0.5f, 0.9f, 0.9f);
      gl.glVertex3f(1, 0.8f, 0);
      gl.glEnd();
    });
    EXPECT_IDENTICAL(d, "blend seed " << seed << " src " << src << " dst " << dst);
  }
}

TEST_F(Differential, PolygonModesAndOffset) {
  for (int modeFront = 0; modeFront < 3; ++modeFront)
    for (int modeBack = 0; modeBack < 3; ++modeBack)
      for (int offset = 0; offset < 2; ++offset) {
        static const GLenum modes[] = {GL_FILL, GL_LINE, GL_POINT};
        const Diff d = compareScene([&](GlApi& gl) {
          perspectiveSetup(gl);
          gl.glEnable(GL_DEPTH_TEST);
          gl.glTranslatef(0, 0, -3);
          gl.glRotatef(35, 1, 0.3f, 0);
          gl.glPolygonMode(GL_FRONT, modes[modeFront]);
          gl.glPolygonMode(GL_BACK, modes[modeBack]);
          if (offset) {
            gl.glEnable(GL_POLYGON_OFFSET_FILL);
            gl.glPolygonOffset(1.5f, 4);
          }
          gl.glColor4f(1, 1, 0, 1);
          sphere(gl, 8, 6, 1.0f);
        });
        EXPECT_IDENTICAL(d, "polygon mode " << modeFront << "/" << modeBack << " offset " << offset);
      }
}

TEST_F(Differential, UserClipPlanes) {
  for (uint32_t seed = 1; seed <= 12; ++seed) {
    std::mt19937 r(seed);
    const double eq0[4] = {uni(r, -1, 1), uni(r, -1, 1), uni(r, -1, 1), uni(r, -0.3f, 0.3f)};
    const double eq1[4] = {uni(r, -1, 1), uni(r, -1, 1), uni(r, -1, 1), uni(r, -0.3f, 0.3f)};
    const bool two = pick(r, 2);
    const Diff d = compareScene([&](GlApi& gl) {
      perspectiveSetup(gl);
      gl.glTranslatef(0, 0, -3);
      gl.glClipPlane(GL_CLIP_PLANE0, eq0);
      gl.glEnable(GL_CLIP_PLANE0);
      if (two) {
        gl.glClipPlane(GL_CLIP_PLANE3, eq1);
        gl.glEnable(GL_CLIP_PLANE3);
      }
      gl.glRotatef(20, 0, 1, 0);
      gl.glColor4f(0.2f, 0.9f, 0.4f, 1);
      sphere(gl, 12, 8, 1.0f);
    });
    EXPECT_IDENTICAL(d, "clip planes seed " << seed);
  }
}

// The reference reads a colour given only outside glBegin/glEnd as a constant
// (no interpolation, no vertex clamp); a colour given per vertex is
// interpolated perspective-correctly. 0.9 * 255 = 229.5 tells them apart.
TEST_F(Differential, ConstantVersusPerVertexColor) {
  for (int variant = 0; variant < 6; ++variant) {
    const Diff d = compareScene([&](GlApi& gl) {
      perspectiveSetup(gl);
      gl.glTranslatef(0, 0, -3);
      gl.glRotatef(20, 0, 1, 0);
      const float nan = std::nanf("");
      if (variant == 4) gl.glColor4f(nan, 0.9f, 2.0f, 1);  // NaN -> 0, 2 -> 1 in the fragment stage
      else gl.glColor4f(0.2f, 0.9f, 0.4f, 1);
      if (variant == 5) gl.glShadeModel(GL_FLAT);
      for (int i = 0; i < 8; ++i) {
        const double t0 = M_PI * i / 8 - M_PI / 2, t1 = M_PI * (i + 1) / 8 - M_PI / 2;
        gl.glBegin(variant == 3 ? GL_LINE_STRIP : GL_QUAD_STRIP);
        for (int j = 0; j <= 12; ++j) {
          const double p = 2 * M_PI * j / 12;
          // variant 1: per-vertex colour; variant 2: per-vertex after the first strip only
          if (variant == 1 || (variant == 2 && i > 0)) gl.glColor4f(0.2f, 0.9f, 0.4f, 1);
          gl.glVertex3f(float(cos(t1) * cos(p)), float(sin(t1)), float(cos(t1) * sin(p)));
          gl.glVertex3f(float(cos(t0) * cos(p)), float(sin(t0)), float(cos(t0) * sin(p)));
        }
        gl.glEnd();
      }
    });
    EXPECT_GT(d.drawn, 50u) << "variant " << variant;
    EXPECT_IDENTICAL(d, "constant colour variant " << variant);
  }
}

// Every specialised kernel must give the generic kernel's exact pixels.
TEST_F(Differential, SpecialisedKernelsMatchGeneric) {
  int drawnScenes = 0;
  for (uint32_t seed = 100; seed < 140; ++seed) {
    const LightingConfig cfg{seed};
    std::mt19937 r(seed);
    const bool blend = pick(r, 2), depth = pick(r, 2), alpha = pick(r, 3) == 0;
    const Diff d = compareKernels([&](GlApi& gl) {
      perspectiveSetup(gl);
      if (depth) gl.glEnable(GL_DEPTH_TEST);
      if (blend) {
        gl.glEnable(GL_BLEND);
        gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      }
      if (alpha) {
        gl.glEnable(GL_ALPHA_TEST);
        gl.glAlphaFunc(GL_GEQUAL, 0.3f);
      }
      cfg.apply(gl);
      gl.glTranslatef(0, 0, -4);
      gl.glRotatef(30, 1, 1, 0);
      gl.glColor4f(0.8f, 0.3f, 0.5f, 0.6f);
      sphere(gl, 14, 9, 1.3f);
    });
    if (d.drawn > 100) ++drawnScenes;
    EXPECT_IDENTICAL(d, "kernels seed " << seed);
  }
  EXPECT_GT(drawnScenes, 25);
}

// glMaterial between glBegin and glEnd changes the material from the next vertex on.
TEST_F(Differential, MaterialInsideBeginEnd) {
  for (int variant = 0; variant < 4; ++variant) {
    const Diff d = compareScene([&](GlApi& gl) {
      perspectiveSetup(gl);
      gl.glEnable(GL_LIGHTING);
      gl.glEnable(GL_LIGHT0);
      const float pos[4] = {1, 2, 3, variant >= 2 ? 1.0f : 0.0f};
      gl.glLightfv(GL_LIGHT0, GL_POSITION, pos);
      if (variant & 1) gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
      gl.glTranslatef(0, 0, -4);
      gl.glRotatef(25, 1, 0.5f, 0);
      std::mt19937 r(unsigned(variant) + 7u);
      for (int i = 0; i < 6; ++i) {
        const double t0 = M_PI * i / 6 - M_PI / 2, t1 = M_PI * (i + 1) / 6 - M_PI / 2;
        gl.glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= 10; ++j) {
          if (j % 3 == 0) {
            const float dif[4] = {uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), 1};
            const float spe[4] = {uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), 1};
            gl.glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
            gl.glMaterialfv(GL_FRONT, GL_SPECULAR, spe);
            gl.glMaterialf(GL_FRONT, GL_SHININESS, uni(r, 5, 60));
          }
          const double p = 2 * M_PI * j / 10;
          gl.glNormal3f(float(cos(t1) * cos(p)), float(sin(t1)), float(cos(t1) * sin(p)));
          gl.glVertex3f(float(cos(t1) * cos(p)), float(sin(t1)), float(cos(t1) * sin(p)));
          gl.glNormal3f(float(cos(t0) * cos(p)), float(sin(t0)), float(cos(t0) * sin(p)));
          gl.glVertex3f(float(cos(t0) * cos(p)), float(sin(t0)), float(cos(t0) * sin(p)));
        }
        gl.glEnd();
      }
    });
    EXPECT_GT(d.drawn, 300u);
    EXPECT_IDENTICAL(d, "material inside begin/end variant " << variant);
  }
}

// ---------------------------------------------------------------- modes

// Renders one frame on fixedgl in the given FIXEDGL_MODE.
Frame renderFixedInMode(const char* mode, const Scene& scene, int w = 64, int h = 64) {
  setenv("FIXEDGL_MODE", mode, 1);
  Frame f = renderScene(apis().fixed, scene, w, h);
  unsetenv("FIXEDGL_MODE");
  return f;
}

// A lit point at the centre of an orthographic view: the pixel it draws is its
// vertex colour, so a test can read the lighting result directly.
struct LitPoint {
  std::function<void(GlApi&)> setupLights;
  float normal[3] = {0, 0, 1};
  float position[3] = {0, 0, 0};  // eye space (the modelview is identity)
  void operator()(GlApi& gl) const {
    gl.glClearColor(0, 0, 0, 0);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.glMatrixMode(GL_PROJECTION);
    gl.glLoadIdentity();
    gl.glOrtho(-2, 2, -2, 2, -10, 10);
    gl.glMatrixMode(GL_MODELVIEW);
    gl.glLoadIdentity();
    gl.glEnable(GL_LIGHTING);
    setupLights(gl);
    gl.glBegin(GL_POINTS);
    gl.glNormal3f(normal[0], normal[1], normal[2]);
    gl.glVertex3f(position[0], position[1], position[2]);
    gl.glEnd();
  }
};

// The pixel a LitPoint at eye-space (x, y) draws into (ortho -2..2 over 64 pixels).
std::array<int, 4> pointPixel(const Frame& f, const LitPoint& p, int w = 64) {
  const int px = int(std::floor((p.position[0] + 2.0f) / 4.0f * float(w)));
  const int py = int(std::floor((p.position[1] + 2.0f) / 4.0f * float(w)));
  const size_t i = (size_t(py) * size_t(w) + size_t(px)) * 4;
  return {f.color[i], f.color[i + 1], f.color[i + 2], f.color[i + 3]};
}

int unorm8(double c) { return int(std::nearbyint(std::clamp(c, 0.0, 1.0) * 255.0)); }

struct HardCase {
  const char* name;
  LitPoint scene;
  double specRed;  // the spec's value of the red channel (from its equations, in double)
};

// Cases where Mesa deviates from the spec: default mode must match Mesa,
// spec mode the spec's equations (research/spec-and-hard-cases.md §4.2).
std::vector<HardCase> hardCases() {
  std::vector<HardCase> cases;
  {  // shininess 0 with an attenuated light: the spec's specular term is 1 * att, Mesa's nl^nl * att
    HardCase c{"shininess 0, attenuated", {}, 0};
    c.scene.setupLights = [](GlApi& gl) {
      gl.glEnable(GL_LIGHT0);
      const float pos[4] = {0, 0.8660254f, 0.5f, 0};  // nl = 0.5
      const float black[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1};
      gl.glLightfv(GL_LIGHT0, GL_POSITION, pos);
      gl.glLightfv(GL_LIGHT0, GL_DIFFUSE, black);
      gl.glLightfv(GL_LIGHT0, GL_SPECULAR, white);
      gl.glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 2.0f);  // ignored for a directional light
      gl.glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 89.0f);          // spot makes it "attenuated" in Mesa's key
      const float dir[3] = {0, -0.8660254f, -0.5f};
      gl.glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
      gl.glMaterialfv(GL_FRONT, GL_SPECULAR, white);
      gl.glMaterialfv(GL_FRONT, GL_AMBIENT, black);
      gl.glMaterialfv(GL_FRONT, GL_DIFFUSE, black);
      const float amb[4] = {0, 0, 0, 1};
      gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    };
    c.specRed = 1.0;  // spot = 1 (on axis, exponent 0), specular = 0^0... = 1 since n.l > 0
    cases.push_back(c);
  }
  {  // pow(0, 0): front shininess 0 but a non-zero back shininess forces the full LIT, with n.l > 0, n.h < 0
    HardCase c{"pow(0,0): n.l > 0, n.h < 0", {}, 0};
    c.scene.normal[0] = 1;
    c.scene.normal[2] = 0;
    c.scene.position[0] = 1;
    c.scene.position[2] = -1;
    c.scene.setupLights = [](GlApi& gl) {
      gl.glEnable(GL_LIGHT0);
      const float pos[4] = {0.1f, 0, 0.995f, 0};  // n.l = 0.1
      const float black[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1};
      gl.glLightfv(GL_LIGHT0, GL_POSITION, pos);
      gl.glLightfv(GL_LIGHT0, GL_DIFFUSE, black);
      gl.glLightfv(GL_LIGHT0, GL_SPECULAR, white);
      gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
      gl.glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);  // eye to the -x side: h leans away from n
      gl.glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
      gl.glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
      gl.glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, black);
      gl.glMaterialf(GL_FRONT, GL_SHININESS, 0.0f);
      gl.glMaterialf(GL_BACK, GL_SHININESS, 10.0f);
      const float amb[4] = {0, 0, 0, 1};
      gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    };
    c.specRed = 1.0;  // (n ⊙ h)^0 = 0^0 = 1, and f = 1 because n.l > 0
    cases.push_back(c);
  }
  {  // spot cutoff 90, exponent 0, vertex exactly perpendicular to the spot axis
    HardCase c{"spot cutoff 90 boundary", {}, 0};
    c.scene.setupLights = [](GlApi& gl) {
      gl.glEnable(GL_LIGHT0);
      const float pos[4] = {0, 0, 1, 1};  // positional, at distance 1 above the vertex
      const float dir[3] = {1, 0, 0};     // perpendicular to the light-vertex direction
      const float white[4] = {1, 1, 1, 1}, black[4] = {0, 0, 0, 1};
      gl.glLightfv(GL_LIGHT0, GL_POSITION, pos);
      gl.glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
      gl.glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);
      gl.glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
      gl.glMaterialfv(GL_FRONT, GL_DIFFUSE, white);
      gl.glMaterialfv(GL_FRONT, GL_AMBIENT, black);
      const float amb[4] = {0, 0, 0, 1};
      gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    };
    c.specRed = 1.0;  // inside the closed cone, 0^0 = 1, n.l = 1
    cases.push_back(c);
  }
  {  // light exactly at the vertex with attenuation: Mesa computes NaN (white), the spec 1/kc
    HardCase c{"attenuated light at the vertex", {}, 0};
    c.scene.setupLights = [](GlApi& gl) {
      gl.glEnable(GL_LIGHT0);
      const float pos[4] = {0, 0, 0, 1};
      const float white[4] = {1, 1, 1, 1}, black[4] = {0, 0, 0, 1};
      gl.glLightfv(GL_LIGHT0, GL_POSITION, pos);
      gl.glLightfv(GL_LIGHT0, GL_AMBIENT, white);
      gl.glLightfv(GL_LIGHT0, GL_DIFFUSE, black);
      gl.glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 2.0f);
      gl.glMaterialfv(GL_FRONT, GL_AMBIENT, white);
      gl.glMaterialfv(GL_FRONT, GL_DIFFUSE, black);
      const float amb[4] = {0, 0, 0, 1};
      gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    };
    c.specRed = 0.5;  // ambient only, att = 1/kc
    cases.push_back(c);
  }
  return cases;
}

TEST_F(Differential, HardCasesDefaultMatchesMesaSpecMatchesEquations) {
  for (const HardCase& c : hardCases()) {
    const Frame mesa = renderScene(apis().mesa, c.scene, 64, 64);
    const Frame def = renderFixedInMode("default", c.scene);
    const Frame spec = renderFixedInMode("spec", c.scene);
    const Frame exact = renderFixedInMode("exact", c.scene);
    const auto m = pointPixel(mesa, c.scene), d = pointPixel(def, c.scene);
    const auto sp = pointPixel(spec, c.scene), ex = pointPixel(exact, c.scene);
    EXPECT_EQ(d, m) << c.name << ": default mode must reproduce Mesa";
    EXPECT_NE(m[0], unorm8(c.specRed)) << c.name << ": expected a case where Mesa deviates from the spec";
    EXPECT_EQ(sp[0], unorm8(c.specRed)) << c.name << ": spec mode must follow the spec";
    EXPECT_EQ(ex[0], unorm8(c.specRed)) << c.name << ": exact mode must follow the spec";
    std::printf("%-34s mesa %3d  default %3d  spec %3d  exact %3d  (spec equations: %3d)\n", c.name, m[0], d[0],
                sp[0], ex[0], unorm8(c.specRed));
  }
}

// Away from the quirks, the exact (double) mode and the reference agree to
// within 1 step on nearly every pixel: that residue is float rounding.
TEST_F(Differential, ExactModeCloseToReference) {
  size_t pixels = 0, over1 = 0;
  int maxDelta = 0;
  for (uint32_t seed = 200; seed < 230; ++seed) {
    const Scene scene = [&](GlApi& gl) {
      std::mt19937 r(seed);
      perspectiveSetup(gl);
      gl.glEnable(GL_DEPTH_TEST);
      gl.glEnable(GL_LIGHTING);
      for (int i = 0; i < 2; ++i) {
        const GLenum L = GL_LIGHT0 + GLenum(i);
        gl.glEnable(L);
        const float pos[4] = {uni(r, -3, 3), uni(r, -3, 3), uni(r, 1, 4), float(pick(r, 2))};
        const float col[4] = {uni(r, 0.2f, 1), uni(r, 0.2f, 1), uni(r, 0.2f, 1), 1};
        gl.glLightfv(L, GL_POSITION, pos);
        gl.glLightfv(L, GL_DIFFUSE, col);
        gl.glLightfv(L, GL_SPECULAR, col);
      }
      const float spec[4] = {0.6f, 0.6f, 0.6f, 1};
      gl.glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
      gl.glMaterialf(GL_FRONT, GL_SHININESS, uni(r, 2, 100));
      gl.glTranslatef(0, 0, -4);
      sphere(gl, 16, 10, 1.2f);
    };
    const Frame mesa = renderScene(apis().mesa, scene, 64, 64);
    const Frame exact = renderFixedInMode("exact", scene);
    for (size_t i = 0; i < mesa.color.size(); ++i) {
      const int d = std::abs(int(mesa.color[i]) - int(exact.color[i]));
      maxDelta = std::max(maxDelta, d);
      if (d > 1) ++over1;
      ++pixels;
    }
  }
  std::printf("exact vs llvmpipe: %zu channel values, %zu differ by more than 1, max delta %d\n", pixels, over1,
              maxDelta);
  // Tolerance: coverage is identical (same raster), so only colour rounding of
  // float vs double lighting remains; allow 1 step plus a 1e-4 fraction of
  // outliers (edge pixels where depth ties resolve differently).
  EXPECT_LE(over1, pixels / 10000);
}

}  // namespace
}  // namespace fgl::diff
