// The teapot: Newell's 32 Bezier patches evaluated on a grid (own code).
// Placement as GLUT's: Newell's z axis becomes y, the teapot is centred by
// moving it down 1.5 units and scaled by size / 2. Normals are the outward
// surface normals; front faces wind clockwise (GLUT's documented behaviour);
// texture coordinates run 0..1 over each patch, as GLUT's evaluator teapot.
#include <GL/gl.h>

#include <cmath>

#include "glut_internal.hpp"

namespace {

#include "teapot_data.inc"

struct P3 {
  double x, y, z;
};

double bern(int i, double t) {
  const double s = 1.0 - t;
  switch (i) {
    case 0: return s * s * s;
    case 1: return 3.0 * t * s * s;
    case 2: return 3.0 * t * t * s;
    default: return t * t * t;
  }
}

double dbern(int i, double t) {
  const double s = 1.0 - t;
  switch (i) {
    case 0: return -3.0 * s * s;
    case 1: return 3.0 * s * s - 6.0 * t * s;
    case 2: return 6.0 * t * s - 3.0 * t * t;
    default: return 3.0 * t * t;
  }
}

// u runs along the patch rows (index / 4), v along the columns (index % 4).
void evaluate(int patch, double u, double v, P3* p, P3* du, P3* dv) {
  *p = *du = *dv = {0, 0, 0};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const float* c = kTeapotPoints[kTeapotPatches[patch][i * 4 + j]];
      const double b = bern(i, u) * bern(j, v), bu = dbern(i, u) * bern(j, v), bv = bern(i, u) * dbern(j, v);
      p->x += b * c[0];
      p->y += b * c[1];
      p->z += b * c[2];
      du->x += bu * c[0];
      du->y += bu * c[1];
      du->z += bu * c[2];
      dv->x += bv * c[0];
      dv->y += bv * c[1];
      dv->z += bv * c[2];
    }
}

P3 crossp(P3 a, P3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

struct Sample {
  float p[3], n[3], t[2];
};

// Outward normal is dv x du for every patch of this data set; at a collapsed
// edge (the lid knob and bottom centre) the normal is taken a little inside.
Sample sample(int patch, int i, int j, int grid, double scale) {
  const double u = double(i) / grid, v = double(j) / grid;
  P3 p, du, dv;
  evaluate(patch, u, v, &p, &du, &dv);
  P3 n = crossp(dv, du);
  double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  if (len < 1e-9) {
    P3 q, du2, dv2;
    const double e = 1e-3;
    evaluate(patch, u < 0.5 ? u + e : u - e, v < 0.5 ? v + e : v - e, &q, &du2, &dv2);
    n = crossp(dv2, du2);
    len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  }
  if (len > 0) n = {n.x / len, n.y / len, n.z / len};
  const double s = 0.5 * scale;
  Sample out;
  // Newell (x, y, z) -> GLUT (x, z - 1.5, -y)
  out.p[0] = float(s * p.x);
  out.p[1] = float(s * (p.z - 1.5));
  out.p[2] = float(-s * p.y);
  out.n[0] = float(n.x);
  out.n[1] = float(n.z);
  out.n[2] = float(-n.y);
  out.t[0] = float(v);
  out.t[1] = float(u);
  return out;
}

void emit(const Sample& s) {
  glTexCoord2f(s.t[0], s.t[1]);
  glNormal3f(s.n[0], s.n[1], s.n[2]);
  glVertex3f(s.p[0], s.p[1], s.p[2]);
}

}  // namespace

namespace fglut {

void drawTeapot(double size, bool solid, int which) {
  if (which != 0) {
    static bool warned = false;
    if (!warned) warning("the teacup and teaspoon are not available in fixedgl's GLUT yet; nothing is drawn");
    warned = true;
    return;
  }
  const int grid = 10;
  for (int patch = 0; patch < kTeapotPatchCount; ++patch) {
    if (solid) {
      // Strip vertices (i, j), (i + 1, j), ...: each quad (i,j) (i+1,j) (i+1,j+1) (i,j+1)
      // winds clockwise seen from outside.
      for (int i = 0; i < grid; ++i) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= grid; ++j) {
          emit(sample(patch, i, j, grid, size));
          emit(sample(patch, i + 1, j, grid, size));
        }
        glEnd();
      }
    } else {
      for (int i = 0; i <= grid; ++i) {
        glBegin(GL_LINE_STRIP);
        for (int j = 0; j <= grid; ++j) emit(sample(patch, i, j, grid, size));
        glEnd();
      }
      for (int j = 0; j <= grid; ++j) {
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i <= grid; ++i) emit(sample(patch, i, j, grid, size));
        glEnd();
      }
    }
  }
}

}  // namespace fglut
