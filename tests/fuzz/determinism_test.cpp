// Determinism: the same GL calls give byte-identical colour, depth and stencil
// buffers — rendered twice in one context (also after other scenes have run in
// it), in fresh contexts, in concurrent contexts on several threads, in a fresh
// process, into caller buffers holding different garbage, with the generic
// kernels (ContextOptions and FIXEDGL_KERNELS=generic) and, where the modes
// are specified to agree, in the default, spec and exact modes.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "determinism_scenes.hpp"
#include "fixedgl/context.hpp"

namespace {

using fgldet::Scene;

constexpr int kWidth = 64, kHeight = 64;

struct Image {
  std::vector<uint8_t> color;     // RGBA8, GL row order
  std::vector<uint32_t> depthStencil;
  bool operator==(const Image&) const = default;
};

// Where two images first differ (for the failure message).
std::string firstDifference(const Image& a, const Image& b) {
  for (size_t i = 0; i < a.color.size() && i < b.color.size(); ++i)
    if (a.color[i] != b.color[i])
      return "colour byte " + std::to_string(i) + " (pixel " + std::to_string(i / 4 % kWidth) + "," +
             std::to_string(i / 4 / kWidth) + "): " + std::to_string(a.color[i]) + " vs " + std::to_string(b.color[i]);
  for (size_t i = 0; i < a.depthStencil.size() && i < b.depthStencil.size(); ++i)
    if (a.depthStencil[i] != b.depthStencil[i])
      return "depth/stencil of pixel " + std::to_string(i) + ": " + std::to_string(a.depthStencil[i]) + " vs " +
             std::to_string(b.depthStencil[i]);
  return a.color.size() != b.color.size() ? "sizes differ" : "identical";
}

Image capture(const fgl::Context& ctx, bool yUp = true) {
  Image img;
  const uint8_t* c = ctx.colorBuffer();
  img.color.resize(size_t(kWidth) * kHeight * 4);
  for (int row = 0; row < kHeight; ++row) {  // always stored here in GL row order
    const int src = yUp ? row : kHeight - 1 - row;
    std::memcpy(img.color.data() + size_t(row) * kWidth * 4, c + size_t(src) * kWidth * 4, size_t(kWidth) * 4);
  }
  const uint32_t* d = ctx.depthStencilBuffer();
  img.depthStencil.assign(d, d + size_t(kWidth) * kHeight);
  return img;
}

fgl::ContextOptions options(fgl::Mode mode = fgl::Mode::Reference, std::optional<bool> specialised = true) {
  fgl::ContextOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.mode = mode;
  o.specialisedKernels = specialised;
  return o;
}

Image render(const Scene& scene, const fgl::ContextOptions& o) {
  fgl::Context ctx(o);
  ctx.makeCurrent();
  scene.draw();
  Image img = capture(ctx, o.yUp);
  fgl::Context::releaseCurrent();
  return img;
}

class Determinism : public ::testing::TestWithParam<Scene> {};

}  // namespace

namespace fgldet {
void PrintTo(const Scene& scene, std::ostream* os) { *os << scene.name; }
}  // namespace fgldet

namespace {

TEST_P(Determinism, SameContextTwiceAndAfterOtherScenes) {
  const Scene& scene = GetParam();
  fgl::Context ctx(options());
  ctx.makeCurrent();
  scene.draw();
  const Image first = capture(ctx);
  scene.draw();
  const Image second = capture(ctx);
  EXPECT_EQ(first, second) << firstDifference(first, second);
  // Every other scene leaves its state, buffers and scratch memory behind first.
  for (const Scene& other : fgldet::scenes()) other.draw();
  scene.draw();
  const Image third = capture(ctx);
  EXPECT_EQ(first, third) << firstDifference(first, third);
  fgl::Context::releaseCurrent();
  // Something is drawn at all (the comparisons are not between empty images).
  const Image cleared = [] {
    fgl::Context c(options());
    c.makeCurrent();
    fgldet::resetState();
    glFinish();
    Image img = capture(c);
    fgl::Context::releaseCurrent();
    return img;
  }();
  EXPECT_NE(first.color, cleared.color) << scene.name << " draws nothing";
}

TEST_P(Determinism, FreshContexts) {
  const Scene& scene = GetParam();
  const Image a = render(scene, options());
  const Image b = render(scene, options());
  EXPECT_EQ(a, b) << firstDifference(a, b);
  // A second context alive and used in between (current-context switching).
  fgl::Context other(options());
  other.makeCurrent();
  fgldet::scenes().front().draw();
  const Image c = render(scene, options());
  EXPECT_EQ(a, c) << firstDifference(a, c);
}

TEST_P(Determinism, GenericKernelsMatchSpecialised) {
  const Scene& scene = GetParam();
  const Image specialised = render(scene, options(fgl::Mode::Reference, true));
  const Image generic = render(scene, options(fgl::Mode::Reference, false));
  EXPECT_EQ(specialised, generic) << firstDifference(specialised, generic);
  // The environment switch, as a user sets it.
  ASSERT_EQ(setenv("FIXEDGL_KERNELS", "generic", 1), 0);
  const Image fromEnv = render(scene, options(fgl::Mode::Reference, std::nullopt));
  unsetenv("FIXEDGL_KERNELS");
  EXPECT_EQ(specialised, fromEnv) << firstDifference(specialised, fromEnv);
  for (fgl::Mode mode : {fgl::Mode::Spec, fgl::Mode::Exact}) {
    const Image s = render(scene, options(mode, true)), g = render(scene, options(mode, false));
    EXPECT_EQ(s, g) << fgl::modeName(mode) << ": " << firstDifference(s, g);
  }
}

TEST_P(Determinism, ModesAgreeWhereSpecified) {
  const Scene& scene = GetParam();
  const Image reference = render(scene, options(fgl::Mode::Reference));
  if (scene.specMatchesDefault || scene.modeIndependent) {
    const Image spec = render(scene, options(fgl::Mode::Spec));
    EXPECT_EQ(reference, spec) << "spec: " << firstDifference(reference, spec);
  }
  if (scene.modeIndependent) {
    const Image exact = render(scene, options(fgl::Mode::Exact));
    EXPECT_EQ(reference, exact) << "exact: " << firstDifference(reference, exact);
  }
  // Each mode is deterministic by itself.
  for (fgl::Mode mode : {fgl::Mode::Spec, fgl::Mode::Exact}) {
    const Image a = render(scene, options(mode)), b = render(scene, options(mode));
    EXPECT_EQ(a, b) << fgl::modeName(mode) << ": " << firstDifference(a, b);
  }
}

// The mode comparisons are not vacuous: the mode option does change the output
// of some scene (exact mode clips and lights in double precision).
TEST(DeterminismModes, ModeOptionTakesEffect) {
  int differing = 0;
  for (const Scene& scene : fgldet::scenes())
    if (render(scene, options(fgl::Mode::Reference)).color != render(scene, options(fgl::Mode::Exact)).color) ++differing;
  EXPECT_GT(differing, 0) << "every scene drew the same bytes in exact mode as in the default mode";
}

TEST_P(Determinism, ConcurrentContextsOnThreads) {
  const Scene& scene = GetParam();
  const Image serial = render(scene, options());
  constexpr int kThreads = 4;
  std::vector<Image> images(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      // Half the threads draw another scene first in the same context.
      fgl::Context ctx(options(fgl::Mode::Reference, (t & 1) == 0));
      ctx.makeCurrent();
      if (t >= 2) fgldet::scenes()[static_cast<size_t>(t) % fgldet::scenes().size()].draw();
      scene.draw();
      images[static_cast<size_t>(t)] = capture(ctx);
      fgl::Context::releaseCurrent();
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t)
    EXPECT_EQ(serial, images[static_cast<size_t>(t)]) << "thread " << t << ": " << firstDifference(serial, images[static_cast<size_t>(t)]);
}

TEST_P(Determinism, CallerBuffersWithDifferentGarbage) {
  const Scene& scene = GetParam();
  const Image owned = render(scene, options());
  for (const uint8_t fill : {uint8_t{0x00}, uint8_t{0xff}, uint8_t{0x5a}}) {
    for (const bool yUp : {true, false}) {
      std::vector<uint8_t> buffer(size_t(kWidth) * kHeight * 4, fill);
      fgl::ContextOptions o = options();
      o.colorBuffer = buffer.data();
      o.yUp = yUp;
      const Image img = render(scene, o);
      EXPECT_EQ(owned, img) << "fill " << int(fill) << (yUp ? " y-up" : " y-down") << ": " << firstDifference(owned, img);
    }
  }
}

#ifdef FIXEDGL_DETERMINISM_RENDER
// The same scene in a fresh process (different address-space layout, no state
// shared with this one): determinism_render prints the FNV-1a hash of the
// colour and depth/stencil bytes.
std::string renderInChild(const Scene& scene, const char* env) {
  const std::string cmd = std::string(env) + " '" FIXEDGL_DETERMINISM_RENDER "' " + scene.name;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "popen failed";
  char line[128] = {};
  const bool ok = std::fgets(line, sizeof line, p) != nullptr;
  const int status = pclose(p);
  if (!ok || status != 0) return "child failed (status " + std::to_string(status) + ")";
  std::string s(line);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

TEST_P(Determinism, FreshProcess) {
  const Scene& scene = GetParam();
  const Image img = render(scene, options(fgl::Mode::Reference, std::nullopt));
  const uint64_t h = fgldet::fnv1a(reinterpret_cast<const uint8_t*>(img.depthStencil.data()), img.depthStencil.size() * 4,
                                   fgldet::fnv1a(img.color.data(), img.color.size()));
  char expected[32];
  std::snprintf(expected, sizeof expected, "%016llx", static_cast<unsigned long long>(h));
  EXPECT_EQ(renderInChild(scene, "env -u FIXEDGL_KERNELS"), expected);
  EXPECT_EQ(renderInChild(scene, "env FIXEDGL_KERNELS=generic"), expected);
}
#endif

INSTANTIATE_TEST_SUITE_P(Scenes, Determinism, ::testing::ValuesIn(fgldet::scenes()),
                         [](const ::testing::TestParamInfo<Scene>& info) { return std::string(info.param.name); });

}  // namespace
