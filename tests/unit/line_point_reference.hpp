// Test-only helpers for line_point_test.cpp: an OSMesa (Mesa llvmpipe) canvas that
// renders a small immediate-mode scene, and a software "painter" that evaluates
// RasterPrims exactly as the reference's per-pixel stage does, so the two images
// can be compared bit for bit.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "raster/raster_prim.hpp"

namespace line_point_test {

using fgl::raster::Plane;
using fgl::raster::RasterPrim;
using fgl::raster::SetupVertex;

constexpr int kWidth = 128;  // powers of two: window <-> NDC conversions are exact
constexpr int kHeight = 64;

// One rendered image in gallium orientation (row 0 at the top).
struct Image {
  struct Pixel {
    bool covered = false;
    std::array<float, 4> rgba{};
    uint32_t depth = 0xffffff;
  };
  std::vector<Pixel> pixels = std::vector<Pixel>(kWidth * kHeight);
  Pixel& at(int px, int py) { return pixels[static_cast<size_t>(py * kWidth + px)]; }
  const Pixel& at(int px, int py) const { return pixels[static_cast<size_t>(py * kWidth + px)]; }
};

// The reference's viewport transform for glViewport(0, 0, kWidth, kHeight) on a
// Y-down window-system buffer, depth range [0, 1].
struct Viewport {
  float sx = 0.5f * kWidth, tx = 0.5f * kWidth + 0.0f;
  float sy = -(0.5f * kHeight), ty = kHeight - (0.5f * kHeight + 0.0f);
  float sz = 0.5f, tz = 0.5f;
};

// A vertex as the test submits it: clip coordinates (identity matrices) and colour.
struct TestVertex {
  float cx = 0, cy = 0, cz = 0, cw = 1;
  std::array<float, 4> color{1, 1, 1, 1};
};

inline SetupVertex toSetupVertex(const TestVertex& t) {
  const Viewport vp;
  SetupVertex v;
  const float invW = 1.0f / t.cw;
  v.x = std::fma(t.cx * invW, vp.sx, vp.tx);
  v.y = std::fma(t.cy * invW, vp.sy, vp.ty);
  v.z = std::fma(t.cz * invW, vp.sz, vp.tz);
  v.invW = invW;
  for (size_t i = 0; i < 4; ++i) {
    v.v[fgl::raster::kColor0 + i] = std::fmax(std::fmin(t.color[i], 1.0f), 0.0f);
  }
  return v;
}

// Clip coordinates (w = cw) of the gallium window position (x, y).
inline TestVertex atWindow(float x, float y, float ndcZ = 0.0f, float cw = 1.0f) {
  const Viewport vp;
  TestVertex t;
  t.cx = ((x - vp.tx) / vp.sx) * cw;
  t.cy = ((y - vp.ty) / vp.sy) * cw;
  t.cz = ndcZ * cw;
  t.cw = cw;
  return t;
}

// What the reference's per-pixel stage does with a plane.
inline float evaluate(const Plane& p, int px, int py) {
  return std::fma(p.dady, static_cast<float>(py), std::fma(p.dadx, static_cast<float>(px), p.a0));
}

inline bool covers(const RasterPrim& prim, int px, int py) {
  for (int e = 0; e < prim.numEdges; ++e) {
    if (prim.edges[static_cast<size_t>(e)].at(px, py) <= 0) return false;
  }
  return true;
}

// Paints one primitive into `img` the way the reference's fragment path would for a
// pass-through colour, depth func GL_ALWAYS, float colour buffer.
inline void paint(const RasterPrim& prim, Image& img) {
  const int x0 = std::max(prim.xmin, 0), x1 = std::min(prim.xmax, kWidth - 1);
  const int y0 = std::max(prim.ymin, 0), y1 = std::min(prim.ymax, kHeight - 1);
  for (int py = y0; py <= y1; ++py) {
    for (int px = x0; px <= x1; ++px) {
      if (!covers(prim, px, py)) continue;
      Image::Pixel& pix = img.at(px, py);
      pix.covered = true;
      const float oneOverW = 1.0f / evaluate(prim.w, px, py);
      for (size_t c = 0; c < 4; ++c) {
        const size_t slot = fgl::raster::kColor0 + c;
        float value = evaluate(prim.planes[slot], px, py);
        if ((prim.perspectiveMask >> slot) & 1u) value = value * oneOverW;
        pix.rgba[c] = value;
      }
      float z = evaluate(prim.z, px, py) + prim.zOffset;
      z = std::fmin(std::fmax(z, 0.0f), 1.0f);
      pix.depth = static_cast<uint32_t>(std::nearbyint(z * 16777215.0f));
    }
  }
}

// An OSMesa RGBA context with a 24-bit depth buffer, rendering into a float or an
// unsigned byte colour buffer.
class OsMesaCanvas {
 public:
  explicit OsMesaCanvas(GLenum type) : type_(type) {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesaCreateContextExt failed");
    if (type == GL_FLOAT) {
      floats_.resize(kWidth * kHeight * 4);
    } else {
      bytes_.resize(kWidth * kHeight * 4);
    }
    makeCurrent();
    provokingVertex_ = reinterpret_cast<PFNGLPROVOKINGVERTEXPROC>(
        OSMesaGetProcAddress("glProvokingVertex"));
  }
  ~OsMesaCanvas() { OSMesaDestroyContext(ctx_); }
  OsMesaCanvas(const OsMesaCanvas&) = delete;
  OsMesaCanvas& operator=(const OsMesaCanvas&) = delete;

  void makeCurrent() {
    void* buffer = type_ == GL_FLOAT ? static_cast<void*>(floats_.data())
                                     : static_cast<void*>(bytes_.data());
    if (!OSMesaMakeCurrent(ctx_, buffer, type_, kWidth, kHeight)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }

  void setProvokingFirst(bool first) {
    if (provokingVertex_) {
      provokingVertex_(first ? GL_FIRST_VERTEX_CONVENTION : GL_LAST_VERTEX_CONVENTION);
    }
  }

  // Starts a frame with the state every test shares.
  void beginFrame() {
    makeCurrent();
    glViewport(0, 0, kWidth, kHeight);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }

  // Finishes rendering and returns the image in gallium orientation. Colour
  // coverage is "alpha != 0" (tests never draw alpha 0).
  Image read() {
    glFinish();
    GLint dw = 0, dh = 0, bytesPerValue = 0;
    void* depthData = nullptr;
    OSMesaGetDepthBuffer(ctx_, &dw, &dh, &bytesPerValue, &depthData);
    const auto* depth = static_cast<const uint32_t*>(depthData);
    Image img;
    for (int glRow = 0; glRow < kHeight; ++glRow) {
      const int py = kHeight - 1 - glRow;
      for (int px = 0; px < kWidth; ++px) {
        const size_t base = static_cast<size_t>(glRow * kWidth + px) * 4;
        Image::Pixel& pix = img.at(px, py);
        for (size_t c = 0; c < 4; ++c) {
          pix.rgba[c] = type_ == GL_FLOAT ? floats_[base + c]
                                          : static_cast<float>(bytes_[base + c]);
        }
        pix.covered = pix.rgba[3] != 0.0f;
        if (depth && bytesPerValue == 4) {
          pix.depth = depth[static_cast<size_t>(glRow * kWidth + px)] & 0xffffffu;
        }
      }
    }
    return img;
  }

  GLenum type() const { return type_; }

 private:
  GLenum type_;
  OSMesaContext ctx_ = nullptr;
  std::vector<float> floats_;
  std::vector<uint8_t> bytes_;
  PFNGLPROVOKINGVERTEXPROC provokingVertex_ = nullptr;
};

// Differences between a reference image and a model image.
struct ImageDiff {
  int coverage = 0;  // pixels covered in exactly one of the two
  int color = 0;     // commonly covered pixels whose colour bits differ
  int depth = 0;     // commonly covered pixels whose depth differs
  std::string firstProblem;
  bool clean() const { return coverage == 0 && color == 0 && depth == 0; }
};

// Converts a model image to what an RGBA8 buffer would hold: fsat, then
// round-to-nearest-even of c * 255.
inline Image toUnorm8(const Image& img) {
  Image out = img;
  for (auto& pix : out.pixels) {
    for (auto& c : pix.rgba) {
      const float sat = std::fmin(std::fmax(c, 0.0f), 1.0f);
      c = pix.covered ? std::nearbyint(sat * 255.0f) : 0.0f;
    }
  }
  return out;
}

inline ImageDiff compareImages(const Image& reference, const Image& model, bool checkDepth = true) {
  ImageDiff d;
  char buf[256];
  for (int py = 0; py < kHeight; ++py) {
    for (int px = 0; px < kWidth; ++px) {
      const auto& r = reference.at(px, py);
      const auto& m = model.at(px, py);
      if (r.covered != m.covered) {
        ++d.coverage;
        if (d.firstProblem.empty()) {
          std::snprintf(buf, sizeof buf, "coverage at gallium (%d,%d): reference %d model %d", px,
                        py, r.covered, m.covered);
          d.firstProblem = buf;
        }
        continue;
      }
      if (!r.covered) continue;
      bool colorDiffers = false;
      for (size_t c = 0; c < 4; ++c) {
        if (std::memcmp(&r.rgba[c], &m.rgba[c], sizeof(float)) != 0) colorDiffers = true;
      }
      if (colorDiffers) {
        ++d.color;
        if (d.firstProblem.empty()) {
          std::snprintf(buf, sizeof buf,
                        "colour at (%d,%d): reference %.9g %.9g %.9g %.9g model %.9g %.9g %.9g %.9g",
                        px, py, r.rgba[0], r.rgba[1], r.rgba[2], r.rgba[3], m.rgba[0], m.rgba[1],
                        m.rgba[2], m.rgba[3]);
          d.firstProblem = buf;
        }
      }
      if (checkDepth && r.depth != m.depth) {
        ++d.depth;
        if (d.firstProblem.empty()) {
          std::snprintf(buf, sizeof buf, "depth at (%d,%d): reference %06x model %06x", px, py,
                        r.depth, m.depth);
          d.firstProblem = buf;
        }
      }
    }
  }
  return d;
}

// Deterministic generator (splitmix64) so the random scenes are the same everywhere.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  float uniform(float lo, float hi) {
    const float unit = static_cast<float>(next() >> 40) * (1.0f / 16777216.0f);
    return lo + (hi - lo) * unit;
  }
  int range(int lo, int hi) {  // inclusive
    return lo + static_cast<int>(next() % static_cast<uint64_t>(hi - lo + 1));
  }

 private:
  uint64_t state_;
};

}  // namespace line_point_test
