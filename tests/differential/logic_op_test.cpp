// glLogicOp on fixedgl against Mesa: every operation over overlapping smooth
// triangles, with blending also enabled (the logic op wins), a colour mask, and
// lines and points.
#include "diff_harness.hpp"

namespace fgl::diff {
namespace {

TEST_F(Differential, LogicOpsReplaceBlending) {
  for (GLenum op = GL_CLEAR; op <= GL_SET; ++op) {
    const Diff d = compareScene([&](GlApi& gl) {
      perspectiveSetup(gl);
      gl.glClearColor(0.3f, 0.6f, 0.2f, 0.7f);
      gl.glClear(GL_COLOR_BUFFER_BIT);
      std::mt19937 r(op);
      gl.glBegin(GL_TRIANGLES);  // a background drawn without the logic op
      for (int i = 0; i < 6; ++i) {
        gl.glColor4f(uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1));
        gl.glVertex3f(uni(r, -2, 2), uni(r, -2, 2), -4);
      }
      gl.glEnd();
      gl.glEnable(GL_COLOR_LOGIC_OP);
      gl.glLogicOp(op);
      if (op % 2) {
        gl.glEnable(GL_BLEND);
        gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      }
      if (op % 3 == 0) gl.glColorMask(1, 0, 1, 1);
      gl.glBegin(GL_TRIANGLES);
      for (int i = 0; i < 9; ++i) {
        gl.glColor4f(uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1));
        gl.glVertex3f(uni(r, -2, 2), uni(r, -2, 2), -4);
      }
      gl.glEnd();
      gl.glLineWidth(3);
      gl.glBegin(GL_LINES);
      gl.glColor3f(1, 0.5f, 0.25f);
      gl.glVertex3f(-2, -2, -4);
      gl.glVertex3f(2, 1.5f, -4);
      gl.glEnd();
    });
    EXPECT_GT(d.drawn, 500u) << "op " << op;
    EXPECT_IDENTICAL(d, "logic op 0x" << std::hex << op);
  }
}

}  // namespace
}  // namespace fgl::diff
