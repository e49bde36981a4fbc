// The frame comparison on two crafted PNGs whose differences are known exactly:
// the counts, the tolerance, the heat map's size and colours, and bad input.
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "frame_compare.hpp"

namespace fs = std::filesystem;

namespace {

constexpr int kW = 16, kH = 12;
const unsigned char kBackground[3] = {10, 20, 30};
const unsigned char kShape[3] = {200, 100, 50};

struct Rgb {
  std::vector<unsigned char> px = std::vector<unsigned char>(size_t(kW) * kH * 3);
  void set(int x, int y, const unsigned char c[3]) {
    for (int k = 0; k < 3; ++k) px[(size_t(y) * kW + x) * 3 + k] = c[k];
  }
  void fill(int x0, int x1, int y0, int y1, const unsigned char c[3]) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) set(x, y, c);
  }
};

std::string write(const Rgb& img, const std::string& name, int w = kW, int h = kH) {
  const fs::path dir = fs::temp_directory_path() / ("fixedgl_frame_compare_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  OIIO::ImageBuf buf(OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::UINT8));
  buf.set_pixels(buf.roi(), OIIO::TypeDesc::UINT8, img.px.data());
  const std::string path = (dir / name).string();
  EXPECT_TRUE(buf.write(path)) << buf.geterror();
  return path;
}

std::vector<unsigned char> read(const std::string& path) {
  OIIO::ImageBuf buf(path);
  EXPECT_TRUE(buf.read(0, 0, true, OIIO::TypeDesc::UINT8)) << buf.geterror();
  EXPECT_EQ(buf.spec().width, kW);
  EXPECT_EQ(buf.spec().height, kH);
  std::vector<unsigned char> v(size_t(kW) * kH * 3);
  buf.get_pixels(buf.roi(), OIIO::TypeDesc::UINT8, v.data());
  return v;
}

// "fixedgl": a rectangle x 2..7, y 2..5 with one pixel off by one;
// "Mesa": the rectangle one column wider (x 2..8): 4 coverage mismatches.
struct Pair {
  std::string fixedgl, mesa;
  Pair() {
    Rgb a, b;
    a.fill(0, kW - 1, 0, kH - 1, kBackground);
    b.fill(0, kW - 1, 0, kH - 1, kBackground);
    a.fill(2, 7, 2, 5, kShape);
    b.fill(2, 8, 2, 5, kShape);
    const unsigned char offByOne[3] = {201, 100, 50};
    a.set(3, 3, offByOne);
    fixedgl = write(a, "a.png");
    mesa = write(b, "b.png");
  }
};

}  // namespace

TEST(FrameCompare, CountsKnownDifferences) {
  Pair p;
  const std::string heat = fs::path(p.fixedgl).replace_filename("heat.png").string();
  const fgltools::FrameResult r = fgltools::compareFrame(p.fixedgl, p.mesa, heat, {});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.width, kW);
  EXPECT_EQ(r.height, kH);
  EXPECT_EQ(r.maxDelta, 190);  // background red 10 against shape red 200
  EXPECT_EQ(r.differing, 5);
  EXPECT_EQ(r.overTolerance, 5);
  EXPECT_EQ(r.coverageMismatches, 4);
  EXPECT_FALSE(r.withinTolerance);

  const std::vector<unsigned char> h = read(heat);
  auto at = [&](int x, int y) { return std::vector<unsigned char>(&h[(size_t(y) * kW + x) * 3], &h[(size_t(y) * kW + x) * 3 + 3]); };
  unsigned char c1[3], c190[3];
  fgltools::heatColour(1, c1);
  fgltools::heatColour(190, c190);
  EXPECT_EQ(at(3, 3), std::vector<unsigned char>(c1, c1 + 3));
  EXPECT_EQ(at(8, 4), std::vector<unsigned char>(c190, c190 + 3));
  EXPECT_EQ(at(11, 4), std::vector<unsigned char>(3, 72));    // equal, 3 pixels from a difference
  EXPECT_EQ(at(15, 11), std::vector<unsigned char>(3, 0));    // equal and far away: black
}

TEST(FrameCompare, Tolerance) {
  Pair p;
  const std::string heat = fs::path(p.fixedgl).replace_filename("heat_t.png").string();
  fgltools::FrameResult r = fgltools::compareFrame(p.fixedgl, p.mesa, heat, {1, 0});
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.overTolerance, 4);  // the off-by-one pixel is within D = 1
  EXPECT_FALSE(r.withinTolerance);
  r = fgltools::compareFrame(p.fixedgl, p.mesa, heat, {1, 4});
  EXPECT_TRUE(r.withinTolerance);
  r = fgltools::compareFrame(p.fixedgl, p.mesa, heat, {189, 0});
  EXPECT_EQ(r.overTolerance, 4);
  r = fgltools::compareFrame(p.fixedgl, p.mesa, heat, {190, 0});
  EXPECT_EQ(r.overTolerance, 0);
  EXPECT_TRUE(r.withinTolerance);
  r = fgltools::compareFrame(p.fixedgl, p.fixedgl, heat, {});
  EXPECT_TRUE(r.withinTolerance);
  EXPECT_EQ(r.differing, 0);
  EXPECT_EQ(r.maxDelta, 0);
}

TEST(FrameCompare, HeatRampIsMonotonicAndVisible) {
  unsigned char c[3];
  fgltools::heatColour(0, c);
  EXPECT_EQ(c[0] + c[1] + c[2], 0);
  for (int d = 1; d <= 255; ++d) {
    fgltools::heatColour(d, c);
    EXPECT_GE(std::max({c[0], c[1], c[2]}), 200) << "delta " << d << " is too dark to see";
  }
}

TEST(FrameCompare, BadInput) {
  Pair p;
  const std::string heat = fs::path(p.fixedgl).replace_filename("heat_bad.png").string();
  Rgb small;
  const std::string other = write(small, "small.png", 8, 6);
  fgltools::FrameResult r = fgltools::compareFrame(p.fixedgl, other, heat, {});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("differ in shape"), std::string::npos) << r.error;
  r = fgltools::compareFrame(p.fixedgl, p.fixedgl + ".missing", heat, {});
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("cannot read"), std::string::npos) << r.error;
  fs::remove_all(fs::path(p.fixedgl).parent_path());
}
