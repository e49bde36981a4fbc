// The benchmark scenes (see research/reference-measurements.md "Scenes"), written
// as ordinary GL 1.x calls over the GlApi table. Meshes are generated once, in
// double precision, and stored as floats, so every implementation receives
// exactly the same vertices; only the GL calls are timed.
#include "scenes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

namespace fgl::bench {
namespace {

using diff::GlApi;

// ---------------------------------------------------------------- helpers

void clearFrame(GlApi& gl) {
  // Background (51,51,77) with alpha 0, as in the reference measurements.
  gl.glClearColor(51.0f / 255.0f, 51.0f / 255.0f, 77.0f / 255.0f, 0.0f);
  gl.glClearDepth(1.0);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void projectionFrustum(GlApi& gl, double halfWidthAtNear, double zNear, double zFar) {
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glFrustum(-halfWidthAtNear, halfWidthAtNear, -halfWidthAtNear, halfWidthAtNear, zNear, zFar);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
}

void light4(GlApi& gl, GLenum light, GLenum pname, float a, float b, float c, float d) {
  const float v[4] = {a, b, c, d};
  gl.glLightfv(light, pname, v);
}

void material4(GlApi& gl, GLenum face, GLenum pname, float a, float b, float c, float d) {
  const float v[4] = {a, b, c, d};
  gl.glMaterialfv(face, pname, v);
}

// ---------------------------------------------------------------- meshes

// An octahedron subdivided `levels` times, vertices pushed onto the unit sphere
// (so each vertex is also its normal). 8 * 4^levels triangles, CCW from outside.
struct SphereMesh {
  std::vector<float> xyz;        // 3 floats per unique vertex
  std::vector<uint32_t> tris;    // 3 indices per triangle
  std::vector<uint32_t> noCap;   // the triangles left after removing the +z cap
  std::vector<GLuint> drawIndices;
};

SphereMesh buildSphere(int levels) {
  std::vector<std::array<double, 3>> v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<std::array<uint32_t, 3>> f;
  for (int sx = 0; sx < 2; ++sx)
    for (int sy = 0; sy < 2; ++sy)
      for (int sz = 0; sz < 2; ++sz) {
        const uint32_t a = uint32_t(sx), b = uint32_t(2 + sy), c = uint32_t(4 + sz);
        const int sign = (sx ? -1 : 1) * (sy ? -1 : 1) * (sz ? -1 : 1);
        if (sign > 0) f.push_back({a, b, c});
        else f.push_back({a, c, b});
      }
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t i, uint32_t j) {
      const std::pair<uint32_t, uint32_t> key = {std::min(i, j), std::max(i, j)};
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      std::array<double, 3> m = {v[i][0] + v[j][0], v[i][1] + v[j][1], v[i][2] + v[j][2]};
      const double len = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
      for (double& c : m) c /= len;
      v.push_back(m);
      const uint32_t index = uint32_t(v.size() - 1);
      mid.emplace(key, index);
      return index;
    };
    std::vector<std::array<uint32_t, 3>> next;
    next.reserve(f.size() * 4);
    for (const auto& t : f) {
      const uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({ab, t[1], bc});
      next.push_back({ca, bc, t[2]});
      next.push_back({ab, bc, ca});
    }
    f = std::move(next);
  }
  SphereMesh m;
  for (const auto& p : v)
    for (double c : p) m.xyz.push_back(float(c));
  for (const auto& t : f) {
    m.tris.insert(m.tris.end(), t.begin(), t.end());
    // The +z cap: triangles whose centroid lies above z = 0.549 (1,776 of 8,192, as in the
    // reference measurements: 6,416 triangles remain).
    const double cz = (v[t[0]][2] + v[t[1]][2] + v[t[2]][2]) / 3;
    if (cz <= 0.549) m.noCap.insert(m.noCap.end(), t.begin(), t.end());
  }
  m.drawIndices.assign(m.tris.begin(), m.tris.end());
  return m;
}

const SphereMesh& sphere() {
  static const SphereMesh m = buildSphere(5);
  return m;
}

void drawSphereImmediate(GlApi& gl, const SphereMesh& m, const std::vector<uint32_t>& tris) {
  gl.glBegin(GL_TRIANGLES);
  for (uint32_t i : tris) {
    const float* p = &m.xyz[3 * size_t(i)];
    gl.glNormal3f(p[0], p[1], p[2]);
    gl.glVertex3f(p[0], p[1], p[2]);
  }
  gl.glEnd();
}

// A torus of kMajor x kMinor cells, two triangles per cell.
constexpr int kTorusMajor = 500, kTorusMinor = 200;

struct TorusMesh {
  std::vector<float> pos, nrm;  // 3 floats per grid vertex, kMajor * kMinor of them
};

const TorusMesh& torus() {
  static const TorusMesh t = [] {
    TorusMesh m;
    const double R = 1.0, r = 0.38;
    for (int i = 0; i < kTorusMajor; ++i)
      for (int j = 0; j < kTorusMinor; ++j) {
        const double u = 2 * M_PI * i / kTorusMajor, w = 2 * M_PI * j / kTorusMinor;
        const double cu = std::cos(u), su = std::sin(u), cw = std::cos(w), sw = std::sin(w);
        m.pos.insert(m.pos.end(), {float((R + r * cw) * cu), float((R + r * cw) * su), float(r * sw)});
        m.nrm.insert(m.nrm.end(), {float(cw * cu), float(cw * su), float(sw)});
      }
    return m;
  }();
  return t;
}

// The unlit strip grid: kStripCols x kStripRows cells over the 512x512 window,
// vertices jittered by a fraction of a pixel, one colour per vertex.
constexpr int kStripCols = 128, kStripRows = 64;

struct StripGrid {
  std::vector<float> xy, rgba;  // per grid vertex, (kStripCols+1) * (kStripRows+1)
};

const StripGrid& stripGrid() {
  static const StripGrid g = [] {
    StripGrid s;
    for (int i = 0; i <= kStripRows; ++i)
      for (int j = 0; j <= kStripCols; ++j) {
        const double x = j * double(kWidth) / kStripCols, y = i * double(kHeight) / kStripRows;
        const bool border = i == 0 || j == 0 || i == kStripRows || j == kStripCols;
        const double jx = border ? 0 : 0.37 * std::sin(12.9898 * i + 78.233 * j);
        const double jy = border ? 0 : 0.37 * std::cos(39.3468 * i + 11.135 * j);
        s.xy.insert(s.xy.end(), {float(x + jx), float(y + jy)});
        s.rgba.insert(s.rgba.end(), {float(0.5 + 0.5 * std::sin(0.031 * x + 0.017 * y)),
                                     float(0.5 + 0.5 * std::cos(0.023 * y - 0.011 * x)), float((x + y) / 1024.0),
                                     1.0f});
      }
    return s;
  }();
  return g;
}

// ---------------------------------------------------------------- scenes

void cubes540(GlApi& gl) {
  clearFrame(gl);
  projectionFrustum(gl, 0.5, 1, 100);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LESS);
  gl.glShadeModel(GL_FLAT);
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_LIGHT0);
  gl.glTranslatef(0, 0, -33);
  gl.glRotatef(15, 1, 0, 0);
  gl.glRotatef(-20, 0, 1, 0);
  light4(gl, GL_LIGHT0, GL_POSITION, 0.4f, 1.0f, 0.7f, 0.0f);  // directional, world space
  light4(gl, GL_LIGHT0, GL_DIFFUSE, 1, 1, 1, 1);
  light4(gl, GL_LIGHT0, GL_AMBIENT, 0.1f, 0.1f, 0.1f, 1);
  static const float face[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  int n = 0;
  for (int z = 0; z < 5; ++z)
    for (int y = 0; y < 9; ++y)
      for (int x = 0; x < 12; ++x, ++n) {
        const float dif[4] = {0.25f + 0.07f * float(x % 11), 0.2f + 0.09f * float(y % 9), 0.3f + 0.15f * float(z), 1};
        const float amb[4] = {dif[0] * 0.3f, dif[1] * 0.3f, dif[2] * 0.3f, 1};
        gl.glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, amb);
        gl.glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
        gl.glPushMatrix();
        gl.glTranslatef(2.0f * (float(x) - 5.5f), 2.0f * (float(y) - 4.0f), 2.0f * (float(z) - 2.0f));
        gl.glRotatef(float((n * 37) % 360), std::sin(float(n)), std::cos(float(n)), 0.5f);
        gl.glBegin(GL_QUADS);
        for (const auto& nrm : face) {
          // Two axes spanning the face, ordered so the quad is CCW seen from outside.
          const int k = nrm[0] != 0 ? 0 : nrm[1] != 0 ? 1 : 2;
          const float s = nrm[k];
          float a[3] = {0, 0, 0}, b[3] = {0, 0, 0};
          a[(k + 1) % 3] = 0.5f;
          b[(k + 2) % 3] = 0.5f;
          gl.glNormal3f(nrm[0], nrm[1], nrm[2]);
          const float c[3] = {nrm[0] * 0.5f, nrm[1] * 0.5f, nrm[2] * 0.5f};
          const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
          for (const auto& q : corners) {
            const float u = q[0] * s, w = q[1];  // s < 0 flips the winding for the negative faces
            gl.glVertex3f(c[0] + u * a[0] + w * b[0], c[1] + u * a[1] + w * b[1], c[2] + u * a[2] + w * b[2]);
          }
        }
        gl.glEnd();
        gl.glPopMatrix();
      }
}

void sphereSetup(GlApi& gl) {
  clearFrame(gl);
  projectionFrustum(gl, 0.5, 1, 10);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LESS);
  gl.glShadeModel(GL_SMOOTH);
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, 2, 2, 1, 1);  // eye space point light
  light4(gl, GL_LIGHT0, GL_DIFFUSE, 1, 1, 1, 1);
  light4(gl, GL_LIGHT0, GL_SPECULAR, 1, 1, 1, 1);
  material4(gl, GL_FRONT_AND_BACK, GL_AMBIENT, 0.2f, 0.1f, 0.1f, 1);
  material4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.35f, 0.2f, 1);
  material4(gl, GL_FRONT_AND_BACK, GL_SPECULAR, 1, 1, 1, 1);
  gl.glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 50);
  gl.glTranslatef(0, 0, -2.7f);
  gl.glRotatef(20, 1, 1, 0);
}

void sphereSmooth(GlApi& gl) {
  sphereSetup(gl);
  drawSphereImmediate(gl, sphere(), sphere().tris);
}

void sphereElements(GlApi& gl) {
  sphereSetup(gl);
  const SphereMesh& m = sphere();
  gl.glVertexPointer(3, GL_FLOAT, 0, m.xyz.data());
  gl.glNormalPointer(GL_FLOAT, 0, m.xyz.data());
  gl.glEnableClientState(GL_VERTEX_ARRAY);
  gl.glEnableClientState(GL_NORMAL_ARRAY);
  gl.glDrawElements(GL_TRIANGLES, GLsizei(m.drawIndices.size()), GL_UNSIGNED_INT, m.drawIndices.data());
  gl.glDisableClientState(GL_NORMAL_ARRAY);
  gl.glDisableClientState(GL_VERTEX_ARRAY);
}

void spotAttn(GlApi& gl) {
  clearFrame(gl);
  // A 50 degree vertical field of view, aspect 1.
  projectionFrustum(gl, std::tan(25.0 * M_PI / 180.0), 1, 20);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LESS);
  gl.glShadeModel(GL_SMOOTH);
  gl.glEnable(GL_LIGHTING);
  gl.glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  gl.glTranslatef(0, -0.3f, -4.5f);
  gl.glRotatef(-60, 1, 0, 0);
  // Spot light over the plane.
  gl.glEnable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, 0.6f, 0.4f, 1.8f, 1);
  const float dir[3] = {-0.3f, -0.2f, -1};
  gl.glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
  gl.glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30);
  gl.glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 20);
  light4(gl, GL_LIGHT0, GL_DIFFUSE, 1, 0.9f, 0.7f, 1);
  light4(gl, GL_LIGHT0, GL_SPECULAR, 1, 1, 1, 1);
  // Attenuated point light.
  gl.glEnable(GL_LIGHT1);
  light4(gl, GL_LIGHT1, GL_POSITION, -1.2f, -0.8f, 1.0f, 1);
  light4(gl, GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.5f, 1.0f, 1);
  light4(gl, GL_LIGHT1, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
  gl.glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1.0f);
  gl.glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
  gl.glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.01f);
  material4(gl, GL_FRONT_AND_BACK, GL_AMBIENT, 0.1f, 0.1f, 0.1f, 1);
  material4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1);
  material4(gl, GL_FRONT_AND_BACK, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
  gl.glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
  constexpr int kCells = 64;
  constexpr float kHalf = 2.5f;
  for (int i = 0; i < kCells; ++i) {
    const float y0 = -kHalf + 2 * kHalf * float(i) / kCells, y1 = -kHalf + 2 * kHalf * float(i + 1) / kCells;
    gl.glBegin(GL_TRIANGLE_STRIP);
    for (int j = 0; j <= kCells; ++j) {
      const float x = -kHalf + 2 * kHalf * float(j) / kCells;
      gl.glNormal3f(0, 0, 1);
      gl.glVertex3f(x, y1, 0);
      gl.glNormal3f(0, 0, 1);
      gl.glVertex3f(x, y0, 0);
    }
    gl.glEnd();
  }
}

void manyLights(GlApi& gl) {
  clearFrame(gl);
  projectionFrustum(gl, 0.5, 1, 10);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LESS);
  gl.glShadeModel(GL_SMOOTH);
  gl.glEnable(GL_LIGHTING);
  gl.glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  for (int i = 0; i < 8; ++i) gl.glEnable(GL_LIGHT0 + GLenum(i));
  // L0..L3 in eye space.
  light4(gl, GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);  // directional
  light4(gl, GL_LIGHT0, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1);
  light4(gl, GL_LIGHT0, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1);
  light4(gl, GL_LIGHT1, GL_POSITION, 1, 0.5f, 0.2f, 0);  // directional
  light4(gl, GL_LIGHT1, GL_DIFFUSE, 0.5f, 0.1f, 0.1f, 1);
  light4(gl, GL_LIGHT1, GL_SPECULAR, 0.6f, 0.2f, 0.2f, 1);
  light4(gl, GL_LIGHT2, GL_POSITION, -0.6f, 0.8f, 0.3f, 0);  // directional
  light4(gl, GL_LIGHT2, GL_DIFFUSE, 0.1f, 0.4f, 0.1f, 1);
  light4(gl, GL_LIGHT2, GL_SPECULAR, 0.2f, 0.5f, 0.2f, 1);
  light4(gl, GL_LIGHT3, GL_POSITION, 0, -1.5f, -1.5f, 1);  // point, attenuated
  light4(gl, GL_LIGHT3, GL_DIFFUSE, 0.2f, 0.2f, 0.8f, 1);
  light4(gl, GL_LIGHT3, GL_SPECULAR, 0.3f, 0.3f, 0.9f, 1);
  gl.glLightf(GL_LIGHT3, GL_CONSTANT_ATTENUATION, 0.5f);
  gl.glLightf(GL_LIGHT3, GL_LINEAR_ATTENUATION, 0.2f);
  gl.glLightf(GL_LIGHT3, GL_QUADRATIC_ATTENUATION, 0.05f);
  // L4..L7 in object space.
  gl.glTranslatef(0, 0, -3);
  gl.glRotatef(-25, 1, 0, 0);
  gl.glRotatef(30, 0, 1, 0);
  light4(gl, GL_LIGHT4, GL_POSITION, 0, 0, 0, 1);  // point, inside the sphere
  light4(gl, GL_LIGHT4, GL_DIFFUSE, 0.9f, 0.7f, 0.2f, 1);
  light4(gl, GL_LIGHT4, GL_SPECULAR, 0.5f, 0.5f, 0.2f, 1);
  gl.glLightf(GL_LIGHT4, GL_CONSTANT_ATTENUATION, 1.0f);
  gl.glLightf(GL_LIGHT4, GL_LINEAR_ATTENUATION, 0.5f);
  gl.glLightf(GL_LIGHT4, GL_QUADRATIC_ATTENUATION, 0.5f);
  light4(gl, GL_LIGHT5, GL_POSITION, 1.5f, 1.5f, 1.5f, 1);  // point, attenuated
  light4(gl, GL_LIGHT5, GL_DIFFUSE, 0.6f, 0.6f, 0.6f, 1);
  light4(gl, GL_LIGHT5, GL_SPECULAR, 1, 1, 1, 1);
  gl.glLightf(GL_LIGHT5, GL_LINEAR_ATTENUATION, 0.3f);
  light4(gl, GL_LIGHT6, GL_POSITION, 0, 2, 2, 1);  // spot
  const float dir6[3] = {0, -1, -1};
  gl.glLightfv(GL_LIGHT6, GL_SPOT_DIRECTION, dir6);
  gl.glLightf(GL_LIGHT6, GL_SPOT_CUTOFF, 40);
  gl.glLightf(GL_LIGHT6, GL_SPOT_EXPONENT, 10);
  light4(gl, GL_LIGHT6, GL_DIFFUSE, 0.7f, 0.3f, 0.7f, 1);
  light4(gl, GL_LIGHT6, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1);
  light4(gl, GL_LIGHT7, GL_POSITION, -2, 0, 1, 1);  // spot, attenuated
  const float dir7[3] = {1, 0, -0.5f};
  gl.glLightfv(GL_LIGHT7, GL_SPOT_DIRECTION, dir7);
  gl.glLightf(GL_LIGHT7, GL_SPOT_CUTOFF, 25);
  gl.glLightf(GL_LIGHT7, GL_SPOT_EXPONENT, 30);
  gl.glLightf(GL_LIGHT7, GL_LINEAR_ATTENUATION, 0.2f);
  light4(gl, GL_LIGHT7, GL_DIFFUSE, 0.2f, 0.8f, 0.8f, 1);
  light4(gl, GL_LIGHT7, GL_SPECULAR, 0.4f, 0.8f, 0.8f, 1);
  material4(gl, GL_FRONT, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1);
  material4(gl, GL_FRONT, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1);
  material4(gl, GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1);
  gl.glMaterialf(GL_FRONT, GL_SHININESS, 40);
  material4(gl, GL_BACK, GL_AMBIENT, 0.1f, 0.05f, 0.05f, 1);
  material4(gl, GL_BACK, GL_DIFFUSE, 0.9f, 0.4f, 0.2f, 1);
  material4(gl, GL_BACK, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1);
  gl.glMaterialf(GL_BACK, GL_SHININESS, 10);
  drawSphereImmediate(gl, sphere(), sphere().noCap);
}

void fillHeavy(GlApi& gl) {
  clearFrame(gl);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LESS);
  gl.glShadeModel(GL_SMOOTH);
  gl.glEnable(GL_NORMALIZE);
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, 0.3f, 0.4f, 1, 0);
  light4(gl, GL_LIGHT0, GL_DIFFUSE, 1, 1, 1, 1);
  light4(gl, GL_LIGHT0, GL_SPECULAR, 1, 1, 1, 1);
  material4(gl, GL_FRONT_AND_BACK, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1);
  gl.glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
  constexpr float e = 1.05f;
  static const float corner[4][2] = {{-e, -e}, {e, -e}, {e, e}, {-e, e}};
  for (int q = 0; q < 10; ++q) {
    const float z = 0.9f - 0.2f * float(q);  // far to near: every fragment passes GL_LESS
    material4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.3f + 0.07f * float(q), 0.8f - 0.05f * float(q),
              0.2f + 0.06f * float(q % 4), 1);
    gl.glBegin(GL_QUADS);
    for (int c = 0; c < 4; ++c) {
      // Unnormalised per-corner normals (GL_NORMALIZE is on).
      gl.glNormal3f(0.8f * corner[c][0], 0.8f * corner[c][1] * (q % 2 ? -1.0f : 1.0f), 2.0f);
      gl.glVertex3f(corner[c][0], corner[c][1], z);
    }
    gl.glEnd();
  }
}

void tinyTris(GlApi& gl) {
  clearFrame(gl);
  projectionFrustum(gl, 0.5, 1, 20);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LESS);
  gl.glShadeModel(GL_SMOOTH);
  gl.glEnable(GL_LIGHTING);
  gl.glEnable(GL_LIGHT0);
  light4(gl, GL_LIGHT0, GL_POSITION, 0.5f, 0.8f, 1, 0);
  light4(gl, GL_LIGHT0, GL_DIFFUSE, 1, 1, 1, 1);
  light4(gl, GL_LIGHT0, GL_SPECULAR, 1, 1, 1, 1);
  material4(gl, GL_FRONT_AND_BACK, GL_AMBIENT, 0.15f, 0.15f, 0.1f, 1);
  material4(gl, GL_FRONT_AND_BACK, GL_DIFFUSE, 0.6f, 0.7f, 0.3f, 1);
  material4(gl, GL_FRONT_AND_BACK, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1);
  gl.glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
  gl.glTranslatef(0, 0, -3.4f);
  gl.glRotatef(-55, 1, 0, 0);
  gl.glRotatef(10, 0, 0, 1);
  const TorusMesh& t = torus();
  auto vertex = [&](int i, int j) {
    const size_t k = 3 * (size_t(i % kTorusMajor) * kTorusMinor + size_t(j % kTorusMinor));
    gl.glNormal3f(t.nrm[k], t.nrm[k + 1], t.nrm[k + 2]);
    gl.glVertex3f(t.pos[k], t.pos[k + 1], t.pos[k + 2]);
  };
  gl.glBegin(GL_TRIANGLES);
  for (int i = 0; i < kTorusMajor; ++i)
    for (int j = 0; j < kTorusMinor; ++j) {
      vertex(i, j);
      vertex(i + 1, j);
      vertex(i + 1, j + 1);
      vertex(i, j);
      vertex(i + 1, j + 1);
      vertex(i, j + 1);
    }
  gl.glEnd();
}

void stripUnlit(GlApi& gl) {
  clearFrame(gl);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glOrtho(0, kWidth, 0, kHeight, -1, 1);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  gl.glDisable(GL_LIGHTING);
  gl.glDisable(GL_DEPTH_TEST);
  gl.glShadeModel(GL_SMOOTH);
  const StripGrid& g = stripGrid();
  auto vertex = [&](int i, int j) {
    const size_t k = size_t(i) * (kStripCols + 1) + size_t(j);
    gl.glColor4f(g.rgba[4 * k], g.rgba[4 * k + 1], g.rgba[4 * k + 2], g.rgba[4 * k + 3]);
    gl.glVertex3f(g.xy[2 * k], g.xy[2 * k + 1], 0);
  };
  for (int i = 0; i < kStripRows; ++i) {
    gl.glBegin(GL_TRIANGLE_STRIP);
    for (int j = 0; j <= kStripCols; ++j) {
      vertex(i + 1, j);
      vertex(i, j);
    }
    gl.glEnd();
  }
}

void clearOnly(GlApi& gl) { clearFrame(gl); }

}  // namespace

const std::vector<Scene>& scenes() {
  static const std::vector<Scene> all = [] {
    const long sphereTris = long(sphere().tris.size() / 3), capTris = long(sphere().noCap.size() / 3);
    const long torusTris = 2L * kTorusMajor * kTorusMinor;
    return std::vector<Scene>{
        {"cubes540", "540 rotated unit cubes, GL_QUADS, 1 directional light, per-cube material, flat, depth test",
         cubes540, 540L * 24, 540L * 12},
        {"sphere_smooth", "level-5 octahedron sphere, GL_TRIANGLES immediate, eye-space point light, specular 50, smooth",
         sphereSmooth, 3 * sphereTris, sphereTris},
        {"sphere_elements", "sphere_smooth as vertex arrays, one glDrawElements(GL_TRIANGLES, GL_UNSIGNED_INT)",
         sphereElements, 3 * sphereTris, sphereTris},
        {"spot_attn", "64x64-quad tilted plane (strips), spot light + attenuated point light, local viewer", spotAttn,
         64L * 130, 64L * 128},
        {"many_lights", "sphere minus +z cap, 8 lights (dir/point/spot, eye+object space), two-side, separate specular",
         manyLights, 3 * capTris, capTris},
        {"fill_heavy", "10 clipped full-screen GL_QUADS far to near (overdraw 10), 1 light, GL_NORMALIZE", fillHeavy,
         40, 20},
        {"tiny_tris", "torus 500x200 = 200,000 GL_TRIANGLES immediate, 1 directional light, specular 30", tinyTris,
         3 * torusTris, torusTris},
        {"strip_unlit", "128x64-cell unlit smooth GL_TRIANGLE_STRIP rows, per-vertex colour, jittered vertices",
         stripUnlit, long(kStripRows) * 2 * (kStripCols + 1), long(kStripRows) * 2 * kStripCols},
        {"clear_only", "glClear + glFinish only: the fixed per-frame cost", clearOnly, 0, 0},
    };
  }();
  return all;
}

}  // namespace fgl::bench
