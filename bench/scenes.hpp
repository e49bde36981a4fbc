// The benchmark scenes: plain GL 1.x calls over a diff::GlApi table, so the
// same scene runs on fixedgl, llvmpipe and softpipe. A scene draws one whole
// frame (clear, every piece of state it uses, geometry) and leaves the caller
// to glFinish; it sets all of its state every frame, so running it twice in one
// context gives the same image as running it once in a fresh one.
#pragma once

#include <vector>

#include "gl_api.hpp"

namespace fgl::bench {

constexpr int kWidth = 512;
constexpr int kHeight = 512;

struct Scene {
  const char* name;
  const char* description;
  void (*draw)(diff::GlApi& gl);
  long vertices;   // vertices submitted per frame
  long triangles;  // triangles per frame (before clipping / culling)
};

// Every scene, in table order. Meshes are built on the first call.
const std::vector<Scene>& scenes();

}  // namespace fgl::bench
