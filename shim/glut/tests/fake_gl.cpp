#include "fake_gl.hpp"

#include <GL/gl.h>

#include <cstdarg>

#include "glut_internal.hpp"

namespace fakegl {
namespace {
std::vector<Primitive> prims;
std::array<float, 3> normal = {0, 0, 1};
bool inside = false;
}  // namespace
std::vector<Primitive>& recorded() { return prims; }
void reset() {
  prims.clear();
  normal = {0, 0, 1};
}
}  // namespace fakegl

using namespace fakegl;

extern "C" {
void glBegin(GLenum mode) {
  prims.push_back({mode, {}});
  inside = true;
}
void glEnd(void) { inside = false; }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { normal = {x, y, z}; }
void glVertex3f(GLfloat x, GLfloat y, GLfloat z) {
  if (inside) prims.back().v.push_back({{x, y, z}, normal});
}
void glTexCoord2f(GLfloat, GLfloat) {}
}

namespace fglut {
void warning(const char*, ...) {}
}  // namespace fglut
