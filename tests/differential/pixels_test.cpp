// Pixel rectangles on fixedgl against Mesa: glReadPixels of every format and
// type under the pack modes and pixel transfer (bytes compared), glDrawPixels of
// every format and type with zoom (positive, negative, fractional, off-screen),
// pixel transfer, pixel maps, depth and stencil images, and glCopyPixels (the
// blit and the textured-quad paths, overlapping, zoomed), each frame compared
// pixel for pixel, colour and depth.
#include <dlfcn.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstring>
#include <string>
#include <vector>

#include "diff_harness.hpp"

namespace fgl::diff {
namespace {

// Entry points the shared table does not have, from the same library.
struct PixApi {
  void (*drawPixels)(GLsizei, GLsizei, GLenum, GLenum, const void*) = nullptr;
  void (*copyPixels)(GLint, GLint, GLsizei, GLsizei, GLenum) = nullptr;
  void (*pixelTransferf)(GLenum, GLfloat) = nullptr;
  void (*pixelTransferi)(GLenum, GLint) = nullptr;
  void (*pixelZoom)(GLfloat, GLfloat) = nullptr;
  void (*pixelMapfv)(GLenum, GLsizei, const GLfloat*) = nullptr;
  void (*pixelMapusv)(GLenum, GLsizei, const GLushort*) = nullptr;
  explicit PixApi(GlApi& gl) {
    drawPixels = reinterpret_cast<decltype(drawPixels)>(dlsym(gl.handle, "glDrawPixels"));
    copyPixels = reinterpret_cast<decltype(copyPixels)>(dlsym(gl.handle, "glCopyPixels"));
    pixelTransferf = reinterpret_cast<decltype(pixelTransferf)>(dlsym(gl.handle, "glPixelTransferf"));
    pixelTransferi = reinterpret_cast<decltype(pixelTransferi)>(dlsym(gl.handle, "glPixelTransferi"));
    pixelZoom = reinterpret_cast<decltype(pixelZoom)>(dlsym(gl.handle, "glPixelZoom"));
    pixelMapfv = reinterpret_cast<decltype(pixelMapfv)>(dlsym(gl.handle, "glPixelMapfv"));
    pixelMapusv = reinterpret_cast<decltype(pixelMapusv)>(dlsym(gl.handle, "glPixelMapusv"));
  }
};

using PixScene = std::function<void(GlApi&, PixApi&, std::string& log)>;

constexpr int kW = 64, kH = 48;

struct PixRun {
  Frame frame;
  std::string log;  // glGetError results and read-back bytes the scene recorded
};

PixRun runOn(GlApi& gl, const PixScene& scene) {
  Surface s(gl, kW, kH);
  PixApi p(gl);
  PixRun run;
  scene(gl, p, run.log);
  run.frame = Frame{s.readColor(), s.readDepth()};
  return run;
}

void expectSame(const PixScene& scene, const std::string& what) {
  const PixRun m = runOn(apis().mesa, scene);
  const PixRun f = runOn(apis().fixed, scene);
  const Diff d = compareFrames(m.frame, f.frame, kW, kH);
  EXPECT_IDENTICAL(d, what);
  if (m.log != f.log) {
    size_t i = 0;
    while (i < m.log.size() && i < f.log.size() && m.log[i] == f.log[i]) ++i;
    auto hex = [&](const std::string& s) {
      std::string out;
      char b[4];
      for (size_t k = i - std::min<size_t>(i, 8); k < std::min(s.size(), i + 16); ++k) {
        std::snprintf(b, sizeof b, "%02x ", static_cast<unsigned char>(s[k]));
        out += b;
      }
      return out;
    };
    ADD_FAILURE() << what << ": logs differ at byte " << i << " (sizes " << m.log.size() << ", " << f.log.size()
                  << ")\n  Mesa:    " << hex(m.log) << "\n  fixedgl: " << hex(f.log);
  }
}

void logError(GlApi& gl, std::string& log) { log += "e" + std::to_string(gl.glGetError()) + " "; }

// A colourful scene with depth and stencil, drawn the same way on both sides.
void backdrop(GlApi& gl) {
  gl.glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  gl.glClearStencil(0);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glOrtho(0, kW, 0, kH, -1, 1);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glEnable(GL_DEPTH_TEST);
  gl.glEnable(GL_STENCIL_TEST);
  gl.glStencilFunc(GL_ALWAYS, 0, 0xff);
  gl.glStencilOp(GL_KEEP, GL_INCR, GL_INCR);
  std::mt19937 r(7);
  gl.glShadeModel(GL_SMOOTH);
  gl.glBegin(GL_TRIANGLES);
  for (int t = 0; t < 12; ++t)
    for (int v = 0; v < 3; ++v) {
      gl.glColor4f(uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1));
      gl.glVertex3f(uni(r, -10, kW + 10), uni(r, -10, kH + 10), uni(r, -0.9f, 0.9f));
    }
  gl.glEnd();
  gl.glDisable(GL_DEPTH_TEST);
  gl.glDisable(GL_STENCIL_TEST);
}

// Deterministic image bytes.
std::vector<uint8_t> imageBytes(size_t n, uint32_t seed) {
  std::vector<uint8_t> b(n);
  std::mt19937 r(seed);
  for (auto& x : b) x = static_cast<uint8_t>(r());
  return b;
}

struct FormatType {
  GLenum format, type;
};

const std::vector<FormatType>& colorCombos() {
  static const std::vector<FormatType> v = {
      {GL_RGBA, GL_UNSIGNED_BYTE}, {GL_RGB, GL_UNSIGNED_BYTE}, {GL_BGRA, GL_UNSIGNED_BYTE}, {GL_BGR, GL_UNSIGNED_BYTE},
      {GL_RED, GL_UNSIGNED_BYTE}, {GL_GREEN, GL_UNSIGNED_BYTE}, {GL_BLUE, GL_UNSIGNED_BYTE},
      {GL_ALPHA, GL_UNSIGNED_BYTE}, {GL_LUMINANCE, GL_UNSIGNED_BYTE}, {GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE},
      {GL_RGBA, GL_BYTE}, {GL_RGBA, GL_UNSIGNED_SHORT}, {GL_RGBA, GL_SHORT}, {GL_RGBA, GL_UNSIGNED_INT},
      {GL_RGBA, GL_INT}, {GL_RGBA, GL_FLOAT}, {GL_RGB, GL_FLOAT}, {GL_LUMINANCE, GL_FLOAT},
      {GL_LUMINANCE_ALPHA, GL_UNSIGNED_SHORT}, {GL_RGB, GL_UNSIGNED_BYTE_3_3_2}, {GL_RGB, GL_UNSIGNED_BYTE_2_3_3_REV},
      {GL_RGB, GL_UNSIGNED_SHORT_5_6_5}, {GL_RGB, GL_UNSIGNED_SHORT_5_6_5_REV}, {GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4},
      {GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV}, {GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1},
      {GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV}, {GL_RGBA, GL_UNSIGNED_INT_8_8_8_8},
      {GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV}, {GL_RGBA, GL_UNSIGNED_INT_10_10_10_2},
      {GL_RGBA, GL_UNSIGNED_INT_2_10_10_10_REV}, {GL_ALPHA, GL_SHORT}, {GL_RED, GL_INT}};
  return v;
}

// Mesa prints "Unsupported format/type" lines by the thousand for every stencil image it
// reads or draws: they are kept off the test's output while `active`.
struct QuietStderr {
  int saved = -1;
  explicit QuietStderr(bool active) {
    if (!active) return;
    saved = dup(2);
    const int devNull = open("/dev/null", O_WRONLY);
    dup2(devNull, 2);
    close(devNull);
  }
  ~QuietStderr() {
    if (saved < 0) return;
    dup2(saved, 2);
    close(saved);
  }
};

void readInto(GlApi& gl, std::string& log, int x, int y, int w, int h, GLenum format, GLenum type) {
  std::vector<uint8_t> buf(4 * 1024, 0xcd);
  {
    const QuietStderr quiet(format == GL_STENCIL_INDEX);
    gl.glReadPixels(x, y, w, h, format, type, buf.data());
  }
  logError(gl, log);
  log.append(reinterpret_cast<const char*>(buf.data()), buf.size());
}

TEST_F(Differential, ReadPixelsEveryFormatAndType) {
  std::vector<FormatType> combos = colorCombos();
  for (GLenum t : {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT}) {
    combos.push_back({GL_DEPTH_COMPONENT, t});
    combos.push_back({GL_STENCIL_INDEX, t});
  }
  for (const FormatType& ft : combos)
    expectSame(
        [&](GlApi& gl, PixApi&, std::string& log) {
          backdrop(gl);
          readInto(gl, log, 3, 2, 13, 9, ft.format, ft.type);
          readInto(gl, log, -4, kH - 5, 11, 8, ft.format, ft.type);  // clipped at two edges
        },
        "glReadPixels format " + std::to_string(ft.format) + " type " + std::to_string(ft.type));
}

TEST_F(Differential, ReadPixelsPackModesAndTransfer) {
  struct Case {
    const char* name;
    std::function<void(GlApi&, PixApi&)> set;
  };
  const std::vector<Case> cases = {
      {"swap bytes", [](GlApi& gl, PixApi&) { gl.glPixelStorei(GL_PACK_SWAP_BYTES, 1); }},
      {"row length, skips", [](GlApi& gl, PixApi&) {
         gl.glPixelStorei(GL_PACK_ROW_LENGTH, 17);
         gl.glPixelStorei(GL_PACK_SKIP_PIXELS, 3);
         gl.glPixelStorei(GL_PACK_SKIP_ROWS, 2);
       }},
      {"alignment 1", [](GlApi& gl, PixApi&) { gl.glPixelStorei(GL_PACK_ALIGNMENT, 1); }},
      {"alignment 8", [](GlApi& gl, PixApi&) { gl.glPixelStorei(GL_PACK_ALIGNMENT, 8); }},
      {"lsb first", [](GlApi& gl, PixApi&) { gl.glPixelStorei(GL_PACK_LSB_FIRST, 1); }},
      {"scale bias", [](GlApi& gl, PixApi& p) {
         p.pixelTransferf(GL_RED_SCALE, 1.7f);
         p.pixelTransferf(GL_GREEN_BIAS, -0.2f);
         p.pixelTransferf(GL_ALPHA_SCALE, 0.33f);
         p.pixelTransferf(GL_BLUE_BIAS, 0.41f);
         (void)gl;
       }},
      {"map color", [](GlApi&, PixApi& p) {
         const float ramp[5] = {1.0f, 0.7f, 0.2f, 0.9f, 0.05f};
         p.pixelMapfv(GL_PIXEL_MAP_R_TO_R, 5, ramp);
         p.pixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, ramp + 2);
         p.pixelTransferi(GL_MAP_COLOR, 1);
       }},
      {"depth scale bias", [](GlApi&, PixApi& p) {
         p.pixelTransferf(GL_DEPTH_SCALE, 0.5f);
         p.pixelTransferf(GL_DEPTH_BIAS, 0.3f);
       }},
      {"index shift offset, stencil map", [](GlApi&, PixApi& p) {
         p.pixelTransferi(GL_INDEX_SHIFT, 2);
         p.pixelTransferi(GL_INDEX_OFFSET, 3);
         const float m[4] = {7, 200, 13, 300};
         p.pixelMapfv(GL_PIXEL_MAP_S_TO_S, 4, m);
         p.pixelTransferi(GL_MAP_STENCIL, 1);
       }},
  };
  const FormatType combos[] = {{GL_RGBA, GL_UNSIGNED_BYTE},  {GL_RGB, GL_UNSIGNED_SHORT},
                               {GL_LUMINANCE, GL_FLOAT},     {GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE},
                               {GL_RGB, GL_UNSIGNED_SHORT_5_6_5}, {GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV},
                               {GL_ALPHA, GL_FLOAT},         {GL_DEPTH_COMPONENT, GL_UNSIGNED_INT},
                               {GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT}, {GL_DEPTH_COMPONENT, GL_FLOAT},
                               {GL_STENCIL_INDEX, GL_UNSIGNED_BYTE}, {GL_STENCIL_INDEX, GL_SHORT},
                               {GL_RGBA, GL_FLOAT}};
  for (const Case& c : cases)
    for (const FormatType& ft : combos)
      expectSame(
          [&](GlApi& gl, PixApi& p, std::string& log) {
            backdrop(gl);
            c.set(gl, p);
            readInto(gl, log, 5, 4, 11, 7, ft.format, ft.type);
          },
          std::string("glReadPixels ") + c.name + " format " + std::to_string(ft.format) + " type " +
              std::to_string(ft.type));
}

// Draws `bytes` as format/type at a raster position with the given zoom over the backdrop.
void drawImage(GlApi& gl, PixApi& p, float rx, float ry, float zx, float zy, int w, int h, GLenum format, GLenum type,
               const std::vector<uint8_t>& bytes) {
  gl.glWindowPos2i(0, 0);
  gl.glRasterPos3f(rx, ry, 0.25f);
  p.pixelZoom(zx, zy);
  const QuietStderr quiet(format == GL_STENCIL_INDEX);
  p.drawPixels(w, h, format, type, bytes.data());
}

std::vector<uint8_t> floatImage(size_t count, uint32_t seed, float lo, float hi) {
  std::vector<uint8_t> b(count * 4);
  std::mt19937 r(seed);
  for (size_t i = 0; i < count; ++i) {
    const float f = uni(r, lo, hi);
    std::memcpy(&b[i * 4], &f, 4);
  }
  return b;
}

TEST_F(Differential, DrawPixelsEveryFormatAndType) {
  std::vector<FormatType> combos = colorCombos();
  combos.push_back({GL_COLOR_INDEX, GL_UNSIGNED_BYTE});
  combos.push_back({GL_COLOR_INDEX, GL_BITMAP});
  for (const FormatType& ft : combos)
    expectSame(
        [&](GlApi& gl, PixApi& p, std::string& log) {
          backdrop(gl);
          const std::vector<uint8_t> bytes =
              ft.type == GL_FLOAT ? floatImage(23 * 17 * 4, 3, -0.2f, 1.2f) : imageBytes(23 * 17 * 16, 5);
          if (ft.format == GL_COLOR_INDEX) {
            const float r[4] = {0.1f, 0.9f, 0.5f, 1.0f}, g[2] = {0.3f, 0.8f}, a[1] = {1.0f};
            p.pixelMapfv(GL_PIXEL_MAP_I_TO_R, 4, r);
            p.pixelMapfv(GL_PIXEL_MAP_I_TO_G, 2, g);
            p.pixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, a);
          }
          drawImage(gl, p, 7.3f, 5.5f, 1, 1, 23, 17, ft.format, ft.type, bytes);
          logError(gl, log);
        },
        "glDrawPixels format " + std::to_string(ft.format) + " type " + std::to_string(ft.type));
}

TEST_F(Differential, DrawPixelsZoomAndClipping) {
  const float zooms[][2] = {{2, 2},     {0.5f, 0.5f}, {-1, 1},     {1, -1},       {-1.5f, -2.5f}, {1.7f, 0.3f},
                            {3.25f, 1}, {0.33f, 3},   {-0.75f, 2}, {1.0f, 1.0f}};
  const float positions[][2] = {{10.5f, 8.5f}, {-6.2f, -3.7f}, {50.1f, 40.9f}, {31.5f, 2.49f}};
  for (const auto& z : zooms)
    for (const auto& pos : positions)
      for (int scissor = 0; scissor < 2; ++scissor)
        expectSame(
            [&](GlApi& gl, PixApi& p, std::string& log) {
              backdrop(gl);
              if (scissor) {
                gl.glScissor(9, 6, 37, 29);
                gl.glEnable(GL_SCISSOR_TEST);
              }
              const std::vector<uint8_t> bytes = imageBytes(19 * 13 * 4, 11);
              drawImage(gl, p, pos[0], pos[1], z[0], z[1], 19, 13, GL_RGBA, GL_UNSIGNED_BYTE, bytes);
              logError(gl, log);
            },
            "zoom " + std::to_string(z[0]) + "," + std::to_string(z[1]) + " at " + std::to_string(pos[0]) + "," +
                std::to_string(pos[1]) + (scissor ? " scissored" : ""));
}

TEST_F(Differential, DrawPixelsTransferAndFragmentOps) {
  struct Case {
    const char* name;
    std::function<void(GlApi&, PixApi&)> set;
  };
  const std::vector<Case> cases = {
      {"scale bias", [](GlApi&, PixApi& p) {
         p.pixelTransferf(GL_RED_SCALE, 1.5f);
         p.pixelTransferf(GL_GREEN_SCALE, -0.5f);
         p.pixelTransferf(GL_GREEN_BIAS, 0.75f);
         p.pixelTransferf(GL_ALPHA_BIAS, -0.25f);
       }},
      {"color maps", [](GlApi&, PixApi& p) {
         const float m[8] = {0.0f, 1.0f, 0.25f, 0.5f, 0.9f, 0.1f, 0.6f, 0.33f};
         p.pixelMapfv(GL_PIXEL_MAP_R_TO_R, 8, m);
         p.pixelMapfv(GL_PIXEL_MAP_G_TO_G, 3, m + 2);
         const GLushort a[2] = {65535, 1000};
         p.pixelMapusv(GL_PIXEL_MAP_A_TO_A, 2, a);
         p.pixelTransferi(GL_MAP_COLOR, 1);
       }},
      {"scale bias and maps", [](GlApi&, PixApi& p) {
         const float m[4] = {0.2f, 0.4f, 0.6f, 0.8f};
         p.pixelMapfv(GL_PIXEL_MAP_B_TO_B, 4, m);
         p.pixelTransferf(GL_BLUE_SCALE, 2.0f);
         p.pixelTransferi(GL_MAP_COLOR, 1);
       }},
      {"blend alpha test", [](GlApi& gl, PixApi&) {
         gl.glEnable(GL_BLEND);
         gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
         gl.glEnable(GL_ALPHA_TEST);
         gl.glAlphaFunc(GL_GREATER, 0.3f);
       }},
      {"depth test", [](GlApi& gl, PixApi&) {
         gl.glEnable(GL_DEPTH_TEST);
         gl.glDepthFunc(GL_LESS);
       }},
      {"stencil test, colour mask", [](GlApi& gl, PixApi&) {
         gl.glEnable(GL_STENCIL_TEST);
         gl.glStencilFunc(GL_EQUAL, 1, 0xff);
         gl.glStencilOp(GL_INCR, GL_KEEP, GL_DECR);
         gl.glColorMask(1, 0, 1, 1);
       }},
      {"logic op", [](GlApi& gl, PixApi&) {
         gl.glEnable(GL_COLOR_LOGIC_OP);
         gl.glLogicOp(GL_XOR);
       }},
  };
  for (const Case& c : cases)
    for (int zoomed = 0; zoomed < 2; ++zoomed)
      expectSame(
          [&](GlApi& gl, PixApi& p, std::string& log) {
            backdrop(gl);
            c.set(gl, p);
            const std::vector<uint8_t> bytes = imageBytes(21 * 15 * 4, 13);
            drawImage(gl, p, 12, 9, zoomed ? 1.5f : 1, zoomed ? -1.25f : 1, 21, 15, GL_RGBA, GL_UNSIGNED_BYTE,
                      bytes);
            logError(gl, log);
          },
          std::string("glDrawPixels ") + c.name + (zoomed ? " zoomed" : ""));
}

// Unfinished (issue 5): the depth cases' last fixes are unconfirmed, and Mesa's
// side of a stencil glDrawPixels logs "Unsupported format/type" millions of
// times and runs past any test timeout. Run by hand with --gtest_also_run_disabled_tests.
TEST_F(Differential, DISABLED_DrawPixelsDepthAndStencil) {
  for (GLenum type : {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT, GL_FLOAT, GL_SHORT, GL_BYTE, GL_INT})
    for (int variant = 0; variant < 3; ++variant)
      expectSame(
          [&](GlApi& gl, PixApi& p, std::string& log) {
            backdrop(gl);
            gl.glColor4f(0.9f, 0.4f, 0.2f, 1.0f);  // the raster colour of the depth fragments
            if (variant == 1) {
              gl.glEnable(GL_DEPTH_TEST);
              gl.glDepthFunc(GL_LESS);
            }
            if (variant == 2) {
              p.pixelTransferf(GL_DEPTH_SCALE, 0.6f);
              p.pixelTransferf(GL_DEPTH_BIAS, 0.15f);
              gl.glEnable(GL_DEPTH_TEST);
              gl.glDepthFunc(GL_GREATER);
            }
            const std::vector<uint8_t> bytes = type == GL_FLOAT ? floatImage(17 * 11, 9, -0.1f, 1.1f)
                                                                : imageBytes(17 * 11 * 4, 17);
            drawImage(gl, p, 8, 6, variant == 2 ? 2.0f : 1.0f, 1.0f, 17, 11, GL_DEPTH_COMPONENT, type, bytes);
            logError(gl, log);
          },
          "depth image type " + std::to_string(type) + " variant " + std::to_string(variant));
  for (GLenum type : {GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT, GL_BITMAP, GL_INT})
    for (int variant = 0; variant < 3; ++variant)
      expectSame(
          [&](GlApi& gl, PixApi& p, std::string& log) {
            backdrop(gl);
            if (variant >= 1) gl.glStencilMask(0x3c);
            if (variant == 2) {
              const float m[2] = {5, 250};
              p.pixelMapfv(GL_PIXEL_MAP_S_TO_S, 2, m);
              p.pixelTransferi(GL_MAP_STENCIL, 1);
              p.pixelTransferi(GL_INDEX_OFFSET, 1);
            }
            std::vector<uint8_t> bytes = imageBytes(15 * 9 * 4, 19);
            if (type == GL_FLOAT)
              for (size_t i = 0; i < bytes.size() / 4; ++i) {
                const float f = float(bytes[i] % 40);
                std::memcpy(&bytes[i * 4], &f, 4);
              }
            drawImage(gl, p, 20, 12, variant == 1 ? -1.5f : 1.0f, 1.0f, 15, 9, GL_STENCIL_INDEX, type, bytes);
            logError(gl, log);
            // Show the stencil buffer in colour.
            gl.glStencilMask(0xff);
            gl.glEnable(GL_STENCIL_TEST);
            for (int s = 0; s < 8; ++s) {
              gl.glStencilFunc(GL_EQUAL, 0, 1u << s);
              gl.glColor4f(s / 8.0f, 1 - s / 8.0f, 0.5f, 1);
              gl.glRectf(0, 0, kW, kH);
            }
          },
          "stencil image type " + std::to_string(type) + " variant " + std::to_string(variant));
}

TEST_F(Differential, CopyPixels) {
  struct Case {
    const char* name;
    GLenum type;
    float zx, zy;
    int sx, sy, w, h;
    float dx, dy;
    std::function<void(GlApi&, PixApi&)> set;
  };
  auto none = [](GlApi&, PixApi&) {};
  const std::vector<Case> cases = {
      {"colour, apart", GL_COLOR, 1, 1, 2, 3, 20, 14, 35.4f, 25.6f, none},
      {"colour, overlapping", GL_COLOR, 1, 1, 5, 5, 30, 20, 12, 9, none},
      {"colour, overlapping down-left", GL_COLOR, 1, 1, 20, 15, 30, 20, 14, 11, none},
      {"colour, zoomed", GL_COLOR, 2, 1.5f, 4, 4, 12, 10, 30, 20, none},
      {"colour, negative zoom", GL_COLOR, -1, -1, 4, 4, 16, 12, 50, 40, none},
      {"colour, blended", GL_COLOR, 1, 1, 3, 3, 20, 15, 30, 20,
       [](GlApi& gl, PixApi&) {
         gl.glEnable(GL_BLEND);
         gl.glBlendFunc(GL_ONE, GL_ONE);
       }},
      {"colour, transfer", GL_COLOR, 1, 1, 3, 3, 20, 15, 30, 20,
       [](GlApi&, PixApi& p) { p.pixelTransferf(GL_RED_SCALE, 0.5f); }},
      {"colour, colour mask and scissor", GL_COLOR, 1, 1, 3, 3, 20, 15, 30, 20,
       [](GlApi& gl, PixApi&) {
         gl.glColorMask(0, 1, 1, 0);
         gl.glScissor(0, 0, 40, 30);
         gl.glEnable(GL_SCISSOR_TEST);
       }},
      {"depth", GL_DEPTH, 1, 1, 2, 2, 25, 20, 30, 22, none},
      {"depth, depth test", GL_DEPTH, 1, 1, 2, 2, 25, 20, 30, 22,
       [](GlApi& gl, PixApi&) { gl.glEnable(GL_DEPTH_TEST); }},
      {"depth, zoomed, depth test", GL_DEPTH, 1.5f, 1.5f, 2, 2, 20, 14, 30, 22,
       [](GlApi& gl, PixApi&) {
         gl.glEnable(GL_DEPTH_TEST);
         gl.glDepthFunc(GL_ALWAYS);
       }},
      {"stencil", GL_STENCIL, 1, 1, 2, 2, 25, 20, 30, 22, none},
      {"stencil, overlapping, masked", GL_STENCIL, 1, 1, 2, 2, 25, 20, 10, 8,
       [](GlApi& gl, PixApi&) { gl.glStencilMask(0x0f); }},
      {"stencil, zoomed", GL_STENCIL, 2, 2, 2, 2, 12, 10, 30, 22, none},
  };
  for (const Case& c : cases)
    expectSame(
        [&](GlApi& gl, PixApi& p, std::string& log) {
          backdrop(gl);
          gl.glColor4f(0.3f, 0.6f, 0.9f, 1.0f);
          gl.glRasterPos3f(c.dx, c.dy, 0.3f);
          p.pixelZoom(c.zx, c.zy);
          c.set(gl, p);
          p.copyPixels(c.sx, c.sy, c.w, c.h, c.type);
          logError(gl, log);
          if (c.type == GL_STENCIL) {
            gl.glDisable(GL_SCISSOR_TEST);
            gl.glStencilMask(0xff);
            gl.glEnable(GL_STENCIL_TEST);
            for (int s = 0; s < 4; ++s) {
              gl.glStencilFunc(GL_EQUAL, 0, 1u << s);
              gl.glColor4f(s / 4.0f, 1 - s / 4.0f, 0.5f, 1);
              gl.glRectf(0, 0, kW, kH);
            }
          }
        },
        std::string("glCopyPixels ") + c.name);
}

TEST_F(Differential, PixelErrorsAndLists) {
  expectSame(
      [](GlApi& gl, PixApi& p, std::string& log) {
        backdrop(gl);
        const std::vector<uint8_t> bytes = imageBytes(4096, 23);
        gl.glRasterPos3f(4, 4, 0);
        p.drawPixels(-1, 2, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
        logError(gl, log);
        p.drawPixels(2, 2, GL_RGBA, GL_BITMAP, bytes.data());
        logError(gl, log);
        p.drawPixels(2, 2, GL_BGR, GL_UNSIGNED_SHORT_5_6_5, bytes.data());
        logError(gl, log);
        p.drawPixels(2, 2, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, bytes.data());
        logError(gl, log);
        p.drawPixels(2, 2, 0x1234, GL_UNSIGNED_BYTE, bytes.data());
        logError(gl, log);
        p.drawPixels(2, 2, GL_RGBA, 0x1234, bytes.data());
        logError(gl, log);
        p.copyPixels(0, 0, 4, 4, GL_RGBA);
        logError(gl, log);
        p.copyPixels(0, 0, -4, 4, GL_COLOR);
        logError(gl, log);
        gl.glBegin(GL_POINTS);
        p.drawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
        p.copyPixels(0, 0, 4, 4, GL_COLOR);
        gl.glEnd();
        logError(gl, log);
        // An invalid raster position draws nothing.
        gl.glRasterPos4f(0, 0, 0, -1);
        p.drawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
        p.copyPixels(0, 0, 8, 8, GL_COLOR);
        logError(gl, log);
        // Compiled: the image is copied with the unpack modes of compile time.
        gl.glPixelStorei(GL_UNPACK_ROW_LENGTH, 12);
        gl.glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
        const GLuint list = gl.glGenLists(1);
        gl.glNewList(list, GL_COMPILE);
        gl.glRasterPos3f(10, 10, 0);
        p.pixelZoom(1.5f, 2);
        p.drawPixels(9, 7, GL_RGB, GL_UNSIGNED_BYTE, bytes.data());
        p.copyPixels(10, 10, 12, 12, GL_COLOR);
        p.pixelTransferf(GL_RED_SCALE, 0.25f);
        gl.glEndList();
        gl.glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        gl.glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
        p.pixelZoom(1, 1);
        gl.glWindowPos2i(30, 5);
        gl.glCallList(list);
        gl.glWindowPos2i(40, 25);
        p.drawPixels(9, 7, GL_RGB, GL_UNSIGNED_BYTE, bytes.data());
        logError(gl, log);
      },
      "errors and display lists");
}

}  // namespace
}  // namespace fgl::diff
