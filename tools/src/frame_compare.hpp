// One frame of fixedgl against the same frame on Mesa: the numbers
// (OIIO::ImageBufAlgo::compare, plus counts of pixels differing at all and of
// coverage mismatches) and a difference heat map.
#pragma once

#include <cstdint>
#include <string>

namespace fgltools {

struct Tolerance {
  int delta = 0;          // largest channel difference that is still equal (0..255)
  int64_t pixels = 0;     // pixels allowed over `delta`
};

struct FrameResult {
  bool ok = false;        // both images read and of the same shape; else `error` says why
  std::string error;
  int width = 0, height = 0, channels = 0;
  int maxDelta = 0;             // largest channel difference, 0..255
  int64_t differing = 0;        // pixels with any channel difference
  int64_t overTolerance = 0;    // pixels with a channel difference above the tolerance delta
  int64_t coverageMismatches = 0;  // background on exactly one side
  bool withinTolerance = false;
};

// Compares `fixedglPng` with `mesaPng` (the reference); writes the heat map to
// `heatMapPng` (same size: black where equal, a colour ramp by delta elsewhere,
// dark grey on equal pixels within 3 pixels of a difference so lone ones show).
// The background is the most frequent colour of the Mesa frame.
FrameResult compareFrame(const std::string& fixedglPng, const std::string& mesaPng, const std::string& heatMapPng,
                         const Tolerance& tolerance);

// The heat map colour for a channel delta of 1..255 (log scale: blue 1, cyan 4,
// green 16, yellow 64, red 255); 0 is black.
void heatColour(int delta, unsigned char rgb[3]);

}  // namespace fgltools
