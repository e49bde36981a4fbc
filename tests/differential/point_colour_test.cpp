// Point colours under a perspective projection: the reference sets flat and
// constant colours up as exact constants and divides only smooth per-vertex
// colours by 1/w again, which decides values on a rounding edge (0.9 * 255 =
// 229.5 in float). Found by the GLU quadric comparison (GLU_POINT).
#include "diff_harness.hpp"

namespace fgl::diff {
namespace {

TEST_F(Differential, PointColoursUnderPerspective) {
  for (int variant = 0; variant < 6; ++variant) {
    const Diff d = compareScene([&](GlApi& gl) {
      perspectiveSetup(gl);
      if (variant & 1) gl.glShadeModel(GL_FLAT);
      if (variant >= 4) {
        gl.glEnable(GL_LIGHTING);
        gl.glEnable(GL_LIGHT0);
      }
      gl.glPointSize(variant >= 2 && variant < 4 ? 3.0f : 1.0f);
      std::mt19937 r(unsigned(variant) + 40u);
      gl.glColor3f(0.3f, 0.9f, 0.6f);  // 0.9: on the rounding edge
      gl.glBegin(GL_POINTS);
      for (int i = 0; i < 60; ++i) {
        if (variant >= 2 && i % 2) gl.glColor3f(0.3f, 0.9f, uni(r, 0, 1));  // per-vertex from here on
        gl.glNormal3f(uni(r, -1, 1), uni(r, -1, 1), 1);
        gl.glVertex3f(uni(r, -1.8f, 1.8f), uni(r, -1.8f, 1.8f), uni(r, -9.5f, -2.5f));
      }
      gl.glEnd();
    });
    EXPECT_GT(d.drawn, 20u) << "variant " << variant;
    EXPECT_IDENTICAL(d, "point colours variant " << variant);
  }
}

}  // namespace
}  // namespace fgl::diff
