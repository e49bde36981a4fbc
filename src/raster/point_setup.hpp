// Point setup: GL legacy (non-sprite, non-smooth) points as llvmpipe's native point
// setup rasterises them (Mesa 22.3.6). llvmpipe never hands these to the draw
// module: its wide-point threshold is 10000, above the 255 maximum size, so every
// size reaches setupPoint. (Smooth points go through the draw module's AA-point
// stage and point sprites through a different quad rule; neither is modelled here.)
#pragma once

#include <cstdint>

#include "raster/raster_prim.hpp"

namespace fgl::raster {

struct PointState {
  float size = 1;  // GL point size after the GL_POINT_SIZE_MIN/MAX clamp; capped at 255 here
  int numVaryings = kVaryingCount;
  uint32_t perspectiveMask = (1u << kVaryingCount) - 1;
};

// A size x size pixel square (size rounded to a whole number, at least 1): odd sizes
// centred on the pixel the snapped position falls in, even sizes on the nearest pixel
// corner. Coverage is the bounding box alone (numEdges = 0). Depth, 1/w and every
// varying are constant; perspective varyings hold v * invW (the pixel stage divides
// by the constant 1/w again, as the reference does). Returns false only if the box
// is empty (never, for finite input).
bool setupPoint(const SetupVertex& v, const PointState& state, RasterPrim& out);

}  // namespace fgl::raster
