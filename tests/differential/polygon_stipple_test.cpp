// Polygon stipple on fixedgl against Mesa: filled polygons of every kind under
// random patterns, with a drawable height that is not a multiple of 32 (the
// pattern is anchored at the bottom-left), unfilled polygons (not stippled),
// two-sided lighting (the draw-module path), unpack modes, display lists, and
// the pattern read back with glGetPolygonStipple.
#include <cstring>
#include <vector>

#include "diff_harness.hpp"

namespace fgl::diff {
namespace {

TEST_F(Differential, PolygonStipple) {
  for (int variant = 0; variant < 8; ++variant) {
    const Diff d = compareScene([&](GlApi& gl) {
      perspectiveSetup(gl);
      std::mt19937 r(unsigned(variant) + 5u);
      std::vector<GLubyte> pattern(4 * 32 * 2);
      for (GLubyte& b : pattern) b = static_cast<GLubyte>(r());
      if (variant & 1) gl.glPixelStorei(GL_UNPACK_LSB_FIRST, 1);
      if (variant & 2) {
        gl.glNewList(3, GL_COMPILE);
        gl.glPolygonStipple(pattern.data());
        gl.glEndList();
        std::fill(pattern.begin(), pattern.begin() + 128, GLubyte(0));  // the list holds a copy
        gl.glCallList(3);
      } else {
        gl.glPolygonStipple(pattern.data());
      }
      gl.glEnable(GL_POLYGON_STIPPLE);
      if (variant & 4) {
        gl.glEnable(GL_LIGHTING);
        gl.glEnable(GL_LIGHT0);
        gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
      }
      gl.glBegin(GL_TRIANGLES);
      for (int i = 0; i < 9; ++i) {
        gl.glColor3f(uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1));
        gl.glNormal3f(0, 0, 1);
        gl.glVertex3f(uni(r, -2, 2), uni(r, -2, 2), -4);
      }
      gl.glEnd();
      gl.glBegin(GL_QUADS);
      gl.glColor3f(1, 0.5f, 0); gl.glVertex3f(-1.5f, -1.5f, -4); gl.glVertex3f(0, -1.5f, -4);
      gl.glColor3f(0, 0.5f, 1); gl.glVertex3f(0, 0, -4); gl.glVertex3f(-1.5f, 0, -4);
      gl.glEnd();
      gl.glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);  // not stippled
      gl.glBegin(GL_POLYGON);
      gl.glVertex3f(0.5f, 0.5f, -4); gl.glVertex3f(1.8f, 0.6f, -4); gl.glVertex3f(1.2f, 1.8f, -4);
      gl.glEnd();
      gl.glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
      gl.glPolygonStipple(pattern.data() + 128);  // a new pattern for the next draw
      gl.glRectf(0.2f, -1.8f, 1.9f, -0.2f);
    }, 64, 50);
    EXPECT_GT(d.drawn, 300u) << "variant " << variant;
    EXPECT_IDENTICAL(d, "polygon stipple variant " << variant);
  }
}

TEST_F(Differential, PolygonStippleReadBack) {
  auto run = [](GlApi& gl) {
    Surface s(gl, 8, 8);
    std::vector<GLubyte> pattern(128);
    for (size_t i = 0; i < pattern.size(); ++i) pattern[i] = static_cast<GLubyte>(i * 37 + 11);
    gl.glPolygonStipple(pattern.data());
    gl.glPixelStorei(GL_PACK_LSB_FIRST, 1);
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 8);
    gl.glPixelStorei(GL_PACK_ROW_LENGTH, 40);
    gl.glPixelStorei(GL_PACK_SKIP_ROWS, 1);
    std::vector<GLubyte> out(400, 0xa5);
    gl.glGetPolygonStipple(out.data());
    return out;
  };
  EXPECT_EQ(run(apis().mesa), run(apis().fixed));
}

}  // namespace
}  // namespace fgl::diff
