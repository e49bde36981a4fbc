// Shared harness of the differential tests: the same scene on Mesa (llvmpipe)
// and on fixedgl, loaded side by side, compared bit for bit (colour and depth).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>

#include "gl_api.hpp"

namespace fgl::diff {

struct Apis {
  GlApi mesa, fixed;
  bool ok = false;
  std::string error;
  Apis() {
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    if (!mesa.load(mesaOsmesaPath())) {
      error = mesa.error;
      return;
    }
    if (!fixed.load(fixedglOsmesaPath())) {
      error = fixed.error;
      return;
    }
    ok = true;
  }
};

inline Apis& apis() {
  static Apis a;
  return a;
}

using Scene = std::function<void(GlApi&)>;

struct Diff {
  size_t colorPixels = 0, depthPixels = 0, drawn = 0;
  int maxDelta = 0;
  int firstX = -1, firstY = -1;
};

struct Frame {
  std::basic_string<unsigned char> color;
  std::basic_string<GLuint> depth;
};

inline Frame renderScene(GlApi& gl, const Scene& scene, int w, int h) {
  Surface s(gl, w, h);
  scene(gl);
  return Frame{s.readColor(), s.readDepth()};
}

inline Diff compareFrames(const Frame& m, const Frame& f, int w, int h) {
  Diff d;
  const auto &cm = m.color, &cf = f.color;
  for (int i = 0; i < w * h; ++i) {
    bool differs = false;
    for (int c = 0; c < 4; ++c) {
      const int delta = std::abs(int(cm[size_t(4 * i + c)]) - int(cf[size_t(4 * i + c)]));
      if (delta) differs = true;
      d.maxDelta = std::max(d.maxDelta, delta);
    }
    if (differs) {
      if (std::getenv("FGL_DIFF_VERBOSE") && d.colorPixels < 8)
        std::fprintf(stderr, "  (%d,%d) first %d %d %d %d second %d %d %d %d\n", i % w, i / w, cm[size_t(4 * i)],
                     cm[size_t(4 * i + 1)], cm[size_t(4 * i + 2)], cm[size_t(4 * i + 3)], cf[size_t(4 * i)],
                     cf[size_t(4 * i + 1)], cf[size_t(4 * i + 2)], cf[size_t(4 * i + 3)]);
      ++d.colorPixels;
      if (d.firstX < 0) {
        d.firstX = i % w;
        d.firstY = i / w;
      }
    }
    if (m.depth[size_t(i)] != f.depth[size_t(i)]) ++d.depthPixels;
    if (cm[size_t(4 * i)] != 0 || cm[size_t(4 * i + 1)] != 0 || cm[size_t(4 * i + 2)] != 0) ++d.drawn;
  }
  return d;
}

// The same scene on Mesa (llvmpipe) and on fixedgl.
inline Diff compareScene(const Scene& scene, int w = 64, int h = 64) {
  Apis& a = apis();
  const Frame m = renderScene(a.mesa, scene, w, h);
  const Frame f = renderScene(a.fixed, scene, w, h);
  return compareFrames(m, f, w, h);
}

// The same scene on fixedgl with its specialised kernels and with the generic ones.
inline Diff compareKernels(const Scene& scene, int w = 64, int h = 64) {
  Apis& a = apis();
  const Frame specialised = renderScene(a.fixed, scene, w, h);
  setenv("FIXEDGL_KERNELS", "generic", 1);
  const Frame generic = renderScene(a.fixed, scene, w, h);
  unsetenv("FIXEDGL_KERNELS");
  return compareFrames(specialised, generic, w, h);
}

#define EXPECT_IDENTICAL(diff, what)                                                                     \
  EXPECT_EQ((diff).colorPixels, 0u) << what << ": max delta " << (diff).maxDelta << ", first at ("       \
                                    << (diff).firstX << "," << (diff).firstY << ")";                     \
  EXPECT_EQ((diff).depthPixels, 0u) << what

class Differential : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!apis().ok) GTEST_SKIP() << "cannot load both OSMesa libraries: " << apis().error;
  }
};

inline float uni(std::mt19937& r, float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(r); }
inline int pick(std::mt19937& r, int n) { return std::uniform_int_distribution<int>(0, n - 1)(r); }

inline void perspectiveSetup(GlApi& gl) {
  gl.glClearColor(0, 0, 0, 0);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  gl.glFrustum(-1, 1, -1, 1, 2, 10);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
}

inline void sphere(GlApi& gl, int slices, int stacks, float radius) {
  for (int i = 0; i < stacks; ++i) {
    const double t0 = M_PI * i / stacks - M_PI / 2, t1 = M_PI * (i + 1) / stacks - M_PI / 2;
    gl.glBegin(GL_TRIANGLE_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const double p = 2 * M_PI * j / slices;
      const float x0 = float(cos(t0) * cos(p)), y0 = float(sin(t0)), z0 = float(cos(t0) * sin(p));
      const float x1 = float(cos(t1) * cos(p)), y1 = float(sin(t1)), z1 = float(cos(t1) * sin(p));
      gl.glNormal3f(x1, y1, z1);
      gl.glVertex3f(radius * x1, radius * y1, radius * z1);
      gl.glNormal3f(x0, y0, z0);
      gl.glVertex3f(radius * x0, radius * y0, radius * z0);
    }
    gl.glEnd();
  }
}

// A random but valid lighting configuration, applied identically to both sides.
struct LightingConfig {
  uint32_t seed;
  void apply(GlApi& gl) const {
    std::mt19937 r(seed);
    gl.glEnable(GL_LIGHTING);
    const int lights = 1 + pick(r, 4);
    for (int i = 0; i < lights; ++i) {
      const GLenum L = GL_LIGHT0 + GLenum(pick(r, 8));
      gl.glEnable(L);
      const float amb[4] = {uni(r, 0, 0.3f), uni(r, 0, 0.3f), uni(r, 0, 0.3f), 1};
      const float dif[4] = {uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), 1};
      const float spe[4] = {uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), 1};
      gl.glLightfv(L, GL_AMBIENT, amb);
      gl.glLightfv(L, GL_DIFFUSE, dif);
      gl.glLightfv(L, GL_SPECULAR, spe);
      const bool positional = pick(r, 2);
      const float pos[4] = {uni(r, -3, 3), uni(r, -3, 3), uni(r, -1, 4), positional ? uni(r, 0.5f, 2) : 0.0f};
      gl.glLightfv(L, GL_POSITION, pos);
      if (pick(r, 3) == 0) {
        const float dir[3] = {-pos[0] + uni(r, -1, 1), -pos[1] + uni(r, -1, 1), -pos[2] - 4 + uni(r, -1, 1)};
        gl.glLightfv(L, GL_SPOT_DIRECTION, dir);
        gl.glLightf(L, GL_SPOT_CUTOFF, uni(r, 10, 90));
        gl.glLightf(L, GL_SPOT_EXPONENT, uni(r, 0, 128));
      }
      if (pick(r, 3) == 0) {
        gl.glLightf(L, GL_CONSTANT_ATTENUATION, uni(r, 0.2f, 2));
        gl.glLightf(L, GL_LINEAR_ATTENUATION, uni(r, 0, 0.5f));
        gl.glLightf(L, GL_QUADRATIC_ATTENUATION, uni(r, 0, 0.2f));
      }
    }
    for (GLenum face : {GL_FRONT, GL_BACK}) {
      const float a[4] = {uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1)};
      const float d[4] = {uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1)};
      const float s[4] = {uni(r, 0, 1), uni(r, 0, 1), uni(r, 0, 1), 1};
      const float e[4] = {uni(r, 0, 0.3f), uni(r, 0, 0.3f), uni(r, 0, 0.3f), 1};
      gl.glMaterialfv(face, GL_AMBIENT, a);
      gl.glMaterialfv(face, GL_DIFFUSE, d);
      gl.glMaterialfv(face, GL_SPECULAR, s);
      gl.glMaterialfv(face, GL_EMISSION, e);
      gl.glMaterialf(face, GL_SHININESS, pick(r, 4) == 0 ? 0.0f : uni(r, 1, 128));
    }
    const float ambient[4] = {uni(r, 0, 0.4f), uni(r, 0, 0.4f), uni(r, 0, 0.4f), 1};
    gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    gl.glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, pick(r, 2));
    gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, pick(r, 2));
    gl.glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, pick(r, 2) ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    if (pick(r, 3) == 0) {
      static const GLenum modes[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE};
      static const GLenum faces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
      gl.glColorMaterial(faces[pick(r, 3)], modes[pick(r, 5)]);
      gl.glEnable(GL_COLOR_MATERIAL);
    }
    const int n = pick(r, 3);
    if (n == 1) gl.glEnable(GL_NORMALIZE);
    if (n == 2) gl.glEnable(GL_RESCALE_NORMAL);
    if (pick(r, 2)) gl.glShadeModel(GL_FLAT);
  }
};

}  // namespace fgl::diff
