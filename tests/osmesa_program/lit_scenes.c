/* A plain OSMesa program, as a user would write it: no fixedgl headers. It is
 * built twice, against the system OSMesa and against fixedgl's libOSMesa, and
 * the test compares the two outputs byte for byte (colour, then depth).
 * Scenes: 0 smooth triangle, 1 lit sphere (directional light, specular),
 * 2 the same with a point light, 3 the same flat shaded. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#define W 128
#define H 128
static void sphere(int slices, int stacks) {
  for (int i = 0; i < stacks; ++i) {
    double t0 = M_PI * i / stacks - M_PI / 2, t1 = M_PI * (i + 1) / stacks - M_PI / 2;
    glBegin(GL_TRIANGLE_STRIP);
    for (int j = 0; j <= slices; ++j) {
      double p = 2 * M_PI * j / slices;
      float x0 = cos(t0) * cos(p), y0 = sin(t0), z0 = cos(t0) * sin(p);
      float x1 = cos(t1) * cos(p), y1 = sin(t1), z1 = cos(t1) * sin(p);
      glNormal3f(x1, y1, z1); glVertex3f(x1, y1, z1);
      glNormal3f(x0, y0, z0); glVertex3f(x0, y0, z0);
    }
    glEnd();
  }
}
int main(int argc, char** argv) {
  int scene = argc > 1 ? atoi(argv[1]) : 0;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  unsigned char* buf = calloc(W * H, 4);
  if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 1;
  glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 2, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -4);
  if (scene == 0) {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-1, -1, 0);
    glColor3f(0, 1, 0); glVertex3f(1, -1, 0);
    glColor3f(0, 0, 1); glVertex3f(0, 1, -1);
    glEnd();
  } else {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    float pos[4] = {1, 1, 2, scene == 2 ? 1.0f : 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    float spec[4] = {1, 1, 1, 1};
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20);
    if (scene == 3) glShadeModel(GL_FLAT);
    glRotatef(30, 1, 1, 0);
    sphere(24, 16);
  }
  glFinish();
  fwrite(buf, 4, W * H, stdout);
  unsigned int* depth = malloc(W * H * 4);
  glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, depth);
  fwrite(depth, 4, W * H, stdout);
  OSMesaDestroyContext(ctx);
  free(depth);
  free(buf);
  return 0;
}
