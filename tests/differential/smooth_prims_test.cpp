// Antialiased lines and points (GL_LINE_SMOOTH, GL_POINT_SMOOTH) on fixedgl
// against Mesa: random widths and sizes (fractional, below 1, wide), angles,
// sub-pixel positions, clipped lines, perspective, flat shading, stipple,
// blending, the alpha test and the depth test; GL_POLYGON_SMOOTH (a no-op in
// the reference).
#include "diff_harness.hpp"

namespace fgl::diff {
namespace {

void randomState(GlApi& gl, std::mt19937& r, int variant) {
  if (variant % 3 != 2) {
    gl.glEnable(GL_BLEND);
    gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }
  if (variant % 5 == 1) {
    gl.glEnable(GL_ALPHA_TEST);
    gl.glAlphaFunc(GL_GREATER, uni(r, 0.1f, 0.8f));
  }
  if (variant % 4 == 3) gl.glShadeModel(GL_FLAT);
  if (variant % 2) gl.glEnable(GL_DEPTH_TEST);
  gl.glHint(GL_LINE_SMOOTH_HINT, variant % 3 == 0 ? GL_NICEST : GL_FASTEST);
  gl.glHint(GL_POINT_SMOOTH_HINT, variant % 3 == 1 ? GL_NICEST : GL_DONT_CARE);
}

TEST_F(Differential, SmoothLinesRandom) {
  int drawnScenes = 0;
  for (int variant = 0; variant < 40; ++variant) {
    const Diff d = compareScene(
        [&](GlApi& gl) {
          std::mt19937 r(unsigned(variant) * 7919u + 3u);
          if (variant % 4 == 2) {
            perspectiveSetup(gl);
            gl.glTranslatef(0, 0, -4);
            gl.glRotatef(uni(r, -70, 70), 1, 0.3f, 0);
          } else {
            gl.glClearColor(0.1f, 0.1f, 0.2f, 1);
            gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
          }
          randomState(gl, r, variant);
          gl.glEnable(GL_LINE_SMOOTH);
          if (variant % 6 == 5) {
            gl.glEnable(GL_LINE_STIPPLE);
            gl.glLineStipple(1 + pick(r, 3), static_cast<GLushort>(pick(r, 0xffff)));
          }
          static const float kWidths[] = {0.3f, 1.0f, 1.25f, 1.5f, 2.0f, 2.75f, 3.5f, 5.0f, 8.0f};
          gl.glLineWidth(kWidths[variant % 9]);
          const GLenum modes[] = {GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP};
          gl.glBegin(modes[variant % 3]);
          for (int i = 0; i < 14; ++i) {
            gl.glColor4f(uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), uni(r, 0.3f, 1));
            // Some endpoints outside the view volume: clipped lines.
            gl.glVertex3f(uni(r, -1.3f, 1.3f), uni(r, -1.3f, 1.3f), uni(r, -0.9f, 0.9f));
          }
          gl.glEnd();
        },
        96, 96);
    if (d.drawn > 100) ++drawnScenes;
    EXPECT_IDENTICAL(d, "smooth lines variant " << variant);
  }
  EXPECT_GT(drawnScenes, 35);
}

TEST_F(Differential, SmoothPointsRandom) {
  int drawnScenes = 0;
  for (int variant = 0; variant < 40; ++variant) {
    const Diff d = compareScene(
        [&](GlApi& gl) {
          std::mt19937 r(unsigned(variant) * 104729u + 11u);
          if (variant % 4 == 2) {
            perspectiveSetup(gl);
            gl.glTranslatef(0, 0, -4);
            gl.glRotatef(uni(r, -70, 70), 1, 0.3f, 0);
          } else {
            gl.glClearColor(0.1f, 0.2f, 0.1f, 1);
            gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
          }
          randomState(gl, r, variant);
          gl.glEnable(GL_POINT_SMOOTH);
          static const float kSizes[] = {0.5f, 1.0f, 1.5f, 2.0f, 2.5f, 3.0f, 4.4f, 6.0f, 9.5f, 16.0f};
          gl.glPointSize(kSizes[variant % 10]);
          gl.glBegin(GL_POINTS);
          for (int i = 0; i < 30; ++i) {
            gl.glColor4f(uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), uni(r, 0.3f, 1));
            gl.glVertex3f(uni(r, -1.1f, 1.1f), uni(r, -1.1f, 1.1f), uni(r, -0.9f, 0.9f));
          }
          gl.glEnd();
        },
        96, 96);
    if (d.drawn > 50) ++drawnScenes;
    EXPECT_IDENTICAL(d, "smooth points variant " << variant);
  }
  EXPECT_GT(drawnScenes, 35);
}

// Polygon outlines and vertices of unfilled polygons drawn smooth.
TEST_F(Differential, SmoothUnfilledPolygons) {
  for (int variant = 0; variant < 8; ++variant) {
    const Diff d = compareScene([&](GlApi& gl) {
      std::mt19937 r(unsigned(variant) + 500u);
      gl.glClearColor(0, 0, 0, 1);
      gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      gl.glEnable(GL_BLEND);
      gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      gl.glEnable(variant % 2 ? GL_POINT_SMOOTH : GL_LINE_SMOOTH);
      gl.glPolygonMode(GL_FRONT_AND_BACK, variant % 2 ? GL_POINT : GL_LINE);
      gl.glLineWidth(1.0f + 0.5f * float(variant));
      gl.glPointSize(1.0f + float(variant));
      gl.glBegin(GL_TRIANGLES);
      for (int i = 0; i < 12; ++i) {
        gl.glColor4f(uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), 1);
        gl.glVertex3f(uni(r, -1.2f, 1.2f), uni(r, -1.2f, 1.2f), 0);
      }
      gl.glEnd();
    });
    EXPECT_IDENTICAL(d, "smooth unfilled variant " << variant);
  }
}

// The specialised and the generic pixel kernels agree on smooth primitives.
TEST_F(Differential, SmoothKernelsAgree) {
  const Diff d = compareKernels(
      [](GlApi& gl) {
        gl.glClearColor(0.1f, 0.1f, 0.1f, 1);
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        gl.glEnable(GL_BLEND);
        gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        gl.glEnable(GL_DEPTH_TEST);
        gl.glEnable(GL_LINE_SMOOTH);
        gl.glEnable(GL_POINT_SMOOTH);
        gl.glLineWidth(2.5f);
        gl.glPointSize(7.0f);
        std::mt19937 r(77u);
        for (const GLenum mode : {GL_LINES, GL_POINTS}) {
          gl.glBegin(mode);
          for (int i = 0; i < 20; ++i) {
            gl.glColor4f(uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), uni(r, 0.3f, 1));
            gl.glVertex3f(uni(r, -1, 1), uni(r, -1, 1), uni(r, -0.9f, 0.9f));
          }
          gl.glEnd();
        }
      },
      96, 96);
  EXPECT_GT(d.drawn, 100u);
  EXPECT_IDENTICAL(d, "smooth lines and points, specialised vs generic kernels");
}

// GL_POLYGON_SMOOTH changes nothing in the reference.
TEST_F(Differential, PolygonSmoothIsIgnored) {
  for (int variant = 0; variant < 4; ++variant) {
    const Diff d = compareScene([&](GlApi& gl) {
      std::mt19937 r(unsigned(variant) + 900u);
      gl.glClearColor(0, 0, 0, 0);
      gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      gl.glEnable(GL_POLYGON_SMOOTH);
      gl.glHint(GL_POLYGON_SMOOTH_HINT, GL_NICEST);
      gl.glEnable(GL_BLEND);
      gl.glBlendFunc(variant % 2 ? GL_SRC_ALPHA_SATURATE : GL_SRC_ALPHA, GL_ONE);
      gl.glBegin(GL_TRIANGLES);
      for (int i = 0; i < 9; ++i) {
        gl.glColor4f(uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1));
        gl.glVertex3f(uni(r, -1, 1), uni(r, -1, 1), 0);
      }
      gl.glEnd();
    });
    EXPECT_GT(d.drawn, 50u);
    EXPECT_IDENTICAL(d, "polygon smooth variant " << variant);
  }
}

}  // namespace
}  // namespace fgl::diff
