// The accumulation buffer and glDrawBuffer / glReadBuffer on fixedgl against
// Mesa: every glAccum operation with values inside and outside [-1, 1] (the
// buffer wraps instead of saturating), odd MULT/ADD factors, GL_RETURN under
// the colour mask and the scissor, scissored accumulation clears, display
// lists, GL_NONE draw and read buffers, and the errors (no accumulation
// buffer, bad operations and buffer names, calls inside glBegin/glEnd).
// The accumulation buffer is not readable, so scenes show it through
// GL_RETURN with several factors into several scissored parts of the window.
#include <dlfcn.h>

#include <string>
#include <vector>

#include "diff_harness.hpp"

namespace fgl::diff {
namespace {

// Entry points the shared table does not have, from the same library.
struct AccumApi {
  void (*accum)(GLenum, GLfloat) = nullptr;
  void (*clearAccum)(GLfloat, GLfloat, GLfloat, GLfloat) = nullptr;
  void (*drawBuffer)(GLenum) = nullptr;
  void (*readBuffer)(GLenum) = nullptr;
  explicit AccumApi(GlApi& gl) {
    accum = reinterpret_cast<decltype(accum)>(dlsym(gl.handle, "glAccum"));
    clearAccum = reinterpret_cast<decltype(clearAccum)>(dlsym(gl.handle, "glClearAccum"));
    drawBuffer = reinterpret_cast<decltype(drawBuffer)>(dlsym(gl.handle, "glDrawBuffer"));
    readBuffer = reinterpret_cast<decltype(readBuffer)>(dlsym(gl.handle, "glReadBuffer"));
  }
};

// One side's run: the colour buffer, the depth buffer and every glGetError
// result the scene asked for.
struct AccumRun {
  Frame frame;
  std::string errors;
};

using AccumScene = std::function<void(GlApi&, AccumApi&, std::string& errors)>;

constexpr int kW = 48, kH = 40;

AccumRun runOn(GlApi& gl, int accumBits, const AccumScene& scene) {
  std::basic_string<unsigned char> color(size_t(kW) * kH * 4, 0);
  OSMesaContext ctx = gl.OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, accumBits, nullptr);
  AccumRun run;
  if (!ctx || !gl.OSMesaMakeCurrent(ctx, color.data(), GL_UNSIGNED_BYTE, kW, kH)) {
    run.errors = "no context";
    return run;
  }
  AccumApi a(gl);
  gl.glClear(GL_DEPTH_BUFFER_BIT);  // the depth buffer's first contents are undefined
  scene(gl, a, run.errors);
  gl.glFinish();
  run.frame.color = color;
  run.frame.depth.assign(size_t(kW) * kH, 0);
  gl.glReadPixels(0, 0, kW, kH, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, run.frame.depth.data());
  gl.OSMesaDestroyContext(ctx);
  return run;
}

void note(GlApi& gl, std::string& errors) { errors += std::to_string(gl.glGetError()) + " "; }

struct Compared {
  Diff diff;
  std::string mesaErrors, fixedErrors;
};

Compared compareAccum(const AccumScene& scene, int accumBits = 16) {
  const AccumRun m = runOn(apis().mesa, accumBits, scene);
  const AccumRun f = runOn(apis().fixed, accumBits, scene);
  return {compareFrames(m.frame, f.frame, kW, kH), m.errors, f.errors};
}

#define EXPECT_SAME_RUN(c, what)                  \
  EXPECT_IDENTICAL((c).diff, what);               \
  EXPECT_EQ((c).mesaErrors, (c).fixedErrors) << what

// Random smooth-shaded triangles under an ortho projection, colours in [0, 1].
void drawTriangles(GlApi& gl, std::mt19937& r, int count) {
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glOrtho(0, kW, 0, kH, -1, 1);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glBegin(GL_TRIANGLES);
  for (int i = 0; i < count * 3; ++i) {
    gl.glColor4f(uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1));
    gl.glVertex3f(uni(r, -8, kW + 8), uni(r, -8, kH + 8), uni(r, -1, 1));
  }
  gl.glEnd();
}

// Factors with no short binary expansion, negative ones, ones past 1 (wrap-around).
float oddValue(std::mt19937& r) {
  static const float kValues[] = {0.1f, 1.0f / 3.0f, -0.7f, 1.5f, 2.0f, -2.5f, 0.999f, 7.3f, 1e-5f, 0.125f,
                                  -1.0f, 1.0f, 0.0f, 0.5f, 3.14159f, -0.01f, 255.0f / 256.0f, 1.0f / 255.0f};
  return pick(r, 3) == 0 ? uni(r, -3, 3) : kValues[pick(r, int(sizeof kValues / sizeof kValues[0]))];
}

// Shows the accumulation buffer: GL_RETURN with four factors into the four quadrants.
void revealAccum(GlApi& gl, AccumApi& a, float base) {
  gl.glEnable(GL_SCISSOR_TEST);
  const float factors[4] = {base, -base, base * 0.37f, 1.0f};
  for (int q = 0; q < 4; ++q) {
    gl.glScissor((q & 1) * kW / 2, (q >> 1) * kH / 2, kW / 2, kH / 2);
    a.accum(GL_RETURN, factors[q]);
  }
  gl.glDisable(GL_SCISSOR_TEST);
}

TEST_F(Differential, AccumEveryOperationRandom) {
  static const GLenum kOps[] = {GL_ACCUM, GL_LOAD, GL_MULT, GL_ADD, GL_RETURN};
  for (int variant = 0; variant < 60; ++variant) {
    const Compared c = compareAccum([&](GlApi& gl, AccumApi& a, std::string& errors) {
      std::mt19937 r(unsigned(variant) * 7919u + 3u);
      gl.glClearColor(uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1));
      a.clearAccum(uni(r, -1.2f, 1.2f), uni(r, -1, 1), uni(r, -1, 1), uni(r, -1, 1));
      gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
      drawTriangles(gl, r, 6);
      a.accum(GL_LOAD, oddValue(r));
      for (int step = 0; step < 6; ++step) {
        if (pick(r, 3) == 0) drawTriangles(gl, r, 3);
        if (pick(r, 3) == 0) {
          gl.glEnable(GL_SCISSOR_TEST);
          gl.glScissor(pick(r, kW) - 4, pick(r, kH) - 4, pick(r, kW), pick(r, kH));
        }
        if (pick(r, 4) == 0) gl.glColorMask(GLboolean(pick(r, 2)), GLboolean(pick(r, 2)), GLboolean(pick(r, 2)),
                                            GLboolean(pick(r, 2)));
        a.accum(kOps[pick(r, 5)], oddValue(r));
        note(gl, errors);
        gl.glDisable(GL_SCISSOR_TEST);
        gl.glColorMask(1, 1, 1, 1);
      }
      revealAccum(gl, a, oddValue(r));
      note(gl, errors);
    });
    EXPECT_SAME_RUN(c, "variant " << variant);
  }
}

// Factors that push values past ±1 (16-bit wrap-around), past the 32-bit
// integer range (the conversion's out-of-range result), and NaN.
TEST_F(Differential, AccumOverflowAndExtremeFactors) {
  const float kNaN = std::numeric_limits<float>::quiet_NaN();
  const float kFactors[] = {0.6f, 1.0f, 2.0f, 3.0f, -4.0f, 1e3f, 1e6f, 1e9f, -1e9f, 1e30f, kNaN, 65536.0f};
  for (float factor : kFactors)
    for (GLenum op : {GL_ADD, GL_MULT, GL_ACCUM, GL_LOAD}) {
      const Compared c = compareAccum([&](GlApi& gl, AccumApi& a, std::string& errors) {
        std::mt19937 r(17u);
        a.clearAccum(0.3f, -0.45f, 0.7f, -0.9f);
        gl.glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
        drawTriangles(gl, r, 5);
        a.accum(GL_ACCUM, 0.8f);
        a.accum(op, factor);
        a.accum(op, factor);
        note(gl, errors);
        revealAccum(gl, a, 1.0f);
        note(gl, errors);
      });
      EXPECT_SAME_RUN(c, "op 0x" << std::hex << op << " factor " << factor);
    }
}

TEST_F(Differential, AccumClearValuesAndScissoredClear) {
  const float kNaN = std::numeric_limits<float>::quiet_NaN();
  const float kValues[][4] = {{0, 0, 0, 0},        {1, 1, 1, 1},         {-1, -1, -1, -1},  {0.5f, -0.5f, 0.25f, 0.75f},
                              {2, -3, 1.0001f, -1.0001f}, {1e-6f, -1e-6f, 0.9999f, 1.0f / 3.0f},
                              {kNaN, 0.2f, 0.4f, 0.6f}};
  int variant = 0;
  for (const auto& v : kValues) {
    const Compared c = compareAccum([&](GlApi& gl, AccumApi& a, std::string& errors) {
      a.clearAccum(0.9f, 0.8f, 0.7f, 0.6f);
      gl.glClear(GL_ACCUM_BUFFER_BIT);
      a.clearAccum(v[0], v[1], v[2], v[3]);
      gl.glEnable(GL_SCISSOR_TEST);
      gl.glScissor(5, 7, 30, 20);
      gl.glColorMask(0, 0, 0, 0);  // does not mask the accumulation clear
      gl.glClear(GL_ACCUM_BUFFER_BIT);
      gl.glColorMask(1, 1, 1, 1);
      gl.glDisable(GL_SCISSOR_TEST);
      note(gl, errors);
      revealAccum(gl, a, -1.0f);
      revealAccum(gl, a, 1.0f);
      note(gl, errors);
    });
    EXPECT_SAME_RUN(c, "clear value " << variant);
    ++variant;
  }
}

TEST_F(Differential, AccumReturnWithColorMaskAndScissor) {
  for (int mask = 0; mask < 16; ++mask) {
    const Compared c = compareAccum([&](GlApi& gl, AccumApi& a, std::string& errors) {
      std::mt19937 r(unsigned(mask) + 100u);
      gl.glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
      drawTriangles(gl, r, 8);
      a.accum(GL_LOAD, 0.9f);
      gl.glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
      gl.glClear(GL_COLOR_BUFFER_BIT);
      drawTriangles(gl, r, 4);
      gl.glColorMask(mask & 1, (mask >> 1) & 1, (mask >> 2) & 1, (mask >> 3) & 1);
      gl.glEnable(GL_SCISSOR_TEST);
      gl.glScissor(3 + mask, 2, 30, 31 - mask);
      a.accum(GL_RETURN, 1.1f);
      note(gl, errors);
    });
    EXPECT_SAME_RUN(c, "colour mask " << mask);
  }
}

// The colour buffer is neither read (GL_READ_BUFFER GL_NONE) nor written
// (GL_DRAW_BUFFER GL_NONE: also no clears and no drawing, while depth is written).
TEST_F(Differential, AccumWithNoneDrawAndReadBuffers) {
  for (int variant = 0; variant < 6; ++variant) {
    const Compared c = compareAccum([&](GlApi& gl, AccumApi& a, std::string& errors) {
      std::mt19937 r(unsigned(variant) + 500u);
      gl.glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
      gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
      drawTriangles(gl, r, 4);
      a.accum(GL_LOAD, 0.5f);
      if (variant & 1) a.readBuffer(GL_NONE);
      if (variant & 2) a.drawBuffer(GL_NONE);
      if (variant & 4) a.drawBuffer(GL_BACK);  // the front buffer of a single-buffered drawable
      note(gl, errors);
      gl.glEnable(GL_DEPTH_TEST);
      drawTriangles(gl, r, 4);
      a.accum(GL_ACCUM, 0.5f);
      gl.glClearColor(0.9f, 0.1f, 0.1f, 1);
      gl.glEnable(GL_SCISSOR_TEST);
      gl.glScissor(0, 0, kW / 2, kH);
      gl.glClear(GL_COLOR_BUFFER_BIT);
      gl.glDisable(GL_SCISSOR_TEST);
      a.accum(GL_RETURN, 1.0f);
      note(gl, errors);
    });
    EXPECT_SAME_RUN(c, "variant " << variant);
  }
}

TEST_F(Differential, AccumCompiledIntoDisplayLists) {
  for (GLenum mode : {GL_COMPILE, GL_COMPILE_AND_EXECUTE}) {
    const Compared c = compareAccum([&](GlApi& gl, AccumApi& a, std::string& errors) {
      std::mt19937 r(99u);
      gl.glNewList(1, mode);
      a.clearAccum(0.25f, 0.5f, -0.5f, 1);
      gl.glClear(GL_ACCUM_BUFFER_BIT);
      a.accum(GL_ACCUM, 0.75f);
      a.accum(GL_MULT, 0.9f);
      a.accum(GL_ADD, -0.1f);
      a.accum(GL_RETURN, 1.25f);
      gl.glEndList();
      note(gl, errors);
      gl.glClear(GL_COLOR_BUFFER_BIT);
      drawTriangles(gl, r, 6);
      gl.glCallList(1);
      note(gl, errors);
      // A bad operation compiled into a list is the error of the glCallList.
      gl.glNewList(2, GL_COMPILE);
      a.accum(GL_FRONT, 1);
      gl.glEndList();
      note(gl, errors);
      gl.glCallList(2);
      note(gl, errors);
    });
    EXPECT_SAME_RUN(c, "list mode 0x" << std::hex << mode);
  }
}

TEST_F(Differential, AccumErrors) {
  for (int accumBits : {0, 16, 1, 32}) {
    const Compared c = compareAccum(
        [&](GlApi& gl, AccumApi& a, std::string& errors) {
          std::mt19937 r(5u);
          gl.glClearColor(0.5f, 0.5f, 0.5f, 1);
          gl.glClear(GL_COLOR_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);  // no error even without the buffer
          note(gl, errors);
          drawTriangles(gl, r, 3);
          for (GLenum op : {GLenum(GL_ACCUM), GLenum(GL_LOAD), GLenum(GL_RETURN), GLenum(GL_MULT), GLenum(GL_ADD),
                            GLenum(GL_FRONT), GLenum(0), GLenum(GL_ACCUM - 1), GLenum(GL_ADD + 1)}) {
            a.accum(op, 0.5f);
            note(gl, errors);
          }
          gl.glBegin(GL_TRIANGLES);
          a.accum(GL_LOAD, 1);
          a.clearAccum(1, 1, 1, 1);
          a.drawBuffer(GL_FRONT);
          a.readBuffer(GL_FRONT);
          gl.glEnd();
          note(gl, errors);
          a.clearAccum(2, 0.5f, -7, 0);
          GLfloat v[4] = {9, 9, 9, 9};
          gl.glGetFloatv(GL_ACCUM_CLEAR_VALUE, v);
          GLint bits[4] = {-1, -1, -1, -1};
          gl.glGetIntegerv(GL_ACCUM_RED_BITS, &bits[0]);
          gl.glGetIntegerv(GL_ACCUM_GREEN_BITS, &bits[1]);
          gl.glGetIntegerv(GL_ACCUM_BLUE_BITS, &bits[2]);
          gl.glGetIntegerv(GL_ACCUM_ALPHA_BITS, &bits[3]);
          for (int i = 0; i < 4; ++i) errors += std::to_string(v[i]) + "/" + std::to_string(bits[i]) + " ";
          note(gl, errors);
        },
        accumBits);
    EXPECT_SAME_RUN(c, "accumBits " << accumBits);
  }
}

// Every glDrawBuffer / glReadBuffer name, valid or not, on the single-buffered drawable.
TEST_F(Differential, DrawAndReadBufferNames) {
  std::vector<GLenum> names = {GL_NONE,      GL_FRONT_LEFT, GL_FRONT_RIGHT, GL_BACK_LEFT, GL_BACK_RIGHT, GL_FRONT,
                               GL_BACK,      GL_LEFT,       GL_RIGHT,       GL_FRONT_AND_BACK, GL_AUX0, GL_AUX3,
                               GL_AUX3 + 1,  0x8CE0,        0x8CE7,         0x8CE8,       0x8CFF,        0x8D00,
                               GL_TRIANGLES, 0x1234,        GL_COLOR_BUFFER_BIT};
  for (GLenum name : names) {
    const Compared c = compareAccum([&](GlApi& gl, AccumApi& a, std::string& errors) {
      std::mt19937 r(name);
      a.drawBuffer(name);
      note(gl, errors);
      a.readBuffer(name);
      note(gl, errors);
      GLint draw = -1, read = -1;
      gl.glGetIntegerv(GL_DRAW_BUFFER, &draw);
      gl.glGetIntegerv(GL_READ_BUFFER, &read);
      errors += std::to_string(draw) + "/" + std::to_string(read) + " ";
      gl.glClearColor(0.3f, 0.6f, 0.9f, 1);
      gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      gl.glEnable(GL_DEPTH_TEST);
      drawTriangles(gl, r, 4);
      unsigned char pixel[4] = {0, 0, 0, 0};
      gl.glReadPixels(kW / 2, kH / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
      note(gl, errors);
      for (unsigned char p : pixel) errors += std::to_string(p) + " ";
    });
    EXPECT_SAME_RUN(c, "buffer name 0x" << std::hex << name);
  }
}

}  // namespace
}  // namespace fgl::diff
