// Renders a triangle through fixedgl's libGL (context from fgl::Context) and
// reads a pixel back with glReadPixels (the install test's pkg-config consumer:
// built with `pkg-config --cflags --libs fixedgl fixedgl-gl`).
#include <GL/gl.h>
#include <fixedgl/context.hpp>

#include <cstdio>

int main() {
  fgl::ContextOptions options;
  options.width = 40;
  options.height = 30;
  fgl::Context context(options);
  context.makeCurrent();
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(0.0f, 1.0f, 0.0f);
  glBegin(GL_TRIANGLES);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(0.0f, 1.0f);
  glEnd();
  unsigned char inside[4] = {}, outside[4] = {};
  glReadPixels(20, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, inside);
  glReadPixels(0, 29, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, outside);
  const bool ok = glGetError() == GL_NO_ERROR && inside[0] == 0 && inside[1] == 255 && inside[2] == 0 &&
                  outside[0] == 0 && outside[1] == 0 && outside[2] == 255;
  std::printf("consumer (pkg-config): inside %d,%d,%d outside %d,%d,%d: %s\n", inside[0], inside[1], inside[2],
              outside[0], outside[1], outside[2], ok ? "ok" : "WRONG");
  fgl::Context::releaseCurrent();
  return ok ? 0 : 1;
}
