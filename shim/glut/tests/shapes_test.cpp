#include <GL/freeglut.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "fake_gl.hpp"

namespace {

using fakegl::Vertex;

struct Tri {
  Vertex a, b, c;
};

std::vector<Tri> triangles() {
  std::vector<Tri> out;
  for (const auto& p : fakegl::recorded()) {
    const auto& v = p.v;
    switch (p.mode) {
      case GL_TRIANGLES:
        for (size_t i = 0; i + 2 < v.size(); i += 3) out.push_back({v[i], v[i + 1], v[i + 2]});
        break;
      case GL_TRIANGLE_STRIP:
        for (size_t i = 0; i + 2 < v.size(); ++i)
          out.push_back(i % 2 == 0 ? Tri{v[i], v[i + 1], v[i + 2]} : Tri{v[i + 1], v[i], v[i + 2]});
        break;
      case GL_TRIANGLE_FAN:
      case GL_POLYGON:
        for (size_t i = 1; i + 1 < v.size(); ++i) out.push_back({v[0], v[i], v[i + 1]});
        break;
      case GL_QUADS:
        for (size_t i = 0; i + 3 < v.size(); i += 4) {
          out.push_back({v[i], v[i + 1], v[i + 2]});
          out.push_back({v[i], v[i + 2], v[i + 3]});
        }
        break;
      default:
        ADD_FAILURE() << "solid shape drew primitive mode " << p.mode;
    }
  }
  return out;
}

struct Check {
  int good = 0, bad = 0, degenerate = 0;
  double volume = 0;  // signed volume (positive: counter-clockwise seen from outside)
  double maxRadius = 0;
  double minY = 1e9, maxY = -1e9;
};

Check check(const std::function<void()>& draw) {
  fakegl::reset();
  draw();
  Check c;
  for (const Tri& t : triangles()) {
    const double ax = t.b.p[0] - t.a.p[0], ay = t.b.p[1] - t.a.p[1], az = t.b.p[2] - t.a.p[2];
    const double bx = t.c.p[0] - t.a.p[0], by = t.c.p[1] - t.a.p[1], bz = t.c.p[2] - t.a.p[2];
    const double gx = ay * bz - az * by, gy = az * bx - ax * bz, gz = ax * by - ay * bx;
    const double glen = std::sqrt(gx * gx + gy * gy + gz * gz);
    c.volume += (t.a.p[0] * (t.b.p[1] * t.c.p[2] - t.b.p[2] * t.c.p[1]) - t.a.p[1] * (t.b.p[0] * t.c.p[2] - t.b.p[2] * t.c.p[0]) +
                 t.a.p[2] * (t.b.p[0] * t.c.p[1] - t.b.p[1] * t.c.p[0])) / 6.0;
    for (const Vertex* v : {&t.a, &t.b, &t.c}) {
      const double nl = std::sqrt(v->n[0] * v->n[0] + v->n[1] * v->n[1] + v->n[2] * v->n[2]);
      EXPECT_NEAR(nl, 1.0, 1e-5);
      c.maxRadius = std::max(c.maxRadius, std::sqrt(double(v->p[0]) * v->p[0] + double(v->p[1]) * v->p[1] + double(v->p[2]) * v->p[2]));
      c.minY = std::min(c.minY, double(v->p[1]));
      c.maxY = std::max(c.maxY, double(v->p[1]));
    }
    if (glen < 1e-7) {
      ++c.degenerate;
      continue;
    }
    const double nx = t.a.n[0] + t.b.n[0] + t.c.n[0], ny = t.a.n[1] + t.b.n[1] + t.c.n[1], nz = t.a.n[2] + t.b.n[2] + t.c.n[2];
    (gx * nx + gy * ny + gz * nz > 0 ? c.good : c.bad)++;
  }
  return c;
}

void expectOutward(const char* name, const Check& c, double radius) {
  SCOPED_TRACE(name);
  EXPECT_GT(c.good, 0);
  EXPECT_EQ(c.bad, 0);
  EXPECT_GT(c.volume, 0.0);
  EXPECT_NEAR(c.maxRadius, radius, 1e-5);
}

TEST(GlutShapes, SolidsAreClosedCounterClockwiseWithOutwardNormals) {
  expectOutward("cube", check([] { glutSolidCube(2.0); }), std::sqrt(3.0));
  expectOutward("sphere", check([] { glutSolidSphere(1.5, 16, 12); }), 1.5);
  expectOutward("cone", check([] { glutSolidCone(1.0, 2.0, 12, 3); }), 2.0);
  expectOutward("cylinder", check([] { glutSolidCylinder(1.0, 1.0, 12, 2); }), std::sqrt(2.0));
  expectOutward("torus", check([] { glutSolidTorus(0.25, 1.0, 8, 16); }), 1.25);
  expectOutward("tetrahedron", check([] { glutSolidTetrahedron(); }), 1.0);
  expectOutward("octahedron", check([] { glutSolidOctahedron(); }), 1.0);
  expectOutward("icosahedron", check([] { glutSolidIcosahedron(); }), 1.0);
  expectOutward("dodecahedron", check([] { glutSolidDodecahedron(); }), std::sqrt(3.0));
  expectOutward("rhombic dodecahedron", check([] { glutSolidRhombicDodecahedron(); }), 1.0);
  double offset[3] = {0, 0, 0};
  expectOutward("sponge", check([&] { glutSolidSierpinskiSponge(2, offset, 1.0); }), 1.0);
}

TEST(GlutShapes, FaceCounts) {
  auto faces = [](const std::function<void()>& draw) {
    fakegl::reset();
    draw();
    return fakegl::recorded().size();
  };
  EXPECT_EQ(faces([] { glutSolidTetrahedron(); }), 4u);
  EXPECT_EQ(faces([] { glutSolidOctahedron(); }), 8u);
  EXPECT_EQ(faces([] { glutSolidIcosahedron(); }), 20u);
  EXPECT_EQ(faces([] { glutSolidDodecahedron(); }), 12u);
  EXPECT_EQ(faces([] { glutSolidRhombicDodecahedron(); }), 12u);
  EXPECT_EQ(faces([] { glutSolidCube(1.0); }), 6u);
}

TEST(GlutShapes, TeapotWindsClockwiseLikeGlut) {
  Check c = check([] { glutSolidTeapot(1.0); });
  // Outward normals, clockwise front faces: every triangle "disagrees".
  EXPECT_EQ(c.good, 0);
  EXPECT_GT(c.bad, 6000);
  EXPECT_LT(c.volume, 0.0);
  // GLUT's placement: Newell's z from 0 to 3.15 becomes y = (z - 1.5) / 2.
  EXPECT_NEAR(c.minY, -0.75, 1e-6);
  EXPECT_NEAR(c.maxY, 0.825, 1e-6);
}

}  // namespace
