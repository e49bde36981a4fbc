#include "frame_compare.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace fgltools {

namespace {

bool readRgba8(OIIO::ImageBuf* img, const std::string& path, std::string* err) {
  if (!img->read(0, 0, /*force=*/true, OIIO::TypeDesc::UINT8)) {
    *err = "cannot read " + path + ": " + img->geterror();
    return false;
  }
  return true;
}

std::vector<unsigned char> bytes(const OIIO::ImageBuf& img) {
  const OIIO::ImageSpec& s = img.spec();
  std::vector<unsigned char> v(size_t(s.width) * size_t(s.height) * size_t(s.nchannels));
  img.get_pixels(img.roi(), OIIO::TypeDesc::UINT8, v.data());
  return v;
}

uint32_t packPixel(const unsigned char* p, int channels) {
  uint32_t key = 0;
  for (int c = 0; c < channels && c < 4; ++c) key |= uint32_t(p[c]) << (8 * c);
  return key;
}

// The most frequent colour: the clear colour in nearly every frame, and unlike
// a corner pixel still right when the drawing reaches the corner.
uint32_t backgroundOf(const std::vector<unsigned char>& px, int channels) {
  std::unordered_map<uint32_t, int64_t> counts;
  const size_t n = px.size() / size_t(channels);
  uint32_t best = 0;
  int64_t bestCount = -1;
  for (size_t i = 0; i < n; ++i) {
    const uint32_t key = packPixel(&px[i * size_t(channels)], channels);
    const int64_t c = ++counts[key];
    if (c > bestCount) {
      bestCount = c;
      best = key;
    }
  }
  return best;
}

// A lone differing pixel is all but invisible on black: equal pixels within
// kHalo pixels of a difference turn dark grey, so every difference stands out.
void markSurroundings(const std::vector<unsigned char>& delta, int w, int h, std::vector<unsigned char>* heat) {
  constexpr int kHalo = 3;
  constexpr unsigned char kGrey = 72;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!delta[size_t(y) * size_t(w) + size_t(x)]) continue;
      for (int yy = std::max(0, y - kHalo); yy <= std::min(h - 1, y + kHalo); ++yy)
        for (int xx = std::max(0, x - kHalo); xx <= std::min(w - 1, x + kHalo); ++xx) {
          const size_t j = size_t(yy) * size_t(w) + size_t(xx);
          if (!delta[j]) (*heat)[j * 3] = (*heat)[j * 3 + 1] = (*heat)[j * 3 + 2] = kGrey;
        }
    }
}

}  // namespace

void heatColour(int delta, unsigned char rgb[3]) {
  if (delta <= 0) {
    rgb[0] = rgb[1] = rgb[2] = 0;
    return;
  }
  // A log scale, so a delta of 1 (the usual rounding difference) is as visible
  // as a wrong colour; stops at deltas 1, 4, 16, 64, 256.
  static const float kStops[5][3] = {{40, 80, 255}, {0, 230, 255}, {0, 220, 0}, {255, 230, 0}, {255, 0, 0}};
  const float t = std::clamp(std::log2(float(delta)) / 2.0f, 0.0f, 4.0f);
  const int i = std::min(int(t), 3);
  const float f = t - float(i);
  for (int c = 0; c < 3; ++c)
    rgb[c] = static_cast<unsigned char>(std::lround(kStops[i][c] + (kStops[i + 1][c] - kStops[i][c]) * f));
}

FrameResult compareFrame(const std::string& fixedglPng, const std::string& mesaPng, const std::string& heatMapPng,
                         const Tolerance& tolerance) {
  FrameResult r;
  OIIO::ImageBuf a(fixedglPng), b(mesaPng);
  if (!readRgba8(&a, fixedglPng, &r.error) || !readRgba8(&b, mesaPng, &r.error)) return r;
  const OIIO::ImageSpec &sa = a.spec(), &sb = b.spec();
  if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels) {
    r.error = "the frames differ in shape: " + std::to_string(sa.width) + "x" + std::to_string(sa.height) + "x" +
              std::to_string(sa.nchannels) + " on fixedgl, " + std::to_string(sb.width) + "x" +
              std::to_string(sb.height) + "x" + std::to_string(sb.nchannels) + " on Mesa";
    return r;
  }
  r.width = sa.width;
  r.height = sa.height;
  r.channels = sa.nchannels;

  // compare() works on values scaled to 0..1; half a step above the tolerance
  // keeps the float threshold clear of the exact multiples of 1/255.
  const float threshold = (float(tolerance.delta) + 0.5f) / 255.0f;
  const OIIO::ImageBufAlgo::CompareResults cr = OIIO::ImageBufAlgo::compare(a, b, threshold, threshold);
  // OIIO also sets `error` when pixels fail the threshold; only a failure
  // without failing pixels is an error of the comparison itself.
  if (cr.error && cr.nfail == 0) {
    r.error = "OpenImageIO compare failed: " + a.geterror() + b.geterror();
    return r;
  }
  r.maxDelta = int(std::lround(cr.maxerror * 255.0));
  r.overTolerance = int64_t(cr.nfail);

  // Per-pixel largest channel delta, for the heat map and the own counts.
  OIIO::ImageBuf delta = OIIO::ImageBufAlgo::maxchan(OIIO::ImageBufAlgo::absdiff(a, b));
  if (delta.has_error()) {
    r.error = "OpenImageIO absdiff failed: " + delta.geterror();
    return r;
  }
  const std::vector<unsigned char> d = bytes(delta), pa = bytes(a), pb = bytes(b);
  const int ch = r.channels;
  const uint32_t background = backgroundOf(pb, ch);
  const size_t n = size_t(r.width) * size_t(r.height);
  std::vector<unsigned char> heat(n * 3);
  for (size_t i = 0; i < n; ++i) {
    if (d[i]) ++r.differing;
    const bool bgA = packPixel(&pa[i * size_t(ch)], ch) == background;
    const bool bgB = packPixel(&pb[i * size_t(ch)], ch) == background;
    if (bgA != bgB) ++r.coverageMismatches;
    heatColour(d[i], &heat[i * 3]);
  }
  markSurroundings(d, r.width, r.height, &heat);

  OIIO::ImageBuf heatMap(OIIO::ImageSpec(r.width, r.height, 3, OIIO::TypeDesc::UINT8));
  heatMap.set_pixels(heatMap.roi(), OIIO::TypeDesc::UINT8, heat.data());
  if (!heatMap.write(heatMapPng)) {
    r.error = "cannot write " + heatMapPng + ": " + heatMap.geterror();
    return r;
  }
  r.withinTolerance = r.overTolerance <= tolerance.pixels;
  r.ok = true;
  return r;
}

}  // namespace fgltools
