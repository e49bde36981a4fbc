// Renders a triangle through fgl::Context and fixedgl's libGL and checks pixels
// in the context's own colour buffer (the install test's CMake consumer).
#include <GL/gl.h>
#include <fixedgl/context.hpp>

#include <cstdio>

int main() {
  fgl::ContextOptions options;
  options.width = 32;
  options.height = 32;
  fgl::Context context(options);
  context.makeCurrent();
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(1.0f, 0.0f, 1.0f);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(0.0f, 1.0f);
  glEnd();
  glFinish();
  // Rows bottom-up (yUp): (16, 8) is inside the triangle, (0, 31) outside.
  const uint8_t* inside = context.colorBuffer() + (8 * 32 + 16) * 4;
  const uint8_t* outside = context.colorBuffer() + (31 * 32 + 0) * 4;
  const bool ok = inside[0] == 255 && inside[1] == 0 && inside[2] == 255 && outside[0] == 0 && outside[2] == 0;
  std::printf("consumer (cmake): inside %d,%d,%d outside %d,%d,%d: %s\n", inside[0], inside[1], inside[2], outside[0],
              outside[1], outside[2], ok ? "ok" : "WRONG");
  fgl::Context::releaseCurrent();
  return ok ? 0 : 1;
}
