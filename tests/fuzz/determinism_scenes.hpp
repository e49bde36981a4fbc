// Scenes for the determinism tests: each one sets every piece of state it
// uses (resetState), then draws through the gl* entry points of fixedgl's
// libGL. Together they reach lighting of every light kind, clipping, the
// unfilled and offset stages, blending, stencil, line stipple, points, vertex
// arrays, and hard values (NaN, Inf, w < 0, huge coordinates).
#pragma once

#include <GL/gl.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace fgldet {

struct Scene {
  const char* name;
  void (*draw)();
  // Unlit, exactly representable coordinates: every mode must draw the same bytes.
  bool modeIndependent;
  // No specular, spot or attenuation: default and spec modes use the same arithmetic.
  bool specMatchesDefault;
};

inline void resetState() {
  const GLenum caps[] = {GL_LIGHTING, GL_COLOR_MATERIAL, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_CULL_FACE,
                         GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_LINE_STIPPLE,
                         GL_SCISSOR_TEST, GL_DEPTH_TEST, GL_ALPHA_TEST, GL_BLEND, GL_STENCIL_TEST, GL_LINE_SMOOTH,
                         GL_POINT_SMOOTH};
  for (GLenum c : caps) glDisable(c);
  for (int i = 0; i < 8; ++i) glDisable(GL_LIGHT0 + static_cast<GLenum>(i));
  for (int i = 0; i < 6; ++i) glDisable(GL_CLIP_PLANE0 + static_cast<GLenum>(i));
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  glDisableClientState(GL_EDGE_FLAG_ARRAY);
  for (GLenum m : {GL_TEXTURE, GL_PROJECTION, GL_MODELVIEW}) {
    glMatrixMode(m);
    glLoadIdentity();
  }
  GLint vp[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vp);  // (queried only to exercise it)
  glShadeModel(GL_SMOOTH);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  glLineWidth(1);
  glPointSize(1);
  glLineStipple(1, 0xffff);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glBlendFunc(GL_ONE, GL_ZERO);
  glAlphaFunc(GL_ALWAYS, 0);
  glStencilFunc(GL_ALWAYS, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glStencilMask(0xff);
  glPolygonOffset(0, 0);
  glDepthRange(0, 1);
  const GLfloat ambient[4] = {0.2f, 0.2f, 0.2f, 1}, diffuse[4] = {0.8f, 0.8f, 0.8f, 1}, black[4] = {0, 0, 0, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, black);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
  glColor4f(1, 1, 1, 1);
  glNormal3f(0, 0, 1);
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClearDepth(1);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

// A lit sphere of triangle strips: directional + positional spot light,
// specular, local viewer, normalize, perspective.
inline void litSphere() {
  resetState();
  glMatrixMode(GL_PROJECTION);
  glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0, 0, -3);
  glRotatef(30, 1, 0.5f, 0);
  glScalef(1, 1.3f, 0.8f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  glEnable(GL_NORMALIZE);
  glEnable(GL_DEPTH_TEST);
  const GLfloat dir[4] = {0.3f, 0.5f, 1, 0}, pos[4] = {-1, 1, 2, 1}, spot[3] = {0.5f, -0.5f, -1};
  const GLfloat red[4] = {1, 0.3f, 0.2f, 1}, white[4] = {1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glLightfv(GL_LIGHT1, GL_POSITION, pos);
  glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, spot);
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 40);
  glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 8);
  glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.1f);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, red);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
  glMaterialfv(GL_FRONT, GL_SPECULAR, white);
  glMaterialf(GL_FRONT, GL_SHININESS, 40);
  const int stacks = 24, slices = 32;
  for (int i = 0; i < stacks; ++i) {
    const float a0 = 3.14159265f * (float(i) / stacks - 0.5f), a1 = 3.14159265f * (float(i + 1) / stacks - 0.5f);
    glBegin(GL_TRIANGLE_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const float b = 2 * 3.14159265f * float(j) / slices;
      for (float a : {a1, a0}) {
        const float x = std::cos(a) * std::cos(b), y = std::sin(a), z = std::cos(a) * std::sin(b);
        glNormal3f(x, y, z);
        glVertex3f(x, y, z);
      }
    }
    glEnd();
  }
  glFinish();
}

// Diffuse-only lighting with colour material, two-sided, flat and smooth quads.
inline void diffuseQuads() {
  resetState();
  glMatrixMode(GL_PROJECTION);
  glOrtho(-2, 2, -2, 2, -2, 2);
  glMatrixMode(GL_MODELVIEW);
  glRotatef(20, 0, 1, 0);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  const GLfloat dir[4] = {-0.4f, 0.3f, 1, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  for (int k = 0; k < 2; ++k) {
    glShadeModel(k ? GL_FLAT : GL_SMOOTH);
    glBegin(GL_QUADS);
    for (int i = 0; i < 6; ++i) {
      const float x = -1.8f + 0.6f * float(i), y = k ? 0.1f : -1.6f;
      glNormal3f(0.2f * float(i - 3), 0, 1);
      glColor3f(0.2f + 0.1f * float(i), 0.5f, 1 - 0.1f * float(i));
      glVertex2f(x, y);
      glColor3f(1, 0.2f, 0.1f * float(i));
      glVertex2f(x + 0.5f, y);
      glNormal3f(0, 0, -1);
      glVertex2f(x + 0.5f, y + 1.4f);
      glVertex2f(x + (i & 1 ? 0.1f : 0.0f), y + 1.5f);
    }
    glEnd();
  }
  glFinish();
}

// Unlit, exact coordinates: blending, alpha test, stipple, wide lines, points.
inline void linesAndPoints() {
  resetState();
  glMatrixMode(GL_PROJECTION);
  glOrtho(0, 64, 0, 64, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBegin(GL_TRIANGLES);
  glColor4f(1, 0, 0, 0.5f); glVertex2f(2, 2);
  glColor4f(0, 1, 0, 0.75f); glVertex2f(60, 8);
  glColor4f(0, 0, 1, 0.25f); glVertex2f(30, 60);
  glEnd();
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(2, 0xf0f3);
  glLineWidth(3);
  glBegin(GL_LINE_LOOP);
  glColor4f(1, 1, 0, 1);
  for (int i = 0; i < 7; ++i) glVertex2f(32 + 24 * std::cos(float(i)), 32 + 24 * std::sin(float(i)));
  glEnd();
  glDisable(GL_LINE_STIPPLE);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.3f);
  for (int s = 1; s <= 6; ++s) {
    glPointSize(float(s));
    glBegin(GL_POINTS);
    glColor4f(0.1f * float(s), 1, 1, 0.15f * float(s));
    glVertex2f(8.0f * float(s), 50.5f);
    glVertex2f(8.0f * float(s) + 0.5f, 12);
    glEnd();
  }
  glFinish();
}

// User clip planes, culling, polygon modes and offset, stencil counting.
inline void clipAndUnfilled() {
  resetState();
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 1, 5);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(0, 0, -2.5f);
  const GLdouble plane0[4] = {1, 0.3, 0, 0.2}, plane1[4] = {-0.2, 1, 0.1, 0.6};
  glClipPlane(GL_CLIP_PLANE0, plane0);
  glClipPlane(GL_CLIP_PLANE1, plane1);
  glEnable(GL_CLIP_PLANE0);
  glEnable(GL_CLIP_PLANE1);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_STENCIL_TEST);
  glStencilOp(GL_KEEP, GL_INCR, GL_INCR);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glPolygonMode(GL_BACK, GL_LINE);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonOffset(1, 2);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1);
  glVertex3f(0, 0, 0.5f);
  for (int i = 0; i <= 12; ++i) {
    glColor3f(float(i) / 12, 0.3f, 1 - float(i) / 12);
    glVertex3f(1.6f * std::cos(-float(i) * 0.5236f), 1.6f * std::sin(-float(i) * 0.5236f), -0.5f);
  }
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDisable(GL_CULL_FACE);
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i < 10; ++i) {
    glColor3f(0.1f * float(i), 1, 0.5f);
    glVertex3f(-2 + 0.45f * float(i), -0.4f, -1.5f + 0.2f * float(i));
    glVertex3f(-2 + 0.45f * float(i), 0.4f, -1.5f);
  }
  glEnd();
  glFinish();
}

// Vertex arrays: glDrawArrays, glDrawElements (every index type), interleaved arrays.
inline void arrays() {
  resetState();
  glMatrixMode(GL_PROJECTION);
  glOrtho(-1, 1, -1, 1, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  std::vector<float> xy, rgba;  // per call: scenes run on several threads at once
  xy.clear();
  rgba.clear();
  for (int i = 0; i < 40; ++i) {
    const float t = float(i) / 40.0f;
    xy.push_back(-0.9f + 1.8f * t);
    xy.push_back((i & 1) ? 0.5f : -0.2f - 0.3f * t);
    rgba.insert(rgba.end(), {t, 1 - t, 0.5f, 1});
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, xy.data());
  glColorPointer(4, GL_FLOAT, 0, rgba.data());
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 40);
  const GLubyte i8[] = {0, 5, 9, 12, 3, 30, 31, 39, 20};
  const GLushort i16[] = {1, 7, 22, 38, 15, 2, 33, 34, 35, 36, 37, 38};
  const GLuint i32[] = {39, 0, 20, 10, 30, 5};
  glDrawElements(GL_LINE_STRIP, 9, GL_UNSIGNED_BYTE, i8);
  glDrawElements(GL_QUADS, 12, GL_UNSIGNED_SHORT, i16);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, i32);
  static const GLfloat interleaved[] = {
      // C3F_V3F
      1, 0, 0, -0.8f, 0.6f, 0, 0, 1, 0, -0.2f, 0.9f, 0, 0, 0, 1, -0.5f, 0.2f, 0,
  };
  glInterleavedArrays(GL_C3F_V3F, 0, interleaved);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glFinish();
}

// Student-code values among ordinary geometry: NaN, Inf, w <= 0, 1e30,
// degenerate and sliver triangles; they must draw the same bytes every time.
inline void hardValues() {
  resetState();
  glEnable(GL_DEPTH_TEST);
  const float nan = std::nanf(""), inf = INFINITY;
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex3f(-0.9f, -0.9f, 0); glVertex3f(0.9f, -0.8f, 0.2f); glVertex3f(0, 0.9f, -0.3f);
  glColor3f(0, 1, 0); glVertex3f(nan, 0, 0); glVertex3f(0.5f, 0.5f, 0); glVertex3f(-0.5f, 0.5f, 0);
  glColor3f(0, 0, 1); glVertex4f(0.2f, 0.2f, 0, 0); glVertex4f(-0.3f, 0.6f, 0, 1); glVertex4f(0.7f, -0.7f, 0, -1);
  glColor3f(1, 1, 0); glVertex3f(1e30f, -1e30f, 0); glVertex3f(0.1f, 0.1f, 0); glVertex3f(-0.1f, 0.3f, 0);
  glColor3f(0, 1, 1); glVertex3f(-0.9f, 0.1f, 0.5f); glVertex3f(0.9f, 0.1000001f, 0.5f); glVertex3f(0, 0.1f, 0.5f);
  glColor3f(1, 0, 1); glVertex3f(inf, 0, 0); glVertex3f(-inf, 0.5f, 0); glVertex3f(0, -inf, 0);
  glEnd();
  glColor3f(nan, 0.5f, inf);
  glBegin(GL_LINES);
  glVertex2f(-1, -1); glVertex2f(1, 1);
  glVertex2f(nan, 0); glVertex2f(0.5f, 0);
  glEnd();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glNormal3f(0, 0, 0);
  glBegin(GL_QUADS);
  glVertex2f(-0.95f, 0.6f); glVertex2f(-0.6f, 0.6f); glVertex2f(-0.6f, 0.95f); glVertex2f(-0.95f, 0.95f);
  glEnd();
  glFinish();
}

// 100 000 triangles around one point, additive blending (every pixel exactly once).
inline void bigFan() {
  resetState();
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glColor4f(0.25f, 0.125f, 0.0625f, 1);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2f(0.01f, -0.02f);
  const int n = 100000;
  for (int i = 0; i <= n; ++i) {
    const double a = 2 * 3.14159265358979 * double(i % n) / n;
    glVertex2f(static_cast<float>(0.9 * std::cos(a)), static_cast<float>(0.9 * std::sin(a)));
  }
  glEnd();
  glFinish();
}

inline const std::vector<Scene>& scenes() {
  static const std::vector<Scene> all = {
      {"lit_sphere", litSphere, false, false},
      {"diffuse_quads", diffuseQuads, false, true},
      {"lines_points", linesAndPoints, true, true},
      {"clip_unfilled", clipAndUnfilled, false, true},
      {"arrays", arrays, false, true},
      {"hard_values", hardValues, false, false},
      {"big_fan", bigFan, false, true},
  };
  return all;
}

// FNV-1a, for the cross-process comparison.
inline uint64_t fnv1a(const uint8_t* p, size_t n, uint64_t h = 1469598103934665603ull) {
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

}  // namespace fgldet
