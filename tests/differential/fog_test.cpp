// Fog on fixedgl against Mesa: linear, exp and exp2 fog over lit and unlit,
// smooth and flat, clipped and unclipped primitives, every distance mode and
// coordinate source, with separate specular.
#include "diff_harness.hpp"

namespace fgl::diff {
namespace {

TEST_F(Differential, FogEveryModeAndPrimitive) {
  static const GLenum kModes[] = {GL_LINEAR, GL_EXP, GL_EXP2};
  int drawnScenes = 0;
  for (int variant = 0; variant < 36; ++variant) {
    const GLenum mode = kModes[variant % 3];
    const Diff d = compareScene([&](GlApi& gl) {
      perspectiveSetup(gl);
      std::mt19937 r(unsigned(variant) * 11u + 1u);
      gl.glEnable(GL_FOG);
      gl.glFogi(GL_FOG_MODE, GLint(mode));
      const float color[4] = {uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1)};
      gl.glFogfv(GL_FOG_COLOR, color);
      gl.glFogf(GL_FOG_DENSITY, uni(r, 0.05f, 0.6f));
      gl.glFogf(GL_FOG_START, uni(r, 0, 4));
      gl.glFogf(GL_FOG_END, uni(r, 4, 12));
      if (variant % 9 == 4) gl.glFogi(0x855A, 0x855B);  // GL_FOG_DISTANCE_MODE_NV: radial
      if (variant % 9 == 5) gl.glFogi(0x855A, GL_EYE_PLANE);
      if (variant % 9 == 7) gl.glFogi(0x8450, 0x8451);  // GL_FOG_COORD_SRC = GL_FOG_COORDINATE
      if ((variant / 3) % 2) {
        LightingConfig cfg{uint32_t(variant) + 300u};
        cfg.apply(gl);
      }
      if ((variant / 6) % 2) gl.glShadeModel(GL_FLAT);
      gl.glEnable(GL_DEPTH_TEST);
      gl.glTranslatef(0, 0, -3);
      gl.glRotatef(uni(r, 0, 90), 1, 1, 0);
      gl.glColor4f(0.9f, 0.7f, 0.3f, 1);
      sphere(gl, 12, 8, 1.2f);
      gl.glBegin(GL_TRIANGLES);  // reaches behind the near plane: clipped
      gl.glColor3f(0.2f, 0.8f, 0.9f);
      gl.glNormal3f(0, 0, 1);
      gl.glVertex3f(-2, -2, 2.5f); gl.glVertex3f(2, -1.5f, -6); gl.glVertex3f(0, 2, -3);
      gl.glEnd();
      gl.glLineWidth(2);
      gl.glBegin(GL_LINES);
      gl.glVertex3f(-2, 1.5f, 1); gl.glVertex3f(2, 1.8f, -8);
      gl.glEnd();
      gl.glPointSize(3);
      gl.glBegin(GL_POINTS);
      for (int i = 0; i < 10; ++i) gl.glVertex3f(uni(r, -2, 2), uni(r, -2, 2), uni(r, -6, 1));
      gl.glEnd();
    });
    if (d.drawn > 500) ++drawnScenes;
    EXPECT_IDENTICAL(d, "fog variant " << variant << " mode 0x" << std::hex << mode);
  }
  EXPECT_GT(drawnScenes, 30);
}

}  // namespace
}  // namespace fgl::diff
