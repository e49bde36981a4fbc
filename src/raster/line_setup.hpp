// Line setup: turns a window-space line segment into a RasterPrim the same way
// llvmpipe's native line setup does (Mesa 22.3.6), plus the draw module's line
// stipple splitter, which is the only line path llvmpipe routes through the draw
// pipeline for non-smooth lines.
//
// Which path a GL line takes in the reference (OSMesa / llvmpipe, compat profile):
//  * width 1 .. 255, non-smooth, not stippled: llvmpipe setup directly (setupLine).
//    Wide lines are NOT decomposed into triangles: llvmpipe sets the draw module's
//    wide-line threshold to 10000, so every width reaches setupLine, which widens
//    the parallelogram along the minor axis by round(width) pixels.
//  * line stipple enabled (pattern != 0xffff): the draw pipeline splits each line
//    into "on" segments (stippleLine) and every segment then goes through setupLine.
//  * smooth lines (GL_LINE_SMOOTH) use the draw module's AA-line stage: not modelled.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/raster_prim.hpp"

namespace fgl::raster {

struct LineState {
  float width = 1;                 // GL line width; clamped to [1, 255], then rounded
  bool flatShade = false;          // GL_FLAT: colour varyings (kColor0..kColor1) are flat
  bool provokingFirst = false;     // GL_FIRST_VERTEX_CONVENTION (default is last vertex)
  uint32_t flatMask = 0;           // further varyings that are flat regardless of shade model
  int numVaryings = kVaryingCount;
  uint32_t perspectiveMask = (1u << kVaryingCount) - 1;  // FF colours and texcoords
};

// True when varying `index` takes the provoking vertex's value.
bool isFlatVarying(const LineState& state, int index);

// Width-N, non-smooth line from v0 to v1 exactly as llvmpipe's line setup:
// diamond-exit endpoint adjustment, a four-edge parallelogram with the triangle
// fill rule, attribute planes that vary along the major axis only. Returns false
// when nothing can be drawn (zero length or empty bounding box).
bool setupLine(const SetupVertex& v0, const SetupVertex& v1, const LineState& state,
               RasterPrim& out);

// Line stipple as the draw module implements it. The caller keeps one of these per
// context; glLineStipple sets pattern and factor (factor in [1, 256]).
//
// The counter (in pixels along the major axis) must be reset, i.e. passed
// resetCounter = true, for: every segment of GL_LINES, and the first segment of each
// GL_LINE_STRIP and GL_LINE_LOOP. It carries on across the remaining segments of a
// strip or loop, including the segment that closes a loop. (The draw module also
// zeroes it whenever a point or triangle passes the stipple stage.)
struct LineStipple {
  uint16_t pattern = 0xffff;
  int factor = 1;
  unsigned counter = 0;
};

struct LineSegment {
  SetupVertex v0, v1;
};

// Splits v0->v1 into the stipple pattern's "on" runs (replacing the contents of
// `segments`), in drawing order, and advances the counter. Each segment is then
// drawn with setupLine. Flat varyings of both ends are taken from the provoking
// vertex first, as the draw module's flat-shade stage runs before the stippler.
void stippleLine(const SetupVertex& v0, const SetupVertex& v1, const LineState& state,
                 bool resetCounter, LineStipple& stipple,
                 std::vector<LineSegment>& segments);

}  // namespace fgl::raster
