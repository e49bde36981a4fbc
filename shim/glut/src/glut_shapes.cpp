// The GLUT shapes, tessellated here (own code) and drawn in immediate mode
// with normals. Solids are wound counter-clockwise seen from outside, except
// the teapot family, which keeps GLUT's documented clockwise winding.
// Coordinates are computed in double and passed as float, so both back ends
// receive bit-identical vertices.
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "glut_internal.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

struct V3 {
  double x, y, z;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(V3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
V3 normalize(V3 a) {
  double l = std::sqrt(dot(a, a));
  return l > 0 ? a * (1.0 / l) : a;
}

void normal(V3 n) { glNormal3f(float(n.x), float(n.y), float(n.z)); }
void vertex(V3 p) { glVertex3f(float(p.x), float(p.y), float(p.z)); }

// ------------------------------------------------------------ polyhedra
// A convex polyhedron from its vertices: the face planes are found as the
// planes through three vertices with every vertex on one side; each face is
// the set of vertices on its plane, ordered counter-clockwise around the
// outward normal.
struct Polyhedron {
  std::vector<V3> vertices;
  std::vector<std::vector<int>> faces;
  std::vector<V3> normals;
};

Polyhedron buildPolyhedron(const std::vector<V3>& verts) {
  Polyhedron p;
  p.vertices = verts;
  const double eps = 1e-9;
  const size_t n = verts.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      for (size_t k = j + 1; k < n; ++k) {
        V3 nrm = cross(verts[j] - verts[i], verts[k] - verts[i]);
        if (dot(nrm, nrm) < 1e-18) continue;
        nrm = normalize(nrm);
        bool below = true, above = true;
        for (V3 v : verts) {
          const double d = dot(v - verts[i], nrm);
          if (d > eps) below = false;
          if (d < -eps) above = false;
        }
        if (!below && !above) continue;
        if (!below) nrm = nrm * -1.0;  // make it outward
        bool seen = false;
        for (V3 m : p.normals)
          if (dot(m, nrm) > 1.0 - 1e-9) seen = true;
        if (seen) continue;
        const double best = dot(verts[i], nrm);
        std::vector<int> face;
        V3 c{0, 0, 0};
        for (size_t q = 0; q < n; ++q)
          if (dot(verts[q], nrm) > best - 1e-7) {
            face.push_back(int(q));
            c = c + verts[q];
          }
        c = c * (1.0 / double(face.size()));
        // Order by angle around the normal.
        const V3 u = normalize(verts[size_t(face[0])] - c);
        const V3 w = cross(nrm, u);
        std::vector<std::pair<double, int>> order;
        for (int q : face) {
          const V3 r = verts[size_t(q)] - c;
          order.push_back({std::atan2(dot(r, w), dot(r, u)), q});
        }
        std::sort(order.begin(), order.end());
        face.clear();
        for (auto& [a, q] : order) face.push_back(q);
        p.faces.push_back(face);
        p.normals.push_back(nrm);
      }
  return p;
}

void drawPolyhedron(const Polyhedron& p, bool solid, V3 offset = {0, 0, 0}, double scale = 1.0) {
  for (size_t f = 0; f < p.faces.size(); ++f) {
    const auto& face = p.faces[f];
    if (solid) {
      // Triangles fanned from the first vertex (all faces are convex).
      glBegin(GL_TRIANGLES);
      normal(p.normals[f]);
      for (size_t k = 1; k + 1 < face.size(); ++k) {
        vertex(offset + p.vertices[size_t(face[0])] * scale);
        vertex(offset + p.vertices[size_t(face[k])] * scale);
        vertex(offset + p.vertices[size_t(face[k + 1])] * scale);
      }
      glEnd();
    } else {
      glBegin(GL_LINE_LOOP);
      normal(p.normals[f]);
      for (int i : face) vertex(offset + p.vertices[size_t(i)] * scale);
      glEnd();
    }
  }
}

const double kPhi = (1.0 + std::sqrt(5.0)) / 2.0;

const Polyhedron& tetrahedron() {
  static const Polyhedron p = [] {
    // Radius 1, one vertex on +z.
    const double a = std::sqrt(8.0) / 3.0, b = std::sqrt(2.0) / 3.0, c = std::sqrt(6.0) / 3.0, d = 1.0 / 3.0;
    return buildPolyhedron({{0, 0, 1}, {a, 0, -d}, {-b, c, -d}, {-b, -c, -d}});
  }();
  return p;
}

const Polyhedron& octahedron() {
  static const Polyhedron p = [] {
    return buildPolyhedron({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}});
  }();
  return p;
}

std::vector<V3> icosahedronVertices() {
  std::vector<V3> v;
  for (int s = 0; s < 4; ++s) {
    const double a = (s & 1) ? -1.0 : 1.0, b = (s & 2) ? -kPhi : kPhi;
    v.push_back(normalize({0, a, b}));
    v.push_back(normalize({a, b, 0}));
    v.push_back(normalize({b, 0, a}));
  }
  return v;
}

std::vector<V3> dodecahedronVertices() {
  // Radius sqrt(3), as GLUT's.
  std::vector<V3> v;
  for (int s = 0; s < 8; ++s) v.push_back({(s & 1) ? -1.0 : 1.0, (s & 2) ? -1.0 : 1.0, (s & 4) ? -1.0 : 1.0});
  const double p = kPhi, q = 1.0 / kPhi;
  for (int s = 0; s < 4; ++s) {
    const double a = (s & 1) ? -q : q, b = (s & 2) ? -p : p;
    v.push_back({0, a, b});
    v.push_back({a, b, 0});
    v.push_back({b, 0, a});
  }
  return v;
}

const Polyhedron& icosahedron() {
  static const Polyhedron p = buildPolyhedron(icosahedronVertices());
  return p;
}

const Polyhedron& dodecahedron() {
  static const Polyhedron p = buildPolyhedron(dodecahedronVertices());
  return p;
}

const Polyhedron& rhombicDodecahedron() {
  static const Polyhedron p = [] {
    // Vertices on the axes (radius 1) and at (+-1/2, +-1/2, +-1/2), turned
    // 45 degrees about z, as GLUT's.
    const double c = std::sqrt(0.5);
    auto turn = [c](V3 a) { return V3{c * (a.x - a.y), c * (a.x + a.y), a.z}; };
    std::vector<V3> v = {{0, 0, 1}, {0, 0, -1}};
    for (V3 a : std::vector<V3>{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}}) v.push_back(turn(a));
    for (int s = 0; s < 8; ++s) v.push_back(turn({(s & 1) ? -0.5 : 0.5, (s & 2) ? -0.5 : 0.5, (s & 4) ? -0.5 : 0.5}));
    return buildPolyhedron(v);
  }();
  return p;
}

const Polyhedron& cube() {
  static const Polyhedron p = [] {
    std::vector<V3> v;
    for (int s = 0; s < 8; ++s) v.push_back({(s & 1) ? -0.5 : 0.5, (s & 2) ? -0.5 : 0.5, (s & 4) ? -0.5 : 0.5});
    return buildPolyhedron(v);
  }();
  return p;
}

void drawCube(double size, bool solid) {
  const Polyhedron& c = cube();
  for (size_t f = 0; f < c.faces.size(); ++f) {
    glBegin(solid ? GL_QUADS : GL_LINE_LOOP);
    normal(c.normals[f]);
    for (int i : c.faces[f]) vertex(c.vertices[size_t(i)] * size);
    glEnd();
  }
}

void sponge(int levels, V3 offset, double scale, bool solid) {
  if (levels <= 0) {
    drawPolyhedron(tetrahedron(), solid, offset, scale);
    return;
  }
  scale /= 2.0;
  for (V3 v : tetrahedron().vertices) sponge(levels - 1, offset + v * scale, scale, solid);
}

// ------------------------------------------------------------ round shapes
struct Ring {
  std::vector<double> c, s;
};

Ring circle(int slices) {
  Ring r;
  for (int j = 0; j <= slices; ++j) {
    const double a = 2.0 * kPi * double(j % slices) / double(slices);
    r.c.push_back(std::cos(a));
    r.s.push_back(std::sin(a));
  }
  return r;
}

void drawSphere(double radius, int slices, int stacks, bool solid) {
  if (slices < 2 || stacks < 2) return;
  const Ring ring = circle(slices);
  std::vector<double> st, ct;  // sin/cos of the polar angle per stack boundary
  for (int i = 0; i <= stacks; ++i) {
    const double t = kPi * double(i) / double(stacks);
    st.push_back(i == stacks ? 0.0 : std::sin(t));
    ct.push_back(i == 0 ? 1.0 : i == stacks ? -1.0 : std::cos(t));
  }
  auto point = [&](int i, int j) { return V3{ring.c[size_t(j)] * st[size_t(i)], ring.s[size_t(j)] * st[size_t(i)], ct[size_t(i)]}; };
  if (solid) {
    // North cap, bands, south cap.
    glBegin(GL_TRIANGLE_FAN);
    normal({0, 0, 1});
    vertex({0, 0, radius});
    for (int j = 0; j <= slices; ++j) {
      V3 n = point(1, j);
      normal(n);
      vertex(n * radius);
    }
    glEnd();
    for (int i = 1; i + 1 < stacks; ++i) {
      glBegin(GL_TRIANGLE_STRIP);
      for (int j = 0; j <= slices; ++j) {
        V3 a = point(i, j), b = point(i + 1, j);
        normal(a);
        vertex(a * radius);
        normal(b);
        vertex(b * radius);
      }
      glEnd();
    }
    glBegin(GL_TRIANGLE_FAN);
    normal({0, 0, -1});
    vertex({0, 0, -radius});
    for (int j = slices; j >= 0; --j) {
      V3 n = point(stacks - 1, j);
      normal(n);
      vertex(n * radius);
    }
    glEnd();
  } else {
    for (int i = 1; i < stacks; ++i) {  // latitude circles
      glBegin(GL_LINE_LOOP);
      for (int j = 0; j < slices; ++j) {
        V3 n = point(i, j);
        normal(n);
        vertex(n * radius);
      }
      glEnd();
    }
    for (int j = 0; j < slices; ++j) {  // meridians
      glBegin(GL_LINE_STRIP);
      for (int i = 0; i <= stacks; ++i) {
        V3 n = point(i, j);
        normal(n);
        vertex(n * radius);
      }
      glEnd();
    }
  }
}

// Cone (base radius b at z = 0, apex at z = h) and cylinder (radius r, z in [0, h]).
void drawConeOrCylinder(double base, double top, double height, int slices, int stacks, bool solid) {
  if (slices < 2 || stacks < 1) return;
  const Ring ring = circle(slices);
  // Side normal: perpendicular to the slant.
  const double slant = std::sqrt(height * height + (base - top) * (base - top));
  const double nz = slant > 0 ? (base - top) / slant : 0.0;
  const double nr = slant > 0 ? height / slant : 1.0;
  auto radiusAt = [&](int i) { return base + (top - base) * double(i) / double(stacks); };
  auto zAt = [&](int i) { return height * double(i) / double(stacks); };
  if (solid) {
    // Bottom cap, facing -z.
    glBegin(GL_TRIANGLE_FAN);
    normal({0, 0, -1});
    vertex({0, 0, 0});
    for (int j = slices; j >= 0; --j) vertex({ring.c[size_t(j)] * base, ring.s[size_t(j)] * base, 0});
    glEnd();
    for (int i = 0; i < stacks; ++i) {
      const double r0 = radiusAt(i), r1 = radiusAt(i + 1), z0 = zAt(i), z1 = zAt(i + 1);
      glBegin(GL_TRIANGLE_STRIP);
      for (int j = 0; j <= slices; ++j) {
        const double c = ring.c[size_t(j)], s = ring.s[size_t(j)];
        normal({c * nr, s * nr, nz});
        vertex({c * r1, s * r1, z1});
        vertex({c * r0, s * r0, z0});
      }
      glEnd();
    }
    if (top > 0) {
      glBegin(GL_TRIANGLE_FAN);
      normal({0, 0, 1});
      vertex({0, 0, height});
      for (int j = 0; j <= slices; ++j) vertex({ring.c[size_t(j)] * top, ring.s[size_t(j)] * top, height});
      glEnd();
    }
  } else {
    for (int i = 0; i <= stacks; ++i) {  // rings (the apex ring of a cone is a point: skipped)
      const double r = radiusAt(i), z = zAt(i);
      if (r <= 0) continue;
      glBegin(GL_LINE_LOOP);
      for (int j = 0; j < slices; ++j) {
        const double c = ring.c[size_t(j)], s = ring.s[size_t(j)];
        normal({c * nr, s * nr, nz});
        vertex({c * r, s * r, z});
      }
      glEnd();
    }
    glBegin(GL_LINES);  // slant / side lines
    for (int j = 0; j < slices; ++j) {
      const double c = ring.c[size_t(j)], s = ring.s[size_t(j)];
      normal({c * nr, s * nr, nz});
      vertex({c * base, s * base, 0});
      vertex({c * top, s * top, height});
    }
    glEnd();
  }
}

void drawTorus(double inner, double outer, int sides, int rings, bool solid) {
  if (sides < 3 || rings < 3) return;
  const Ring around = circle(rings);  // angle about the z axis
  const Ring tube = circle(sides);    // angle about the tube
  auto point = [&](int i, int j, V3* n) {
    const double ct = around.c[size_t(i)], st = around.s[size_t(i)], cp = tube.c[size_t(j)], sp = tube.s[size_t(j)];
    *n = {cp * ct, cp * st, sp};
    const double r = outer + inner * cp;
    return V3{r * ct, r * st, inner * sp};
  };
  V3 n;
  if (solid) {
    for (int i = 0; i < rings; ++i) {
      glBegin(GL_TRIANGLE_STRIP);
      for (int j = 0; j <= sides; ++j) {
        V3 a = point(i, j, &n);
        normal(n);
        vertex(a);
        V3 b = point(i + 1, j, &n);
        normal(n);
        vertex(b);
      }
      glEnd();
    }
  } else {
    for (int i = 0; i < rings; ++i) {
      glBegin(GL_LINE_LOOP);
      for (int j = 0; j < sides; ++j) {
        V3 a = point(i, j, &n);
        normal(n);
        vertex(a);
      }
      glEnd();
    }
    for (int j = 0; j < sides; ++j) {
      glBegin(GL_LINE_LOOP);
      for (int i = 0; i < rings; ++i) {
        V3 a = point(i, j, &n);
        normal(n);
        vertex(a);
      }
      glEnd();
    }
  }
}

}  // namespace

extern "C" {

void glutSolidCube(double size) { drawCube(size, true); }
void glutWireCube(double size) { drawCube(size, false); }
void glutSolidSphere(double radius, GLint slices, GLint stacks) { drawSphere(radius, slices, stacks, true); }
void glutWireSphere(double radius, GLint slices, GLint stacks) { drawSphere(radius, slices, stacks, false); }
void glutSolidCone(double base, double height, GLint slices, GLint stacks) {
  drawConeOrCylinder(base, 0.0, height, slices, stacks, true);
}
void glutWireCone(double base, double height, GLint slices, GLint stacks) {
  drawConeOrCylinder(base, 0.0, height, slices, stacks, false);
}
void glutSolidCylinder(double radius, double height, GLint slices, GLint stacks) {
  drawConeOrCylinder(radius, radius, height, slices, stacks, true);
}
void glutWireCylinder(double radius, double height, GLint slices, GLint stacks) {
  drawConeOrCylinder(radius, radius, height, slices, stacks, false);
}
void glutSolidTorus(double inner, double outer, GLint sides, GLint rings) { drawTorus(inner, outer, sides, rings, true); }
void glutWireTorus(double inner, double outer, GLint sides, GLint rings) { drawTorus(inner, outer, sides, rings, false); }
void glutSolidTetrahedron(void) { drawPolyhedron(tetrahedron(), true); }
void glutWireTetrahedron(void) { drawPolyhedron(tetrahedron(), false); }
void glutSolidOctahedron(void) { drawPolyhedron(octahedron(), true); }
void glutWireOctahedron(void) { drawPolyhedron(octahedron(), false); }
void glutSolidIcosahedron(void) { drawPolyhedron(icosahedron(), true); }
void glutWireIcosahedron(void) { drawPolyhedron(icosahedron(), false); }
void glutSolidDodecahedron(void) { drawPolyhedron(dodecahedron(), true); }
void glutWireDodecahedron(void) { drawPolyhedron(dodecahedron(), false); }
void glutSolidRhombicDodecahedron(void) { drawPolyhedron(rhombicDodecahedron(), true); }
void glutWireRhombicDodecahedron(void) { drawPolyhedron(rhombicDodecahedron(), false); }
void glutSolidSierpinskiSponge(int levels, double offset[3], double scale) {
  sponge(levels, offset ? V3{offset[0], offset[1], offset[2]} : V3{0, 0, 0}, scale, true);
}
void glutWireSierpinskiSponge(int levels, double offset[3], double scale) {
  sponge(levels, offset ? V3{offset[0], offset[1], offset[2]} : V3{0, 0, 0}, scale, false);
}
void glutSolidTeapot(double size) { fglut::drawTeapot(size, true, 0); }
void glutWireTeapot(double size) { fglut::drawTeapot(size, false, 0); }
void glutSolidTeacup(double size) { fglut::drawTeapot(size, true, 1); }
void glutWireTeacup(double size) { fglut::drawTeapot(size, false, 1); }
void glutSolidTeaspoon(double size) { fglut::drawTeapot(size, true, 2); }
void glutWireTeaspoon(double size) { fglut::drawTeapot(size, false, 2); }

}  // extern "C"
