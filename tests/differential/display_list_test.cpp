// Display lists on fixedgl against Mesa (llvmpipe): the same lists compiled and
// called on both, images and depth compared bit for bit, and the GL errors of
// every step compared. The scenes aim at what a list changes compared with
// immediate mode: the indexed quad split, merged and converted primitives,
// per-vertex versus current attributes, copies of pointer arguments.
#include <string>
#include <vector>

#include "diff_harness.hpp"

namespace fgl::diff {
namespace {

// Quads whose colours are not affine in position: the diagonal shows.
void nonAffineQuads(GlApi& gl, float x0, float y0) {
  static const float kColors[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  for (int q = 0; q < 2; ++q) {
    gl.glBegin(GL_QUADS);
    const float x = x0 + 0.9f * q;
    const float xy[4][2] = {{x, y0}, {x + 0.8f, y0 + 0.1f}, {x + 0.7f, y0 + 0.8f}, {x - 0.1f, y0 + 0.7f}};
    for (int v = 0; v < 4; ++v) {
      gl.glColor3f(kColors[v][0], kColors[v][1], kColors[v][2]);
      gl.glVertex2f(xy[v][0], xy[v][1]);
    }
    gl.glEnd();
  }
}

void orthoSetup(GlApi& gl) {
  gl.glClearColor(0, 0, 0, 0);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glOrtho(-1, 1, -1, 1, -1, 1);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
}

TEST_F(Differential, ListQuadsUseTheIndexedDiagonal) {
  for (int variant = 0; variant < 4; ++variant) {
    const Diff d = compareScene([&](GlApi& gl) {
      orthoSetup(gl);
      if (variant & 1) gl.glShadeModel(GL_FLAT);
      gl.glNewList(1, variant & 2 ? GL_COMPILE_AND_EXECUTE : GL_COMPILE);
      nonAffineQuads(gl, -0.9f, -0.9f);
      gl.glEndList();
      if (!(variant & 2)) gl.glCallList(1);
      gl.glTranslatef(0, 1.0f, 0);
      gl.glCallList(1);
      nonAffineQuads(gl, -0.9f, -0.95f);  // immediate mode, for contrast (other diagonal)
    });
    EXPECT_GT(d.drawn, 800u) << "variant " << variant;
    EXPECT_IDENTICAL(d, "list quads variant " << variant);
  }
}

// A lit sphere compiled once, called under several transforms and materials
// set outside the list: the normals are per-vertex, the material is current.
TEST_F(Differential, ListLitSphereUnderManyTransforms) {
  for (int variant = 0; variant < 3; ++variant) {
    const Diff d = compareScene([&](GlApi& gl) {
      perspectiveSetup(gl);
      gl.glEnable(GL_DEPTH_TEST);
      gl.glEnable(GL_LIGHTING);
      gl.glEnable(GL_LIGHT0);
      if (variant == 1) {
        gl.glEnable(GL_COLOR_MATERIAL);
        gl.glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
      }
      const GLuint base = gl.glGenLists(2);
      gl.glNewList(base, GL_COMPILE);
      sphere(gl, 12, 8, 0.6f);
      gl.glEndList();
      gl.glNewList(base + 1, GL_COMPILE);  // light position, transformed when called
      const float pos[4] = {1, 1, 2, variant == 2 ? 1.0f : 0.0f};
      gl.glLightfv(GL_LIGHT0, GL_POSITION, pos);
      gl.glEndList();
      gl.glTranslatef(0, 0, -4);
      gl.glCallList(base + 1);
      for (int i = 0; i < 3; ++i) {
        gl.glPushMatrix();
        gl.glTranslatef(-1.2f + 1.2f * i, 0.3f * i - 0.3f, 0);
        const float dif[4] = {0.3f * i + 0.2f, 0.8f - 0.2f * i, 0.5f, 1};
        gl.glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
        gl.glColor3f(dif[1], dif[0], 0.3f);
        gl.glCallList(base);
        gl.glPopMatrix();
      }
    });
    EXPECT_GT(d.drawn, 600u) << "variant " << variant;
    EXPECT_IDENTICAL(d, "list sphere variant " << variant);
  }
}

// Every primitive in lists, with the conversions the compiler makes: merged
// blocks, 2-vertex strips and 3-vertex fans, short blocks padded, line strips
// next to lines turned into lines (the stipple restarts), a closing loop.
TEST_F(Differential, ListPrimitivesMergedAndConverted) {
  for (int variant = 0; variant < 6; ++variant) {
    const Diff d = compareScene([&](GlApi& gl) {
      orthoSetup(gl);
      if (variant & 1) {
        gl.glEnable(GL_LINE_STIPPLE);
        gl.glLineStipple(2, 0x33f1);
      }
      if (variant & 2) gl.glShadeModel(GL_FLAT);
      if (variant & 4) gl.glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
      std::mt19937 r(unsigned(variant) * 13u + 1u);
      gl.glNewList(7, GL_COMPILE);
      const GLenum modes[] = {GL_LINE_STRIP, GL_LINE_STRIP, GL_LINES,         GL_LINE_LOOP,  GL_TRIANGLE_STRIP,
                              GL_TRIANGLE_STRIP, GL_TRIANGLES, GL_TRIANGLES, GL_TRIANGLE_FAN, GL_POLYGON,
                              GL_QUAD_STRIP, GL_POINTS,     GL_POINTS,         GL_LINE_LOOP};
      const int counts[] = {5, 2, 4, 6, 5, 3, 3, 6, 3, 5, 6, 3, 2, 4};
      for (size_t p = 0; p < std::size(modes); ++p) {
        gl.glBegin(modes[p]);
        for (int v = 0; v < counts[p]; ++v) {
          gl.glColor3f(uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1));
          gl.glVertex2f(uni(r, -0.95f, 0.95f), uni(r, -0.95f, 0.95f));
        }
        gl.glEnd();
      }
      gl.glEndList();
      gl.glCallList(7);
    }, 96, 96);
    EXPECT_GT(d.drawn, 300u) << "variant " << variant;
    EXPECT_IDENTICAL(d, "list primitives variant " << variant);
  }
}

// A colour given before glBegin inside the list is a current value (constant
// for the draw), one given inside is per-vertex; the current colour after the
// call is the list's last vertex colour.
TEST_F(Differential, ListColourBeforeAndInsideBlocks) {
  for (int variant = 0; variant < 4; ++variant) {
    const Diff d = compareScene([&](GlApi& gl) {
      perspectiveSetup(gl);
      gl.glTranslatef(0, 0, -3);
      if (variant >= 2) {
        gl.glEnable(GL_LIGHTING);
        gl.glEnable(GL_LIGHT0);
        gl.glEnable(GL_COLOR_MATERIAL);
      }
      gl.glNewList(3, GL_COMPILE);
      gl.glColor3f(0.9f, 0.2f, 0.3f);
      gl.glNormal3f(0, 0, 1);
      gl.glBegin(GL_TRIANGLES);
      gl.glVertex3f(-1, -1, 0); gl.glVertex3f(0, -1, 0); gl.glVertex3f(-0.5f, 0, 0);
      gl.glEnd();
      gl.glBegin(GL_TRIANGLES);
      if (variant & 1) gl.glColor3f(0.1f, 0.8f, 0.4f);
      gl.glVertex3f(0.1f, -1, 0); gl.glVertex3f(1, -1, 0);
      gl.glColor3f(0.3f, 0.3f, 1.0f);
      gl.glVertex3f(0.5f, 0, 0);
      gl.glEnd();
      gl.glEndList();
      gl.glCallList(3);
      // The current colour (and colour material) now come from the list.
      gl.glBegin(GL_TRIANGLES);
      gl.glVertex3f(-0.5f, 0.1f, 0); gl.glVertex3f(0.5f, 0.1f, 0); gl.glVertex3f(0, 1, 0);
      gl.glEnd();
    });
    EXPECT_GT(d.drawn, 300u) << "variant " << variant;
    EXPECT_IDENTICAL(d, "list colours variant " << variant);
  }
}

// Arrays are read when the list is compiled: changing them afterwards, or
// disabling them, does not change what the list draws.
TEST_F(Differential, ListCopiesArraysAndPointerArguments) {
  const Diff d = compareScene([&](GlApi& gl) {
    orthoSetup(gl);
    std::vector<float> xy, rgb;
    for (int i = 0; i < 12; ++i) {
      xy.push_back(-0.9f + 0.15f * i);
      xy.push_back(i % 2 ? 0.4f : -0.3f);
      rgb.insert(rgb.end(), {i / 12.0f, 1 - i / 12.0f, 0.5f});
    }
    gl.glEnableClientState(GL_VERTEX_ARRAY);
    gl.glEnableClientState(GL_COLOR_ARRAY);
    gl.glVertexPointer(2, GL_FLOAT, 0, xy.data());
    gl.glColorPointer(3, GL_FLOAT, 0, rgb.data());
    float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.05f, -0.4f, 0, 1};
    gl.glNewList(5, GL_COMPILE);
    gl.glDrawArrays(GL_TRIANGLE_STRIP, 0, 12);
    gl.glMultMatrixf(m);
    const GLushort idx[] = {0, 2, 4, 6, 1, 3, 5, 7};
    gl.glDrawElements(GL_QUADS, 8, GL_UNSIGNED_SHORT, idx);
    gl.glEndList();
    for (float& v : xy) v = -v;  // must not matter
    m[12] = 5;
    gl.glDisableClientState(GL_COLOR_ARRAY);
    gl.glColor3f(1, 1, 0);
    gl.glCallList(5);
    gl.glDisableClientState(GL_VERTEX_ARRAY);
  });
  EXPECT_GT(d.drawn, 300u);
  EXPECT_IDENTICAL(d, "list arrays");
}

// Nested lists, glCallLists with every type of name, glListBase, a list
// calling a deleted or missing one, and glMaterial between vertices.
TEST_F(Differential, NestedListsCallListsAndMaterialInsideBlocks) {
  const Diff d = compareScene([&](GlApi& gl) {
    perspectiveSetup(gl);
    gl.glEnable(GL_LIGHTING);
    gl.glEnable(GL_LIGHT0);
    gl.glEnable(GL_DEPTH_TEST);
    gl.glTranslatef(0, 0, -5);
    gl.glNewList(10, GL_COMPILE);  // one small lit strip with materials between vertices
    gl.glBegin(GL_TRIANGLE_STRIP);
    for (int j = 0; j < 6; ++j) {
      const float dif[4] = {0.2f * j, 1 - 0.15f * j, 0.4f, 1};
      if (j % 2 == 0) gl.glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
      gl.glNormal3f(0.1f * j, 0.2f, 1);
      gl.glVertex3f(0.2f * j, j % 2 ? 0.3f : 0.0f, 0);
    }
    gl.glEnd();
    gl.glEndList();
    gl.glNewList(11, GL_COMPILE);
    gl.glTranslatef(0.35f, 0, 0);
    gl.glCallList(10);
    gl.glCallList(999);  // no such list: nothing
    gl.glEndList();
    gl.glNewList(12, GL_COMPILE);
    gl.glCallList(11);
    gl.glTranslatef(-0.35f, 0.45f, 0);
    gl.glCallList(11);
    gl.glEndList();
    gl.glTranslatef(-2.2f, -1.8f, 0);
    gl.glListBase(10);
    const GLubyte ub[] = {2, 1};
    const GLbyte b[] = {1, 2};
    const GLshort s[] = {2};
    const GLuint ui[] = {1};
    const GLfloat f[] = {2.0f};
    const GLubyte two[] = {0, 12};
    const GLubyte three[] = {0, 0, 11};
    const GLubyte four[] = {0, 0, 0, 12};
    gl.glCallLists(2, GL_UNSIGNED_BYTE, ub);
    gl.glTranslatef(0.9f, 0, 0);
    gl.glCallLists(2, GL_BYTE, b);
    gl.glTranslatef(0, 0.9f, 0);
    gl.glCallLists(1, GL_SHORT, s);
    gl.glCallLists(1, GL_UNSIGNED_INT, ui);
    gl.glTranslatef(0.9f, 0, 0);
    gl.glCallLists(1, GL_FLOAT, f);
    gl.glListBase(0);
    gl.glTranslatef(0, 0.9f, 0);
    gl.glCallLists(1, GL_2_BYTES, two);
    gl.glTranslatef(-0.9f, 0, 0);
    gl.glCallLists(1, GL_3_BYTES, three);
    gl.glTranslatef(-0.9f, 0, 0);
    gl.glCallLists(1, GL_4_BYTES, four);
    gl.glDeleteLists(11, 1);
    gl.glTranslatef(0, -0.5f, 0);
    gl.glCallList(12);  // 11 is gone: only its translations vanish with it
  }, 96, 96);
  EXPECT_GT(d.drawn, 500u);
  EXPECT_IDENTICAL(d, "nested lists");
}

// The errors of list commands and of commands compiled into lists, step by
// step: compile-time errors are stored and raised when the list executes.
TEST_F(Differential, ListErrorsMatchMesa) {
  using Steps = std::vector<std::function<void(GlApi&)>>;
  const Steps steps = {
      [](GlApi& gl) { gl.glNewList(0, GL_COMPILE); },
      [](GlApi& gl) { gl.glNewList(1, 0x1234); },
      [](GlApi& gl) { gl.glEndList(); },
      [](GlApi& gl) { gl.glGenLists(-1); },
      [](GlApi& gl) { gl.glDeleteLists(1, -1); },
      [](GlApi& gl) { gl.glCallLists(1, 0x1234, "a"); },
      [](GlApi& gl) { gl.glCallLists(-1, GL_UNSIGNED_BYTE, "a"); },
      [](GlApi& gl) { gl.glNewList(2, GL_COMPILE); },
      [](GlApi& gl) { gl.glNewList(3, GL_COMPILE); },  // nested glNewList
      [](GlApi& gl) { gl.glEnable(0x1234); },         // compiled, raised later
      [](GlApi& gl) { gl.glMaterialf(0x1234, GL_SHININESS, 3); },
      [](GlApi& gl) { gl.glMaterialf(GL_FRONT, 0x1234, 3); },
      [](GlApi& gl) { gl.glBegin(0x1234); },
      [](GlApi& gl) { gl.glBegin(GL_TRIANGLES); },
      [](GlApi& gl) { gl.glTranslatef(1, 0, 0); },  // inside a compiled block
      [](GlApi& gl) { gl.glBegin(GL_POINTS); },      // recursive
      [](GlApi& gl) { gl.glVertex2f(0, 0); },
      [](GlApi& gl) { gl.glEnd(); },
      [](GlApi& gl) { gl.glDrawArrays(0x1234, 0, 3); },
      [](GlApi& gl) { gl.glDrawElements(GL_POINTS, 1, GL_FLOAT, "abcd"); },
      [](GlApi& gl) { gl.glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 100); },
      [](GlApi& gl) { gl.glEndList(); },
      [](GlApi& gl) { gl.glCallList(2); },
      [](GlApi& gl) { gl.glCallList(2); },
      [](GlApi& gl) { gl.glNewList(4, GL_COMPILE_AND_EXECUTE); },
      [](GlApi& gl) { gl.glMatrixMode(0x1234); },
      [](GlApi& gl) { gl.glBegin(GL_LINES); },
      [](GlApi& gl) { gl.glScalef(1, 2, 3); },
      [](GlApi& gl) { gl.glEnd(); },
      [](GlApi& gl) { gl.glEndList(); },
      [](GlApi& gl) { gl.glBegin(GL_POINTS); },
      [](GlApi& gl) { gl.glCallList(4); },  // the list starts primitives
      [](GlApi& gl) { gl.glEnd(); },
  };
  auto run = [&](GlApi& gl) {
    Surface s(gl, 16, 16);
    std::vector<std::string> out;
    for (size_t i = 0; i < steps.size(); ++i) {
      steps[i](gl);
      std::string errors;
      for (GLenum e; (e = gl.glGetError()) != GL_NO_ERROR && errors.size() < 40;) errors += std::to_string(e) + " ";
      GLint index = -1, mode = -1, base = -1;
      gl.glGetIntegerv(GL_LIST_INDEX, &index);
      gl.glGetIntegerv(GL_LIST_MODE, &mode);
      gl.glGetIntegerv(GL_LIST_BASE, &base);
      gl.glGetError();
      out.push_back("step " + std::to_string(i) + ": errors " + errors + " index " + std::to_string(index) +
                    " mode " + std::to_string(mode) + " base " + std::to_string(base) + " isList(2) " +
                    std::to_string(gl.glIsList(2)));
    }
    return out;
  };
  const auto m = run(apis().mesa), f = run(apis().fixed);
  ASSERT_EQ(m.size(), f.size());
  for (size_t i = 0; i < m.size(); ++i) EXPECT_EQ(m[i], f[i]);
}


// A compiled-and-executed glBegin/glEnd cut by glCallList: the rest of the
// block runs call by call (a recursion here used to crash). Mesa itself reads
// out of bounds when a glCallList cuts a compiled block (AddressSanitizer, in
// both compile modes), so its side draws what the list means, in immediate mode.
TEST_F(Differential, CompileAndExecuteBlockCutByCallList) {
  auto immediateBlock = [](GlApi& gl) {
    gl.glBegin(GL_TRIANGLES);
    gl.glColor3f(0.2f, 0.9f, 0.3f);
    gl.glVertex2f(-0.8f, -0.8f);
    gl.glColor3f(0.9f, 0.3f, 0.2f);  // list 20's contents
    gl.glVertex2f(0.8f, -0.8f);
    gl.glColor3f(0.2f, 0.3f, 0.9f);
    gl.glVertex2f(0, 0.8f);
    gl.glEnd();
  };
  Apis& a = apis();
  const Frame m = renderScene(a.mesa, [&](GlApi& gl) {
    orthoSetup(gl);
    immediateBlock(gl);  // what GL_COMPILE_AND_EXECUTE executes
    gl.glTranslatef(0.1f, 0.05f, 0);
    immediateBlock(gl);  // what glCallList(21) replays
  }, 64, 64);
  const Frame f = renderScene(a.fixed, [&](GlApi& gl) {
    orthoSetup(gl);
    gl.glNewList(20, GL_COMPILE);
    gl.glColor3f(0.9f, 0.3f, 0.2f);
    gl.glVertex2f(0.8f, -0.8f);
    gl.glEndList();
    gl.glNewList(21, GL_COMPILE_AND_EXECUTE);
    gl.glBegin(GL_TRIANGLES);
    gl.glColor3f(0.2f, 0.9f, 0.3f);
    gl.glVertex2f(-0.8f, -0.8f);
    gl.glCallList(20);
    gl.glColor3f(0.2f, 0.3f, 0.9f);
    gl.glVertex2f(0, 0.8f);
    gl.glEnd();
    gl.glEndList();
    gl.glTranslatef(0.1f, 0.05f, 0);
    gl.glCallList(21);
  }, 64, 64);
  const Diff d = compareFrames(m, f, 64, 64);
  EXPECT_GT(d.drawn, 500u);
  EXPECT_IDENTICAL(d, "compile and execute, cut block");
}

}  // namespace
}  // namespace fgl::diff
