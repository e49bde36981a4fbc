// Line and point setup against the real reference: every scene is rendered by
// Mesa's OSMesa (llvmpipe) and by fixedgl's setup + a per-pixel evaluator that
// follows the reference's interpolation, and the images must agree bit for bit
// (coverage, float colour, 24-bit depth).
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "line_point_reference.hpp"
#include "raster/line_setup.hpp"
#include "raster/point_setup.hpp"

#if defined(__SANITIZE_ADDRESS__)
// OSMesa keeps its window-system framebuffers in a global list it never frees.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif

namespace line_point_test {
namespace {

using fgl::raster::LineSegment;
using fgl::raster::LineState;
using fgl::raster::LineStipple;
using fgl::raster::PointState;

struct Scene {
  GLenum mode = GL_LINES;
  std::vector<TestVertex> verts;
  float lineWidth = 1, pointSize = 1;
  bool flat = false, provokingFirst = false;
  bool stipple = false;
  int stippleFactor = 1;
  uint16_t stipplePattern = 0xffff;
  size_t verticesPerBegin = 0;  // > 0: a new glBegin/glEnd pair every this many vertices
};

// The scene's glBegin/glEnd blocks as [first, last) vertex ranges.
std::vector<std::pair<size_t, size_t>> blocks(const Scene& s) {
  const size_t n = s.verts.size();
  const size_t step = s.verticesPerBegin ? s.verticesPerBegin : std::max<size_t>(n, 1);
  std::vector<std::pair<size_t, size_t>> out;
  for (size_t first = 0; first < n; first += step) out.push_back({first, std::min(n, first + step)});
  return out;
}

Image renderReference(OsMesaCanvas& canvas, const Scene& s) {
  canvas.beginFrame();
  glLineWidth(s.lineWidth);
  glPointSize(s.pointSize);
  glShadeModel(s.flat ? GL_FLAT : GL_SMOOTH);
  canvas.setProvokingFirst(s.provokingFirst);
  if (s.stipple) {
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(s.stippleFactor, s.stipplePattern);
  } else {
    glDisable(GL_LINE_STIPPLE);
  }
  for (const auto& [first, last] : blocks(s)) {
    glBegin(s.mode);
    for (size_t i = first; i < last; ++i) {
      const TestVertex& v = s.verts[i];
      glColor4fv(v.color.data());
      glVertex4f(v.cx, v.cy, v.cz, v.cw);
    }
    glEnd();
  }
  return canvas.read();
}

// The model's primitive assembly: which vertex pairs form lines, and where the
// stipple counter restarts.
struct LineRef {
  size_t a, b;
  bool resetStipple;
};

std::vector<LineRef> assembleLines(GLenum mode, size_t n) {
  std::vector<LineRef> lines;
  if (mode == GL_LINES) {
    for (size_t i = 0; i + 1 < n; i += 2) lines.push_back({i, i + 1, true});
  } else if (n >= 2) {
    for (size_t i = 1; i < n; ++i) lines.push_back({i - 1, i, i == 1});
    if (mode == GL_LINE_LOOP) lines.push_back({n - 1, 0, false});
  }
  return lines;
}

Image renderModel(const Scene& s) {
  std::vector<SetupVertex> sv;
  for (const TestVertex& t : s.verts) sv.push_back(toSetupVertex(t));
  Image img;
  RasterPrim prim;
  if (s.mode == GL_POINTS) {
    PointState ps;
    ps.size = s.pointSize;
    ps.numVaryings = 4;
    for (const SetupVertex& v : sv) {
      if (fgl::raster::setupPoint(v, ps, prim)) paint(prim, img);
    }
    return img;
  }
  LineState ls;
  ls.width = s.lineWidth;
  ls.flatShade = s.flat;
  ls.provokingFirst = s.provokingFirst;
  ls.numVaryings = 4;
  LineStipple stipple;
  stipple.factor = s.stippleFactor;
  stipple.pattern = s.stipplePattern;
  const bool stippled = s.stipple && s.stipplePattern != 0xffff;
  std::vector<LineSegment> pieces;
  for (const auto& [first, last] : blocks(s)) {
    for (const LineRef& l : assembleLines(s.mode, last - first)) {
      const SetupVertex& a = sv[first + l.a];
      const SetupVertex& b = sv[first + l.b];
      if (!stippled) {
        if (fgl::raster::setupLine(a, b, ls, prim)) paint(prim, img);
        continue;
      }
      fgl::raster::stippleLine(a, b, ls, l.resetStipple, stipple, pieces);
      for (const LineSegment& seg : pieces) {
        if (fgl::raster::setupLine(seg.v0, seg.v1, ls, prim)) paint(prim, img);
      }
    }
  }
  return img;
}

// Shared float and RGBA8 canvases (context creation is slow).
OsMesaCanvas& floatCanvas() {
  static OsMesaCanvas canvas(GL_FLOAT);
  return canvas;
}
OsMesaCanvas& byteCanvas() {
  static OsMesaCanvas canvas(GL_UNSIGNED_BYTE);
  return canvas;
}

// Totals for one test, printed so the numbers show up in the test log.
struct Tally {
  explicit Tally(const char* testName) : name(testName) {}
  const char* name;
  int scenes = 0, primitives = 0, badScenes = 0;
  long coveredPixels = 0, coverage = 0, color = 0, depth = 0;
  std::string firstProblem;

  void add(const Scene& s, const Image& ref, const ImageDiff& d) {
    ++scenes;
    for (const auto& [first, last] : blocks(s)) {
      primitives += s.mode == GL_POINTS ? static_cast<int>(last - first)
                                        : static_cast<int>(assembleLines(s.mode, last - first).size());
    }
    for (const auto& p : ref.pixels) coveredPixels += p.covered;
    coverage += d.coverage;
    color += d.color;
    depth += d.depth;
    if (!d.clean()) {
      ++badScenes;
      if (firstProblem.empty()) firstProblem = d.firstProblem;
    }
  }
  void report() const {
    std::printf("[%s] scenes %d, primitives %d, reference pixels %ld: coverage diffs %ld, "
                "colour diffs %ld, depth diffs %ld, scenes with diffs %d\n",
                name, scenes, primitives, coveredPixels, coverage, color, depth, badScenes);
    EXPECT_EQ(badScenes, 0) << firstProblem;
  }
};

void check(Tally& t, const Scene& s) {
  const Image ref = renderReference(floatCanvas(), s);
  const Image model = renderModel(s);
  t.add(s, ref, compareImages(ref, model));
}

TestVertex colored(TestVertex v, Rng& rng) {
  for (auto& c : v.color) c = rng.uniform(0.05f, 0.95f);
  return v;
}

// Random gallium window position: continuous, or on a lattice: quarter pixels (tie
// cases of the diamond-exit rule and the fill rule) or 1/512 pixel (half of those
// are exact ties of the 1/256 snap).
float randomCoord(Rng& rng, float lo, float hi, bool lattice) {
  const float f = rng.uniform(lo, hi);
  if (!lattice) return f;
  const float step = (rng.next() & 1) ? 4.0f : 512.0f;
  return std::round(f * step) / step;
}

Scene randomLineScene(Rng& rng, bool lattice, bool perspective, float width) {
  Scene s;
  s.lineWidth = width;
  const float x0 = randomCoord(rng, 2, kWidth - 2, lattice);
  const float y0 = randomCoord(rng, 2, kHeight - 2, lattice);
  const float reach = rng.range(0, 3) == 0 ? 3.0f : (rng.range(0, 1) ? 20.0f : 120.0f);
  const float x1 = std::clamp(randomCoord(rng, x0 - reach, x0 + reach, lattice), 1.0f, kWidth - 1.0f);
  const float y1 = std::clamp(randomCoord(rng, y0 - reach, y0 + reach, lattice), 1.0f, kHeight - 1.0f);
  const float w0 = perspective ? rng.uniform(0.4f, 2.5f) : 1.0f;
  const float w1 = perspective ? rng.uniform(0.4f, 2.5f) : 1.0f;
  s.verts.push_back(colored(atWindow(x0, y0, rng.uniform(-0.9f, 0.9f), w0), rng));
  s.verts.push_back(colored(atWindow(x1, y1, rng.uniform(-0.9f, 0.9f), w1), rng));
  return s;
}

Scene lineScene(float x0, float y0, float x1, float y1, float width = 1) {
  Scene s;
  s.lineWidth = width;
  s.verts.push_back(atWindow(x0, y0, -0.5f));
  s.verts.back().color = {0.2f, 0.4f, 0.6f, 0.8f};
  s.verts.push_back(atWindow(x1, y1, 0.5f));
  s.verts.back().color = {0.9f, 0.7f, 0.3f, 0.1f};
  return s;
}

std::vector<int> coveredColumns(const Image& img, int row) {
  std::vector<int> cols;
  for (int px = 0; px < kWidth; ++px) {
    if (img.at(px, row).covered) cols.push_back(px);
  }
  return cols;
}

std::vector<int> range(int first, int last) {
  std::vector<int> r;
  for (int i = first; i <= last; ++i) r.push_back(i);
  return r;
}

// GL window y -> gallium y for the documented examples.
float gl(float y) { return static_cast<float>(kHeight) - y; }

TEST(LineSetup, DiamondExitDocumentedCases) {
  Tally t{"diamond exit cases"};
  // Pixel-centre endpoints: the start pixel is drawn, the end pixel is not.
  const int row = kHeight - 1 - 2;  // GL row 2
  Scene fwd = lineScene(0.5f, gl(2.5f), 10.5f, gl(2.5f));
  Scene rev = lineScene(10.5f, gl(2.5f), 0.5f, gl(2.5f));
  EXPECT_EQ(coveredColumns(renderModel(fwd), row), range(0, 9));
  EXPECT_EQ(coveredColumns(renderModel(rev), row), range(1, 10));
  check(t, fwd);
  check(t, rev);
  // Off-centre endpoints inside the diamond of neither end pixel: same both ways.
  Scene off = lineScene(0.3f, gl(2.2f), 10.3f, gl(2.2f));
  Scene offRev = lineScene(10.3f, gl(2.2f), 0.3f, gl(2.2f));
  EXPECT_EQ(coveredColumns(renderModel(off), row), range(0, 9));
  EXPECT_EQ(coveredColumns(renderModel(offRev), row), range(0, 9));
  check(t, off);
  check(t, offRev);
  // Diagonal through pixel centres.
  check(t, lineScene(0.5f, gl(0.5f), 10.5f, gl(10.5f)));
  check(t, lineScene(10.5f, gl(10.5f), 0.5f, gl(0.5f)));
  t.report();
}

TEST(LineSetup, Orientations) {
  Tally t{"orientations"};
  const float c = 20.5f;  // a pixel centre; the others are offsets from it
  const float ends[][2] = {
      {12, 0},   {-12, 0},  {0, 12},  {0, -12},          // horizontal, vertical
      {10, 10},  {-10, 10}, {10, -10}, {-10, -10},       // diagonals
      {3, 17},   {-3, 17},  {17, 3},   {17, -3},         // steep, shallow
      {0.5f, 9}, {9, 0.5f}, {1, 0},    {0, 1},           // near-axis, one pixel
      {0.5f, 0}, {0, 0.5f}, {0.25f, 0.25f}, {40, 1.5f},  // sub-pixel, long
  };
  const float starts[][2] = {{c, c}, {c - 0.5f, c - 0.5f}, {c + 0.3f, c - 0.2f},
                             {c - 0.5f, c}, {c, c + 0.5f}, {c + 0.49f, c - 0.49f}};
  for (const auto& s0 : starts) {
    for (const auto& e : ends) {
      const float x1 = s0[0] + e[0], y1 = s0[1] + e[1];
      check(t, lineScene(s0[0], s0[1], x1, y1));
      check(t, lineScene(x1, y1, s0[0], s0[1]));
    }
  }
  t.report();
}

// Short lines from every quarter-pixel start phase to every half-pixel end offset,
// 32 per frame (one per 16x16 cell, so they never touch).
TEST(LineSetup, LatticeSweep) {
  Tally t{"lattice sweep"};
  std::vector<std::array<float, 4>> lines;
  for (int phase = 0; phase < 16; ++phase) {
    for (int ex = -10; ex <= 10; ++ex) {
      for (int ey = -10; ey <= 10; ++ey) {
        if (ex == 0 && ey == 0) continue;
        lines.push_back({0.25f * static_cast<float>(phase % 4), 0.25f * static_cast<float>(phase / 4),
                         0.5f * static_cast<float>(ex), 0.5f * static_cast<float>(ey)});
      }
    }
  }
  constexpr int kCells = (kWidth / 16) * (kHeight / 16);
  for (size_t first = 0; first < lines.size(); first += kCells) {
    Scene s;
    for (size_t i = first; i < std::min(lines.size(), first + kCells); ++i) {
      const int cell = static_cast<int>(i - first);
      const float cx = static_cast<float>(cell % (kWidth / 16) * 16 + 8);
      const float cy = static_cast<float>(cell / (kWidth / 16) * 16 + 8);
      const auto& l = lines[i];
      s.verts.push_back(atWindow(cx + l[0], cy + l[1], -0.25f));
      s.verts.back().color = {0.1f, 0.2f, 0.3f, 0.4f};
      s.verts.push_back(atWindow(cx + l[0] + l[2], cy + l[1] + l[3], 0.75f));
      s.verts.back().color = {0.9f, 0.8f, 0.7f, 0.6f};
    }
    check(t, s);
  }
  t.report();
}

TEST(LineSetup, RandomWidthOneLines) {
  Tally t{"random width-1 lines"};
  Rng rng(0x11e5);
  for (int i = 0; i < 4000; ++i) check(t, randomLineScene(rng, i % 2 == 0, false, 1.0f));
  t.report();
}

TEST(LineSetup, RandomPerspectiveLines) {
  Tally t{"random perspective lines"};
  Rng rng(0x9e77);
  for (int i = 0; i < 1500; ++i) check(t, randomLineScene(rng, i % 3 == 0, true, 1.0f));
  t.report();
}

TEST(LineSetup, WideLines) {
  Tally t{"wide lines"};
  Rng rng(0x5eed);
  const float widths[] = {1, 2, 3, 4, 5, 0.5f, 1.49f, 1.5f, 2.5f, 3.7f};
  for (float w : widths) {
    for (int i = 0; i < 300; ++i) check(t, randomLineScene(rng, i % 2 == 0, i % 5 == 0, w));
  }
  const float hugeWidths[] = {7, 10, 16, 33.5f, 300};  // 300 is clamped to 255
  for (float w : hugeWidths) {
    for (int i = 0; i < 20; ++i) check(t, randomLineScene(rng, i % 2 == 0, i % 5 == 0, w));
  }
  t.report();
}

Scene randomPolyline(Rng& rng, GLenum mode, int count, bool lattice) {
  Scene s;
  s.mode = mode;
  for (int i = 0; i < count; ++i) {
    const float x = randomCoord(rng, 3, kWidth - 3, lattice);
    const float y = randomCoord(rng, 3, kHeight - 3, lattice);
    s.verts.push_back(colored(atWindow(x, y, rng.uniform(-0.9f, 0.9f)), rng));
  }
  return s;
}

TEST(LineSetup, StripsLoopsFlatAndProvoking) {
  Tally t{"strips, loops, flat shading, provoking vertex"};
  Rng rng(0xf1a7);
  const GLenum modes[] = {GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP};
  for (int i = 0; i < 600; ++i) {
    Scene s = randomPolyline(rng, modes[i % 3], rng.range(2, 7), i % 2 == 0);
    s.flat = (i / 3) % 2 == 1;
    s.provokingFirst = (i / 6) % 2 == 1;
    s.lineWidth = static_cast<float>(rng.range(1, 3));
    check(t, s);
  }
  t.report();
}

TEST(LineStipple, PatternsFactorsStripsAndLoops) {
  Tally t{"stippled lines"};
  Rng rng(0x571b);
  const GLenum modes[] = {GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP};
  for (int i = 0; i < 900; ++i) {
    Scene s = randomPolyline(rng, modes[i % 3], rng.range(2, 6), i % 2 == 0);
    s.stipple = true;
    s.stippleFactor = rng.range(1, 3);
    s.stipplePattern = static_cast<uint16_t>(rng.next());
    if (i % 50 == 0) s.stipplePattern = 0xffff;  // disabled by the all-ones pattern
    if (i % 7 == 0) s.stipplePattern = 0x0f0f;
    s.flat = i % 4 == 1;
    s.lineWidth = i % 5 == 0 ? 3.0f : 1.0f;
    if (i % 11 == 0) s.verticesPerBegin = 3;  // several glBegin/glEnd pairs per frame
    if (i % 9 == 0) {  // perspective
      for (auto& v : s.verts) {
        const float w = rng.uniform(0.5f, 2.0f);
        v.cx *= w, v.cy *= w, v.cz *= w, v.cw = w;
      }
    }
    check(t, s);
  }
  t.report();
}

TEST(PointSetup, SizesAndSubpixelPositions) {
  Tally t{"points"};
  Rng rng(0x9017);
  const float sizes[] = {1, 2, 3, 4, 5, 6, 0.3f, 1.5f, 1.51f, 2.49f, 2.5f, 3.7f, 4.5f, 9, 16, 300};
  for (float size : sizes) {
    for (int i = 0; i < 60; ++i) {
      Scene s;
      s.mode = GL_POINTS;
      s.pointSize = size;
      for (int k = 0; k < 6; ++k) {
        float x = rng.uniform(4, kWidth - 4), y = rng.uniform(4, kHeight - 4);
        if (k == 1) x = std::round(x * 2) / 2, y = std::round(y * 2) / 2;   // centres/edges
        if (k == 2) x = std::round(x * 256) / 256, y = std::round(y * 256) / 256;
        if (k == 3) x = std::floor(x) + 0.998f, y = std::floor(y) + 0.998f;
        if (k == 5) x = std::round(x * 512) / 512, y = std::round(y * 512) / 512;  // snap ties
        if (k == 0 && i % 4 == 0) x = rng.uniform(0.01f, 3), y = rng.uniform(kHeight - 3, kHeight - 0.01f);
        const float w = k == 4 ? rng.uniform(0.5f, 2.0f) : 1.0f;
        s.verts.push_back(colored(atWindow(x, y, rng.uniform(-0.9f, 0.9f), w), rng));
      }
      check(t, s);
    }
  }
  t.report();
}

TEST(LineSetup, Rgba8Buffer) {
  Tally t{"RGBA8 buffer lines and points"};
  Rng rng(0xb8);
  for (int i = 0; i < 500; ++i) {
    Scene s = i % 4 == 3 ? randomPolyline(rng, GL_POINTS, 5, false)
                         : randomLineScene(rng, i % 2 == 0, i % 3 == 0, static_cast<float>(1 + i % 3));
    s.pointSize = static_cast<float>(1 + i % 4);
    const Image ref = renderReference(byteCanvas(), s);
    const Image model = toUnorm8(renderModel(s));
    t.add(s, ref, compareImages(ref, model));
  }
  t.report();
}

}  // namespace
}  // namespace line_point_test
