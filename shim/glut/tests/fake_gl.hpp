// A recording stand-in for the gl* calls the GLUT shapes make.
#pragma once
#include <array>
#include <vector>

namespace fakegl {

struct Vertex {
  std::array<float, 3> p, n;
};
struct Primitive {
  unsigned mode;
  std::vector<Vertex> v;
};

std::vector<Primitive>& recorded();
void reset();

}  // namespace fakegl
