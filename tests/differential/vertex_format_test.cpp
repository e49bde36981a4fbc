// The reference's vertex format: a colour first given inside glBegin/glEnd
// makes colour per-vertex from then on, and the primitives buffered before it
// are drawn first with the colour as a constant (exact) value. Found by the fog
// tests: a constant-colour sphere followed by an empty glBegin/glColor/glEnd.
#include "diff_harness.hpp"

namespace fgl::diff {
namespace {

TEST_F(Differential, ColourAddedToTheFormatInsideBeginEnd) {
  for (int variant = 0; variant < 6; ++variant) {
    const Diff d = compareScene([&](GlApi& gl) {
      perspectiveSetup(gl);
      gl.glTranslatef(0, 0, -3);
      gl.glRotatef(20.0f + 13.0f * variant, 1, 1, 0);
      gl.glColor4f(0.9f, 0.7f, 0.3f, 1);  // 0.9 and 0.7: on rounding edges
      if (variant & 1) gl.glShadeModel(GL_FLAT);
      sphere(gl, 10, 7, 1.2f);
      gl.glBegin(variant & 2 ? GL_TRIANGLES : GL_TRIANGLE_STRIP);
      if (variant & 4) gl.glVertex3f(-1.5f, -1.5f, 0.5f);  // a vertex before the colour
      gl.glColor3f(0.2f, 0.8f, 0.9f);
      gl.glVertex3f(1.5f, -1.5f, 0.5f);
      gl.glVertex3f(0, 1.5f, 0.5f);
      if (!(variant & 4)) gl.glVertex3f(-1.5f, -1.5f, 0.5f);
      gl.glEnd();
    });
    EXPECT_GT(d.drawn, 500u) << "variant " << variant;
    EXPECT_IDENTICAL(d, "colour format upgrade variant " << variant);
  }
}

}  // namespace
}  // namespace fgl::diff
