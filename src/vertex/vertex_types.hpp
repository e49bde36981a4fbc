// Vertex data as it flows between stages: raw attributes as the application
// gave them (one batch per flush), and processed vertices after transform,
// lighting, colour clamp, clip test and viewport.
#pragma once

#include <cstdint>
#include <vector>

namespace fgl {

struct RawVertex {
  float position[4];
  float color[4];
  float secondaryColor[4];
  float normal[3];
  float texCoord[4];
  bool edgeFlag;
};

struct ProcessedVertex {
  float clip[4];        // clip coordinates
  float window[4];      // x, y, z in the reference's Y-down window space; w = 1/w_clip
  uint32_t clipMask;    // bits 0..5 frustum planes, 6..11 user planes
  float front[2][4];    // primary and secondary colour, front face (clamped)
  float back[2][4];     // same, back face (two-sided lighting)
  float texCoord[4];
  float fog;            // fog coordinate |z_eye| (only computed while fog is on)
  bool edgeFlag;
};

}  // namespace fgl
