// Selection and feedback on fixedgl against Mesa (llvmpipe): the same calls on
// both, then every value the selection or feedback buffer received compared
// exactly (hit records as integers, feedback values as float bits), with the
// values glRenderMode returned and the errors recorded. Scenes: picking with a
// pick matrix, every name-stack operation and its limits, every feedback type
// for every primitive type (clipped, culled, unfilled, flat and smooth, lit),
// stippled lines, polygon offset, raster positions, bitmaps and pass-through,
// vertex arrays and display lists, buffer overflow.
#include <cstring>
#include <sstream>
#include <vector>

#include "diff_harness.hpp"

namespace fgl::diff {
namespace {

constexpr int kBufferSize = 8192;
constexpr GLuint kSelectSentinel = 0xdeadbeefu;
constexpr uint32_t kFeedbackSentinel = 0x7fc0dead;  // a NaN nobody writes

// What one implementation did: both buffers (pre-filled with sentinels) and a
// log of returned values, errors and queries in call order.
struct Capture {
  std::vector<GLfloat> feedback;
  std::vector<GLuint> select;
  std::vector<int64_t> log;
  Capture() : feedback(kBufferSize), select(kBufferSize, kSelectSentinel) {
    for (auto& f : feedback) std::memcpy(&f, &kFeedbackSentinel, sizeof f);
  }
  void note(int64_t v) { log.push_back(v); }
  void noteError(GlApi& gl) { note(int64_t(gl.glGetError()) + 1000000); }
  void noteInt(GlApi& gl, GLenum pname) {
    GLint v = -12345;
    gl.glGetIntegerv(pname, &v);
    note(v);
  }
};
using ModeScene = std::function<void(GlApi&, Capture&)>;

Capture runOn(GlApi& gl, const ModeScene& scene, int w, int h) {
  Surface s(gl, w, h);
  Capture r;
  scene(gl, r);
  r.noteError(gl);
  return r;
}

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

std::string describeFeedback(const std::vector<GLfloat>& a, const std::vector<GLfloat>& b, size_t at) {
  std::ostringstream o;
  const size_t from = at > 6 ? at - 6 : 0;
  for (size_t i = from; i < at + 6 && i < a.size(); ++i)
    o << "\n   [" << i << "] Mesa " << a[i] << " (0x" << std::hex << bits(a[i]) << std::dec << ")  fixedgl " << b[i]
      << " (0x" << std::hex << bits(b[i]) << std::dec << ")" << (i == at ? "  <--" : "");
  return o.str();
}

// Runs `scene` on both and compares everything; returns the number of values
// written to either buffer by Mesa (so a test can check it did something).
size_t expectSame(const ModeScene& scene, const std::string& what, int w = 64, int h = 64) {
  const Capture m = runOn(apis().mesa, scene, w, h);
  const Capture f = runOn(apis().fixed, scene, w, h);
  EXPECT_EQ(m.log, f.log) << what << ": returned values / errors / queries differ";
  if (std::getenv("FGL_SF_DUMP")) {
    for (const Capture* c : {&m, &f}) {
      std::fprintf(stderr, "%s:", c == &m ? "mesa" : "fixedgl");
      for (size_t i = 0; i < 400 && bits(c->feedback[i]) != kFeedbackSentinel; ++i) std::fprintf(stderr, " %g", c->feedback[i]);
      std::fprintf(stderr, "\n");
    }
  }
  size_t written = 0;
  for (size_t i = 0; i < size_t(kBufferSize); ++i) {
    if (bits(m.feedback[i]) != kFeedbackSentinel || m.select[i] != kSelectSentinel) written = i + 1;
  }
  for (size_t i = 0; i < size_t(kBufferSize); ++i)
    if (bits(m.feedback[i]) != bits(f.feedback[i])) {
      ADD_FAILURE() << what << ": feedback value " << i << " differs" << describeFeedback(m.feedback, f.feedback, i);
      break;
    }
  for (size_t i = 0; i < size_t(kBufferSize); ++i)
    if (m.select[i] != f.select[i]) {
      ADD_FAILURE() << what << ": selection value " << i << " differs: Mesa " << m.select[i] << ", fixedgl "
                    << f.select[i];
      break;
    }
  return written;
}

// gluPickMatrix by hand: a dx x dy region around window (x, y) fills the view volume.
void pickMatrix(GlApi& gl, float x, float y, float dx, float dy, const GLint vp[4]) {
  gl.glTranslatef((float(vp[2]) - 2 * (x - float(vp[0]))) / dx, (float(vp[3]) - 2 * (y - float(vp[1]))) / dy, 0);
  gl.glScalef(float(vp[2]) / dx, float(vp[3]) / dy, 1.0f);
}

void beginFeedback(GlApi& gl, Capture& r, GLenum type, GLsizei size = kBufferSize) {
  gl.glFeedbackBuffer(size, type, r.feedback.data());
  r.note(gl.glRenderMode(GL_FEEDBACK));
}
void beginSelect(GlApi& gl, Capture& r, GLsizei size = kBufferSize) {
  gl.glSelectBuffer(size, r.select.data());
  r.note(gl.glRenderMode(GL_SELECT));
}
void endMode(GlApi& gl, Capture& r) { r.note(gl.glRenderMode(GL_RENDER)); }

const GLenum kTypes[] = {GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE};
const GLenum kPrimitives[] = {GL_POINTS,         GL_LINES,        GL_LINE_STRIP, GL_LINE_LOOP,  GL_TRIANGLES,
                              GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,      GL_QUAD_STRIP, GL_POLYGON};

// A random vertex under perspectiveSetup's frustum: anywhere (some outside the
// near plane and the sides) or inside. The reference leaves the colours of the
// vertices its clipper creates unset under flat shading (draw_pipe_clip.c
// interpolates only non-constant attributes; the new vertex keeps whatever its
// scratch slot held), so filled, flat-shaded polygons stay inside.
void randomVertex(GlApi& gl, std::mt19937& rng, bool inside) {
  if (inside)
    gl.glVertex3f(uni(rng, -1.2f, 1.2f), uni(rng, -1.2f, 1.2f), uni(rng, -9, -2.6f));
  else
    gl.glVertex3f(uni(rng, -2.6f, 2.6f), uni(rng, -2.6f, 2.6f), uni(rng, -9, -0.5f));
}

// Random primitives, a colour and a texture coordinate per vertex.
void randomPrimitives(GlApi& gl, std::mt19937& rng, GLenum prim, int vertices, bool inside = false) {
  gl.glBegin(prim);
  for (int i = 0; i < vertices; ++i) {
    gl.glColor4f(uni(rng, -0.2f, 1.2f), uni(rng, 0, 1), uni(rng, 0, 1), uni(rng, 0, 1));
    gl.glTexCoord4f(uni(rng, -2, 2), uni(rng, -2, 2), uni(rng, -2, 2), uni(rng, 0.5f, 2));
    gl.glNormal3f(uni(rng, -1, 1), uni(rng, -1, 1), 1);
    randomVertex(gl, rng, inside);
  }
  gl.glEnd();
}
bool isPolygonPrimitive(GLenum prim) { return prim >= GL_TRIANGLES && prim <= GL_POLYGON; }

// ---------------------------------------------------------------- feedback

TEST_F(Differential, FeedbackEveryTypeAndPrimitive) {
  size_t total = 0;
  for (GLenum type : kTypes)
    for (GLenum prim : kPrimitives)
      for (int variant = 0; variant < 4; ++variant) {
        total += expectSame(
            [&](GlApi& gl, Capture& r) {
              std::mt19937 rng(unsigned(type * 131 + prim * 17 + GLenum(variant)));
              perspectiveSetup(gl);
              if (variant & 1) gl.glShadeModel(GL_FLAT);
              if (variant & 2) gl.glViewport(5, 3, 50, 57);
              beginFeedback(gl, r, type);
              const bool inside = (variant & 1) && isPolygonPrimitive(prim);
              for (int k = 0; k < 3; ++k) randomPrimitives(gl, rng, prim, 4 + pick(rng, 9), inside);
              endMode(gl, r);
            },
            "type 0x" + std::to_string(type) + " primitive " + std::to_string(prim) + " variant " +
                std::to_string(variant));
      }
  EXPECT_GT(total, 10000u);
}

// (Per-vertex edge flags are left out: the reference's feedback draw drops the
// edge-flag vertex element (st_draw_feedback.c passes vp->num_inputs, without the
// passthrough edge flag st_atom_array.cpp adds), so whether unfilled edges appear
// then depends on the draw module's history; fixedgl keeps the flags as given.)
TEST_F(Differential, FeedbackPolygonModesCullingTwoSided) {
  const GLenum kModes[] = {GL_FILL, GL_LINE, GL_POINT};
  for (int variant = 0; variant < 72; ++variant) {
    const size_t n = expectSame(
        [&](GlApi& gl, Capture& r) {
          std::mt19937 rng(unsigned(variant) + 7u);
          perspectiveSetup(gl);
          gl.glPolygonMode(GL_FRONT, kModes[variant % 3]);
          gl.glPolygonMode(GL_BACK, kModes[(variant / 3) % 3]);
          if ((variant / 9) % 2) gl.glFrontFace(GL_CW);
          const int cull = (variant / 18) % 4;  // none, back, front, both
          if (cull) {
            gl.glEnable(GL_CULL_FACE);
            gl.glCullFace(cull == 1 ? GL_BACK : cull == 2 ? GL_FRONT : GL_FRONT_AND_BACK);
          }
          if (variant % 2) gl.glShadeModel(GL_FLAT);
          // (Lit only without culling: with culling on, the reference returned lit colours that its own
          // stages never wrote for clipped and back-facing vertices (stale scratch values, zeroed green
          // and blue); not reproducible, so not compared.)
          if (variant % 4 >= 2 && cull == 0) {
            LightingConfig{uint32_t(variant)}.apply(gl);
            gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
          }
          beginFeedback(gl, r, GL_3D_COLOR);
          for (GLenum prim : {GL_TRIANGLES, GL_QUADS, GL_POLYGON, GL_TRIANGLE_STRIP, GL_QUAD_STRIP, GL_LINES}) {
            gl.glBegin(prim);
            for (int i = 0; i < 8; ++i) {
              gl.glColor4f(uni(rng, 0, 1), uni(rng, 0, 1), uni(rng, 0, 1), 1);
              gl.glNormal3f(uni(rng, -1, 1), uni(rng, -1, 1), uni(rng, -1, 1));
              randomVertex(gl, rng, variant % 2 == 1);
            }
            gl.glEnd();
          }
          endMode(gl, r);
        },
        "polygon modes variant " + std::to_string(variant));
    EXPECT_GT(n, 0u);
  }
}

TEST_F(Differential, FeedbackLineStippleAndResetTokens) {
  for (int variant = 0; variant < 8; ++variant)
    expectSame(
        [&](GlApi& gl, Capture& r) {
          std::mt19937 rng(unsigned(variant) + 99u);
          perspectiveSetup(gl);
          if (variant & 1) {
            gl.glEnable(GL_LINE_STIPPLE);
            gl.glLineStipple(2, 0xf0f0);
          }
          if (variant & 2) gl.glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
          if (variant & 4) gl.glShadeModel(GL_FLAT);
          beginFeedback(gl, r, GL_3D_COLOR);
          for (GLenum prim : {GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES, GL_POLYGON, GL_QUADS, GL_LINE_STRIP})
            randomPrimitives(gl, rng, prim, 8, (variant & 4) != 0);
          randomPrimitives(gl, rng, GL_LINES, 4);
          endMode(gl, r);
          // The pending reset survives a render-mode change.
          beginFeedback(gl, r, GL_2D);
          randomPrimitives(gl, rng, GL_LINES, 4);
          endMode(gl, r);
        },
        "stipple variant " + std::to_string(variant));
}

TEST_F(Differential, FeedbackPolygonOffsetAndUserClipPlanes) {
  for (int variant = 0; variant < 12; ++variant)
    expectSame(
        [&](GlApi& gl, Capture& r) {
          std::mt19937 rng(unsigned(variant) + 555u);
          perspectiveSetup(gl);
          gl.glPolygonOffset(variant % 3 ? 2.5f : 0.0f, variant % 2 ? 100.0f : 0.0f);
          const GLenum modes[] = {GL_FILL, GL_LINE, GL_POINT};
          gl.glPolygonMode(GL_FRONT_AND_BACK, modes[(variant / 2) % 3]);
          gl.glEnable(GL_POLYGON_OFFSET_FILL);
          if (variant >= 6) {
            gl.glEnable(GL_POLYGON_OFFSET_LINE);
            gl.glEnable(GL_POLYGON_OFFSET_POINT);
            const GLdouble plane[4] = {1, 0.5, 0, 0.8};
            gl.glClipPlane(GL_CLIP_PLANE0, plane);
            gl.glEnable(GL_CLIP_PLANE0);
          }
          beginFeedback(gl, r, GL_4D_COLOR_TEXTURE);
          for (GLenum prim : {GL_TRIANGLES, GL_QUADS, GL_LINES, GL_POINTS}) randomPrimitives(gl, rng, prim, 12);
          endMode(gl, r);
        },
        "offset variant " + std::to_string(variant));
}

TEST_F(Differential, FeedbackLitColours) {
  for (int variant = 0; variant < 24; ++variant)
    expectSame(
        [&](GlApi& gl, Capture& r) {
          perspectiveSetup(gl);
          LightingConfig{uint32_t(variant) + 40u}.apply(gl);
          if (variant % 3 == 1) gl.glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
          if (variant % 3 == 2) {
            gl.glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
            gl.glEnable(GL_COLOR_MATERIAL);
          }
          if (variant % 4 == 3) gl.glShadeModel(GL_FLAT);
          gl.glTranslatef(0, 0, -4);
          gl.glRotatef(float(variant * 13), 1, 1, 0);
          beginFeedback(gl, r, variant % 2 ? GL_3D_COLOR : GL_4D_COLOR_TEXTURE);
          gl.glColor4f(0.8f, 0.4f, 0.2f, 0.7f);
          sphere(gl, 6, 4, variant % 4 == 3 ? 1.0f : 1.5f);  // (flat: unclipped)
          endMode(gl, r);
        },
        "lit variant " + std::to_string(variant));
}

TEST_F(Differential, FeedbackConstantColoursArraysAndTextureMatrix) {
  static const GLfloat kVerts[] = {-1, -1, -3, 1, -1, -4, 1, 1, -3, -1, 1, -5, 0, 0, -1.5f, 3, 0, -2};
  static const GLfloat kCols[] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 0, 0.5f, 0, 1, 1, 1, 0.5f, 0.5f, 0.5f, 1};
  static const GLushort kIdx[] = {0, 1, 2, 2, 3, 0, 4, 5, 1};
  expectSame(
      [&](GlApi& gl, Capture& r) {
        perspectiveSetup(gl);
        gl.glMatrixMode(GL_TEXTURE);
        gl.glRotatef(30, 0, 0, 1);  // texturing is off: the matrix does not apply
        gl.glMatrixMode(GL_MODELVIEW);
        beginFeedback(gl, r, GL_4D_COLOR_TEXTURE);
        gl.glColor4f(2.0f, -0.5f, 0.25f, 1.5f);  // a colour the batch does not vary: clamped as a vertex output
        gl.glTexCoord4f(0.5f, 0.25f, -1, 2);
        gl.glBegin(GL_TRIANGLES);
        gl.glVertex3f(-1, -1, -3);
        gl.glVertex3f(1, -1, -3);
        gl.glVertex3f(0, 1, -3);
        gl.glEnd();
        gl.glVertexPointer(3, GL_FLOAT, 0, kVerts);
        gl.glEnableClientState(GL_VERTEX_ARRAY);
        gl.glDrawArrays(GL_TRIANGLE_FAN, 0, 6);
        gl.glColorPointer(4, GL_FLOAT, 0, kCols);
        gl.glEnableClientState(GL_COLOR_ARRAY);
        gl.glDrawElements(GL_TRIANGLES, 9, GL_UNSIGNED_SHORT, kIdx);
        gl.glDrawArrays(GL_QUADS, 0, 4);
        gl.glDrawArrays(GL_LINE_LOOP, 0, 6);
        endMode(gl, r);
      },
      "constant colours and arrays");
}

TEST_F(Differential, FeedbackRasterPositionsBitmapsPassThrough) {
  static const GLubyte kBits[8] = {0xff, 0x81, 0x81, 0x81, 0x81, 0x81, 0x81, 0xff};
  for (GLenum type : kTypes)
    expectSame(
        [&](GlApi& gl, Capture& r) {
          perspectiveSetup(gl);
          gl.glEnable(GL_LIGHTING);
          gl.glEnable(GL_LIGHT0);
          beginFeedback(gl, r, type);
          gl.glPassThrough(1.5f);
          gl.glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
          gl.glTexCoord4f(1, 2, 3, 4);
          gl.glRasterPos3f(0.3f, -0.2f, -3);
          gl.glBitmap(8, 8, 1, 2, 9, 1, kBits);
          gl.glBitmap(0, 0, 0, 0, 3, 3, nullptr);  // a move only: still a token
          gl.glPassThrough(-7.25f);
          gl.glRasterPos4f(0.5f, 0.5f, -2, 2);
          gl.glBitmap(8, 8, 0, 0, 0, 0, kBits);
          gl.glRasterPos3f(100, 0, -3);  // clipped: invalid, no token
          gl.glBitmap(8, 8, 0, 0, 0, 0, kBits);
          gl.glWindowPos3f(10.5f, 20.25f, 0.75f);
          gl.glBitmap(8, 8, 0, 0, 1, 1, kBits);
          gl.glDisable(GL_LIGHTING);
          gl.glBegin(GL_POINTS);
          gl.glVertex3f(0, 0, -3);
          gl.glEnd();
          gl.glPassThrough(3);
          endMode(gl, r);
          gl.glPassThrough(4);  // outside feedback: nothing
          r.noteError(gl);
        },
        "raster positions type " + std::to_string(type));
}

TEST_F(Differential, FeedbackOverflowAndDisplayLists) {
  for (int size : {0, 1, 7, 20, 33})
    expectSame(
        [&](GlApi& gl, Capture& r) {
          perspectiveSetup(gl);
          gl.glFeedbackBuffer(size, GL_3D_COLOR, r.feedback.data());
          r.noteError(gl);
          r.note(gl.glRenderMode(GL_FEEDBACK));
          r.noteError(gl);
          r.noteInt(gl, GL_RENDER_MODE);
          const GLuint list = gl.glGenLists(1);
          gl.glNewList(list, GL_COMPILE);
          gl.glPassThrough(9);
          gl.glBegin(GL_TRIANGLES);
          gl.glVertex3f(-1, -1, -3);
          gl.glVertex3f(1, -1, -3);
          gl.glVertex3f(0, 1, -3);
          gl.glEnd();
          gl.glEndList();
          gl.glCallList(list);
          gl.glCallList(list);
          r.note(gl.glRenderMode(GL_RENDER));
          r.note(gl.glRenderMode(GL_FEEDBACK));  // the count restarts
          gl.glCallList(list);
          r.note(gl.glRenderMode(GL_RENDER));
          gl.glDeleteLists(list, 1);
        },
        "overflow size " + std::to_string(size));
}

// ---------------------------------------------------------------- selection

// A grid of named, overlapping objects (quads, triangles, lines, points) picked
// at many window positions through a pick matrix.
TEST_F(Differential, SelectPicking) {
  size_t total = 0;
  for (int pickIndex = 0; pickIndex < 40; ++pickIndex)
    total += expectSame(
        [&](GlApi& gl, Capture& r) {
          std::mt19937 rng(unsigned(pickIndex) + 1234u);
          const GLint vp[4] = {0, 0, 64, 64};
          beginSelect(gl, r);
          gl.glInitNames();
          gl.glMatrixMode(GL_PROJECTION);
          gl.glLoadIdentity();
          pickMatrix(gl, uni(rng, 0, 64), uni(rng, 0, 64), uni(rng, 1, 12), uni(rng, 1, 12), vp);
          if (pickIndex % 2)
            gl.glFrustum(-1, 1, -1, 1, 2, 10);
          else
            gl.glOrtho(-3, 3, -3, 3, 1, 12);
          gl.glMatrixMode(GL_MODELVIEW);
          gl.glLoadIdentity();
          if (pickIndex % 5 == 0) {
            gl.glEnable(GL_CULL_FACE);
            gl.glPolygonMode(GL_BACK, GL_POINT);
          }
          gl.glPushName(0);
          for (int i = 0; i < 12; ++i) {
            gl.glLoadName(GLuint(i + 1));
            if (i % 4 == 3) gl.glPushName(GLuint(100 + i));
            const float cx = uni(rng, -2.5f, 2.5f), cy = uni(rng, -2.5f, 2.5f), z = uni(rng, -9, -2.5f);
            const float s = uni(rng, 0.3f, 1.5f);
            const GLenum prims[] = {GL_QUADS, GL_TRIANGLES, GL_LINES, GL_POINTS};
            gl.glBegin(prims[i % 4]);
            gl.glVertex3f(cx - s, cy - s, z);
            gl.glVertex3f(cx + s, cy - s, z + uni(rng, -1, 1));
            gl.glVertex3f(cx + s, cy + s, z);
            gl.glVertex3f(cx - s, cy + s, z + uni(rng, -1, 1));
            gl.glEnd();
            if (i % 4 == 3) gl.glPopName();
          }
          gl.glLoadName(77);
          gl.glRasterPos3f(uni(rng, -0.1f, 0.1f), uni(rng, -0.1f, 0.1f), -5);  // a raster position is a hit too
          gl.glLoadName(78);
          gl.glWindowPos3f(32, 32, 0.5f);
          r.noteInt(gl, GL_NAME_STACK_DEPTH);
          endMode(gl, r);
          r.noteInt(gl, GL_NAME_STACK_DEPTH);
        },
        "pick " + std::to_string(pickIndex));
  EXPECT_GT(total, 100u);
}

TEST_F(Differential, SelectNameStackOperationsAndLimits) {
  expectSame(
      [&](GlApi& gl, Capture& r) {
        perspectiveSetup(gl);
        // Outside GL_SELECT every name command is ignored, errors included.
        gl.glPushName(1);
        gl.glPopName();
        gl.glPopName();
        gl.glLoadName(3);
        gl.glInitNames();
        r.noteError(gl);
        r.noteInt(gl, GL_NAME_STACK_DEPTH);
        beginSelect(gl, r);
        gl.glLoadName(5);  // empty stack: GL_INVALID_OPERATION
        r.noteError(gl);
        gl.glPopName();  // underflow
        r.noteError(gl);
        for (int i = 0; i < 66; ++i) {
          gl.glPushName(GLuint(1000 + i));  // the 65th overflows
          if (i % 16 == 0) {
            gl.glBegin(GL_TRIANGLES);
            gl.glVertex3f(-1, -1, -3);
            gl.glVertex3f(1, -1, -4);
            gl.glVertex3f(0, 1, -9.99f);
            gl.glEnd();
          }
        }
        r.noteError(gl);
        r.noteInt(gl, GL_NAME_STACK_DEPTH);
        r.noteInt(gl, GL_MAX_NAME_STACK_DEPTH);
        // Hits at the near and far planes (z = 1 scales to 2^32, which the reference stores as 0).
        gl.glBegin(GL_POINTS);
        gl.glVertex3f(0, 0, -10);
        gl.glVertex3f(0, 0, -2);
        gl.glEnd();
        gl.glInitNames();
        gl.glPushName(7);
        gl.glBegin(GL_POINTS);
        gl.glVertex3f(0, 0, -10);
        gl.glEnd();
        gl.glPopName();
        gl.glBegin(GL_POINTS);  // a hit with an empty name stack
        gl.glVertex3f(0.5f, 0, -5);
        gl.glEnd();
        gl.glPushName(8);
        gl.glLoadName(9);
        gl.glBegin(GL_LINES);  // wholly clipped: no hit
        gl.glVertex3f(0, 0, -20);
        gl.glVertex3f(1, 0, -30);
        gl.glEnd();
        gl.glLoadName(10);
        gl.glEnable(GL_CULL_FACE);
        gl.glCullFace(GL_FRONT);
        gl.glBegin(GL_TRIANGLES);  // culled: no hit
        gl.glVertex3f(-1, -1, -3);
        gl.glVertex3f(1, -1, -3);
        gl.glVertex3f(0, 1, -3);
        gl.glEnd();
        gl.glRasterPos3f(0, 0, 5);  // behind the eye: invalid, no hit
        r.noteInt(gl, GL_SELECTION_BUFFER_SIZE);
        endMode(gl, r);
        r.noteInt(gl, GL_NAME_STACK_DEPTH);
        r.noteError(gl);
      },
      "name stack");
}

TEST_F(Differential, SelectOverflowAndClearInSelectMode) {
  for (int size : {1, 4, 5, 9, 30})
    expectSame(
        [&](GlApi& gl, Capture& r) {
          perspectiveSetup(gl);
          beginSelect(gl, r, size);
          gl.glInitNames();
          for (int i = 0; i < 5; ++i) {
            gl.glPushName(GLuint(i));
            gl.glBegin(GL_TRIANGLES);
            gl.glVertex3f(-1, -1, -3 - float(i));
            gl.glVertex3f(1, -1, -3);
            gl.glVertex3f(0, 1, -3);
            gl.glEnd();
          }
          endMode(gl, r);
          beginSelect(gl, r, size);  // a second selection starts from the buffer's start
          gl.glPushName(42);
          gl.glRasterPos3f(0, 0, -4);
          endMode(gl, r);
        },
        "select overflow size " + std::to_string(size));
  // glClear and drawing do nothing to the framebuffer outside GL_RENDER.
  const Diff d = compareScene([](GlApi& gl) {
    GLuint buffer[64];
    GLfloat fb[64];
    perspectiveSetup(gl);
    gl.glColor3f(1, 0.5f, 0);
    gl.glBegin(GL_TRIANGLES);
    gl.glVertex3f(-1, -1, -3);
    gl.glVertex3f(1, -1, -3);
    gl.glVertex3f(0, 1, -3);
    gl.glEnd();
    gl.glSelectBuffer(64, buffer);
    gl.glRenderMode(GL_SELECT);
    gl.glClearColor(0, 0, 1, 1);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.glRectf(-1, -1, 1, 1);
    gl.glRenderMode(GL_RENDER);
    gl.glFeedbackBuffer(64, GL_2D, fb);
    gl.glRenderMode(GL_FEEDBACK);
    gl.glClear(GL_COLOR_BUFFER_BIT);
    gl.glRectf(-1, -1, 0, 0);
    gl.glRenderMode(GL_RENDER);
  });
  EXPECT_IDENTICAL(d, "clear in select/feedback mode");
  EXPECT_GT(d.drawn, 100u);
}

TEST_F(Differential, RenderModeErrors) {
  expectSame(
      [&](GlApi& gl, Capture& r) {
        r.note(gl.glRenderMode(GL_SELECT));  // no buffer: an error, but the mode is entered
        r.noteError(gl);
        r.noteInt(gl, GL_RENDER_MODE);
        r.note(gl.glRenderMode(GL_RENDER));
        r.note(gl.glRenderMode(GL_FEEDBACK));
        r.noteError(gl);
        r.noteInt(gl, GL_RENDER_MODE);
        gl.glFeedbackBuffer(10, GL_2D, r.feedback.data());  // in feedback mode
        r.noteError(gl);
        r.note(gl.glRenderMode(0x1234));
        r.noteError(gl);
        r.noteInt(gl, GL_RENDER_MODE);
        r.note(gl.glRenderMode(GL_RENDER));
        gl.glFeedbackBuffer(-1, GL_2D, r.feedback.data());
        r.noteError(gl);
        gl.glFeedbackBuffer(10, 0x1234, r.feedback.data());
        r.noteError(gl);
        gl.glFeedbackBuffer(10, GL_3D, r.feedback.data());
        r.noteInt(gl, GL_FEEDBACK_BUFFER_SIZE);
        r.noteInt(gl, GL_FEEDBACK_BUFFER_TYPE);
        gl.glFeedbackBuffer(10, GL_2D, nullptr);  // forgets the size, keeps the type
        r.noteError(gl);
        r.noteInt(gl, GL_FEEDBACK_BUFFER_SIZE);
        r.noteInt(gl, GL_FEEDBACK_BUFFER_TYPE);
        gl.glFeedbackBuffer(0, GL_3D_COLOR, nullptr);
        r.noteError(gl);
        gl.glSelectBuffer(-1, r.select.data());
        r.noteError(gl);
        gl.glSelectBuffer(16, r.select.data());
        r.note(gl.glRenderMode(GL_SELECT));
        gl.glSelectBuffer(16, r.select.data());  // in select mode
        r.noteError(gl);
        gl.glPushName(3);
        gl.glRasterPos3f(0, 0, 0);
        r.note(gl.glRenderMode(0x1234));  // ends the selection all the same: the hit is written
        r.noteError(gl);
        r.noteInt(gl, GL_RENDER_MODE);
        r.noteInt(gl, GL_NAME_STACK_DEPTH);
        gl.glBegin(GL_POINTS);
        r.note(gl.glRenderMode(GL_RENDER));  // inside glBegin/glEnd
        gl.glEnd();
        r.noteError(gl);
        r.note(gl.glRenderMode(GL_RENDER));
        r.noteInt(gl, GL_SELECTION_BUFFER_SIZE);
        void* p = nullptr;
        gl.glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
        r.note(p == r.select.data());
        gl.glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &p);
        r.note(p == r.feedback.data());
        r.noteError(gl);
      },
      "render mode errors");
}

}  // namespace
}  // namespace fgl::diff
