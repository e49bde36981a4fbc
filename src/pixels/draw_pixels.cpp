#include "pixels/draw_pixels.hpp"

#include <algorithm>
#include <cmath>

#include "clip/clipper.hpp"
#include "raster/shade.hpp"
#include "raster/triangle_setup.hpp"
#include "transform/viewport.hpp"

namespace fgl::pix {
namespace {

constexpr int kS = raster::kTex0, kT = raster::kTex0 + 1;

raster::SetupVertex toSetup(const ProcessedVertex& p) {
  raster::SetupVertex s;
  s.x = p.window[0];
  s.y = p.window[1];
  s.z = p.window[2];
  s.invW = p.window[3];
  s.v[kS] = p.texCoord[0];
  s.v[kT] = p.texCoord[1];
  return s;
}

float evalPlane(const raster::Plane& p, int px, int py) {
  return std::fma(p.dady, static_cast<float>(py), std::fma(p.dadx, static_cast<float>(px), p.a0));
}

// Nearest texel along one axis: llvmpipe's clamp-to-edge wrap truncates s * size and clamps.
int texelIndex(float coord, int size) {
  const float scaled = coord * static_cast<float>(size);
  int i = scaled >= 2147483520.0f ? INT32_MAX : scaled <= -2147483648.0f || std::isnan(scaled) ? INT32_MIN
                                                                                                   : static_cast<int>(scaled);
  return std::clamp(i, 0, size - 1);
}

void visitTriangle(const raster::SetupVertex& a, const raster::SetupVertex& b, const raster::SetupVertex& c,
                   const ImageQuad& q, const FragmentState& fs, const QuadPixelVisitor& visit) {
  raster::TriangleState ts;
  ts.numVaryings = kT + 1;
  ts.perspectiveMask = (1u << kS) | (1u << kT);
  raster::RasterPrim prim;
  if (!raster::setupTriangle(a, b, c, ts, prim)) return;
  const int x0 = std::max(prim.xmin, fs.xmin), x1 = std::min(prim.xmax, fs.xmax);
  const int y0 = std::max(prim.ymin, fs.ymin), y1 = std::min(prim.ymax, fs.ymax);
  for (int py = y0; py <= y1; ++py)
    for (int px = x0; px <= x1; ++px) {
      bool inside = true;
      for (int e = 0; e < prim.numEdges && inside; ++e) inside = prim.edges[size_t(e)].at(px, py) > 0;
      if (!inside) continue;
      const float invW = 1.0f / evalPlane(prim.w, px, py);
      const float s = evalPlane(prim.planes[kS], px, py) * invW;
      const float t = evalPlane(prim.planes[kT], px, py) * invW;
      visit(px, py, texelIndex(s, q.width), texelIndex(t, q.height), prim);
    }
}

// A run of pixels of one row that take the same texel, drawn as one constant primitive.
struct Run {
  int py = 0, x0 = 0, x1 = -1, texel = -1;
  const raster::RasterPrim* prim = nullptr;
  bool active() const { return x1 >= x0; }
};

template <class Flush>
void extendRun(Run& run, int px, int py, int texel, const raster::RasterPrim& prim, Flush&& flush) {
  if (run.active() && run.py == py && run.x1 + 1 == px && run.texel == texel && run.prim == &prim) {
    run.x1 = px;
    return;
  }
  if (run.active()) flush(run);
  run = Run{py, px, px, texel, &prim};
}

raster::RasterPrim constantPrim(const Run& run, float z) {
  raster::RasterPrim p;
  p.numEdges = 0;
  p.frontFacing = true;
  p.xmin = run.x0;
  p.xmax = run.x1;
  p.ymin = p.ymax = run.py;
  p.z = raster::Plane{z, 0.0f, 0.0f};
  p.w = raster::Plane{1.0f, 0.0f, 0.0f};
  p.perspectiveMask = 0;
  return p;
}

}  // namespace

void rasteriseImageQuad(const ImageQuad& q, const Framebuffer& fb, const FragmentState& fs,
                        const QuadPixelVisitor& visit) {
  if (q.width <= 0 || q.height <= 0 || fs.drawsNothing()) return;
  const float fbW = static_cast<float>(fb.width), fbH = static_cast<float>(fb.height);
  // The corners in window units, then to clip space as the reference computes them.
  const float x0 = static_cast<float>(q.x), x1 = static_cast<float>(q.x) + static_cast<float>(q.width) * q.zoomX;
  const float y0 = static_cast<float>(q.y), y1 = static_cast<float>(q.y) + static_cast<float>(q.height) * q.zoomY;
  const float cx0 = x0 / fbW * 2.0f - 1.0f, cx1 = x1 / fbW * 2.0f - 1.0f;
  const float cy0 = y0 / fbH * 2.0f - 1.0f, cy1 = y1 / fbH * 2.0f - 1.0f;
  const float cz = q.z * 2.0f - 1.0f;
  const float tTop = q.invertTex ? 1.0f : 0.0f, tBot = q.invertTex ? 0.0f : 1.0f;
  ViewportTransform vp;  // the framebuffer-sized, y-inverting viewport of the reference's quad
  vp.sx = fbW * 0.5f;
  vp.tx = 0.5f * fbW;
  vp.sy = fbH * -0.5f;
  vp.ty = 0.5f * fbH;
  vp.sz = 0.5f;
  vp.tz = 0.5f;
  // Lower-left, lower-right, upper-right, upper-left as the reference orders them (s, t per corner).
  const float corners[4][4] = {{cx0, cy1, 0.0f, tBot}, {cx1, cy1, 1.0f, tBot}, {cx1, cy0, 1.0f, tTop},
                               {cx0, cy0, 0.0f, tTop}};
  std::array<ProcessedVertex, 4> v{};
  const std::array<std::array<float, 4>, kMaxUserPlanes> noPlanes{};
  uint32_t anyClip = 0;
  for (size_t k = 0; k < 4; ++k) {
    ProcessedVertex& pv = v[k];
    pv.clip[0] = corners[k][0];
    pv.clip[1] = corners[k][1];
    pv.clip[2] = cz;
    pv.clip[3] = 1.0f;
    vp.applyFused(pv.clip, pv.window);
    pv.clipMask = computeClipMask(pv.clip, noPlanes, 0);
    pv.texCoord[0] = corners[k][2];
    pv.texCoord[1] = corners[k][3];
    pv.texCoord[2] = 0.0f;
    pv.texCoord[3] = 1.0f;
    pv.edgeFlag = true;
    anyClip |= pv.clipMask;
  }
  // A triangle fan: (0, 1, 2), (0, 2, 3), the provoking vertex last.
  const int tris[2][3] = {{0, 1, 2}, {0, 2, 3}};
  if (anyClip == 0) {
    for (const auto& t : tris)
      visitTriangle(toSetup(v[size_t(t[0])]), toSetup(v[size_t(t[1])]), toSetup(v[size_t(t[2])]), q, fs, visit);
    return;
  }
  Clipper clipper;
  clipper.configure(vp, noPlanes, 0, false);
  const bool edges[3] = {true, true, true};
  for (const auto& t : tris)
    clipper.clipTriangle(v[size_t(t[0])], v[size_t(t[1])], v[size_t(t[2])], edges, [&](const ClipTriangle& ct) {
      visitTriangle(toSetup(*ct.v[0]), toSetup(*ct.v[1]), toSetup(*ct.v[2]), q, fs, visit);
    });
}

void drawColorImage(const ImageQuad& q, const std::vector<float>& texels, const FragmentState& fsIn,
                    const Vec4& texCoord, Framebuffer& fb, bool specialised) {
  FragmentState fs = fsIn;
  fs.colorSum = false;  // the quad carries no secondary colour
  Run run;
  auto flush = [&](const Run& r) {
    raster::RasterPrim p = constantPrim(r, 0.0f);
    p.z = r.prim->z;  // constant over the quad, as set up
    const float* c = &texels[size_t(r.texel) * 4];
    for (size_t k = 0; k < 4; ++k) p.planes[k] = raster::Plane{c[k], 0.0f, 0.0f};
    for (size_t k = 0; k < 4; ++k) p.planes[raster::kTex0 + k] = raster::Plane{texCoord[k], 0.0f, 0.0f};
    p.numVaryings = fs.sampler ? raster::kTex0 + 4 : 4;
    if (fs.fog) p.numVaryings = raster::kVaryingCount;  // fog coordinate 0: the quad does not provide one
    raster::shadePrimitive(p, fs, fb, specialised);
  };
  rasteriseImageQuad(q, fb, fs, [&](int px, int py, int i, int j, const raster::RasterPrim& prim) {
    extendRun(run, px, py, j * q.width + i, prim, flush);
  });
  if (run.active()) flush(run);
}

void drawDepthImage(const ImageQuad& q, const std::vector<float>& depth, const FragmentState& fsIn, const Vec4& color,
                    Framebuffer& fb, bool specialised) {
  FragmentState fs = fsIn;
  fs.colorSum = false;
  fs.sampler = nullptr;  // the reference's depth-drawing shader is its own: no texturing or fog
  fs.fog = false;
  Run run;
  auto flush = [&](const Run& r) {
    raster::RasterPrim p = constantPrim(r, std::clamp(depth[size_t(r.texel)], 0.0f, 1.0f));
    for (size_t k = 0; k < 4; ++k) p.planes[k] = raster::Plane{color[k], 0.0f, 0.0f};
    p.numVaryings = 4;
    raster::shadePrimitive(p, fs, fb, specialised);
  };
  rasteriseImageQuad(q, fb, fs, [&](int px, int py, int i, int j, const raster::RasterPrim& prim) {
    extendRun(run, px, py, j * q.width + i, prim, flush);
  });
  if (run.active()) flush(run);
}

void drawStencilImage(const ImageQuad& q, const std::vector<uint32_t>& stencil, const FragmentState& fs,
                      uint32_t writeMask, Framebuffer& fb) {
  if (!fb.hasStencil) return;
  const uint32_t mask = (writeMask & 0xffu) << 24;
  rasteriseImageQuad(q, fb, fs, [&](int px, int py, int i, int j, const raster::RasterPrim&) {
    uint32_t* p = fb.depthAt(px, fb.height - 1 - py);
    const uint32_t s = (stencil[size_t(j) * size_t(q.width) + size_t(i)] & 0xffu) << 24;
    *p = (*p & ~mask) | (s & mask);
  });
}

namespace {

float requantise(float v, int bits, bool isSigned) {
  if (isSigned) {
    const float maxv = static_cast<float>((1 << (bits - 1)) - 1);
    const float q = static_cast<float>(std::lrint(std::clamp(v, -1.0f, 1.0f) * maxv));
    return std::max(q * (1.0f / maxv), -1.0f);
  }
  const float maxv = static_cast<float>((1u << bits) - 1u);
  return static_cast<float>(std::lrint(std::clamp(v, 0.0f, 1.0f) * maxv)) * (1.0f / maxv);
}

}  // namespace

bool colorTexelsFromImage(int width, int height, GLenum format, GLenum type, const void* data,
                          const PixelStoreModes& unpack, const PixelTransferState& transfer, std::vector<float>& texels,
                          GLenum* error) {
  // The texture is stored without the transfer operations (the shader applies them);
  // colour indices still go through the I_TO_* maps, without shift and offset.
  PixelTransferState plain;
  plain.maps = transfer.maps;
  if (format == GL_COLOR_INDEX) {
    // The reference reads the indices as one run of width * height from the first pixel,
    // ignoring the row padding and row length.
    PixelStoreModes run = unpack;
    run.rowLength = 0;
    run.skipRows = 0;
    const auto* start = static_cast<const uint8_t*>(data);
    if (start && unpack.skipRows > 0) start += size_t(unpack.skipRows) * rowStride(width, format, type, unpack);
    if (!unpackColor(width * height, 1, format, type, start, run, plain, texels, error)) return false;
    for (float& v : texels) v = requantise(v, 8, false);
    return true;
  }
  if (!unpackColor(width, height, format, type, data, unpack, plain, texels, error)) return false;
  if (type == GL_UNSIGNED_SHORT_5_6_5 || type == GL_UNSIGNED_SHORT_5_6_5_REV || type == GL_UNSIGNED_SHORT_5_5_5_1 ||
      type == GL_UNSIGNED_SHORT_1_5_5_5_REV) {
    // The sampler widens 5- and 6-bit fields to 8 bits by bit replication.
    const bool is565 = type == GL_UNSIGNED_SHORT_5_6_5 || type == GL_UNSIGNED_SHORT_5_6_5_REV;
    for (size_t p = 0; p < texels.size(); p += 4)
      for (size_t c = 0; c < 3; ++c) {
        const int bits = is565 && c == 1 ? 6 : 5;
        const uint32_t x = static_cast<uint32_t>(std::lrint(texels[p + c] * float((1u << bits) - 1u)));
        const uint32_t wide = (x << (8 - bits)) | (x >> (2 * bits - 8));
        texels[p + c] = static_cast<float>(wide) * (1.0f / 255.0f);
      }
  } else if (type == GL_UNSIGNED_INT) {
    for (float& v : texels) v = requantise(v, 16, false);  // an RGBA16 texture
  } else if (type == GL_INT) {
    for (float& v : texels) v = requantise(v, 16, true);  // RGBA16_SNORM
  }
  return true;
}

bool depthTexelsFromImage(int width, int height, GLenum type, const void* data, const PixelStoreModes& unpack,
                          const PixelTransferState& transfer, std::vector<float>& depth) {
  std::vector<double> raw;
  if (!unpackRawValues(width, height, GL_DEPTH_COMPONENT, type, data, unpack, raw)) return false;
  depth.resize(raw.size());
  const bool scaleBias = transfer.depthScale != 1.0f || transfer.depthBias != 0.0f;
  for (size_t k = 0; k < raw.size(); ++k) {
    const double r = raw[k];
    // The reference's legacy depth conversions to float.
    float f;
    bool clampNeeded = false;
    switch (type) {
      case GL_UNSIGNED_BYTE: f = static_cast<float>(r) / 255.0f; break;
      case GL_BYTE: f = (2.0f * static_cast<float>(r) + 1.0f) * (1.0f / 255.0f); clampNeeded = true; break;
      case GL_UNSIGNED_SHORT: f = static_cast<float>(r) * (1.0f / 65535.0f); break;
      case GL_SHORT: f = (2.0f * static_cast<float>(r) + 1.0f) * (1.0f / 65535.0f); clampNeeded = true; break;
      case GL_UNSIGNED_INT: f = static_cast<float>(r * (1.0f / 4294967295.0)); break;
      case GL_INT:
        f = static_cast<float>(static_cast<double>(2.0f * static_cast<float>(r) + 1.0f) * (1.0f / 4294967294.0));
        clampNeeded = true;
        break;
      default: f = static_cast<float>(r); clampNeeded = true; break;
    }
    if (scaleBias)
      f = std::clamp(f * transfer.depthScale + transfer.depthBias, 0.0f, 1.0f);
    else if (clampNeeded)
      f = std::clamp(f, 0.0f, 1.0f);
    // Stored in the texture format the type selects (a plain copy when the formats match and
    // no scale/bias applies), read back by the sampler as float.
    switch (type) {
      case GL_UNSIGNED_SHORT: {  // Z16
        const uint32_t z16 = scaleBias ? static_cast<uint16_t>(f * 65535.0f) : static_cast<uint32_t>(r);
        f = static_cast<float>(z16) * (1.0f / 65535.0f);
        break;
      }
      case GL_UNSIGNED_INT: {  // Z32_UNORM
        uint32_t z32 = static_cast<uint32_t>(r);
        if (scaleBias) {
          const double z = static_cast<double>(f) * 4294967295.0;
          z32 = z >= 4294967295.0 ? 0xffffffffu : static_cast<uint32_t>(z);
        }
        // llvmpipe keeps the top 23 bits: (z >> 9) / 2^23, rescaled by 2^23 / (2^23 - 1).
        f = static_cast<float>(z32 >> 9) * (1.0f / 8388608.0f) * static_cast<float>(8388608.0 / 8388607.0);
        break;
      }
      case GL_FLOAT: case GL_HALF_FLOAT: break;  // Z32_FLOAT
      default:  // Z24X8
        f = static_cast<float>(static_cast<uint32_t>(f * 16777215.0f)) * (1.0f / 16777215.0f);
        break;
    }
    depth[k] = f;
  }
  return true;
}

bool stencilTexelsFromImage(int width, int height, GLenum type, const void* data, const PixelStoreModes& unpack,
                            const PixelTransferState& transfer, std::vector<uint32_t>& stencil) {
  std::vector<double> raw;
  if (!unpackRawValues(width, height, GL_STENCIL_INDEX, type, data, unpack, raw)) return false;
  stencil.resize(raw.size());
  PixelTransferState mapOnly;
  mapOnly.mapStencil = transfer.mapStencil;
  mapOnly.maps = transfer.maps;
  for (size_t k = 0; k < raw.size(); ++k) {
    const double r = raw[k];
    const int64_t v = std::isfinite(r) && std::fabs(r) < 9.2e18 ? static_cast<int64_t>(r) : 0;
    stencil[k] = transferStencil(v, mapOnly) & 0xffu;
  }
  return true;
}

void shaderColorTransfer(const PixelTransferState& t, std::vector<float>& texels, int width, int height) {
  const bool scaleBias = t.scaleBiasActive();
  if (!scaleBias && !t.mapColor) return;
  // The map texture: R and B indexed by s along a row, G and A by t down the columns,
  // entry k of a 256-texel axis taking map[k * size / 256], stored as unorm8.
  constexpr int kTex = 256;
  const std::vector<float> image = t.mapColor ? texels : std::vector<float>{};
  std::array<std::array<float, kTex>, 2> lut{};
  if (t.mapColor)
    for (size_t c = 0; c < 2; ++c) {
      const PixelMap& m = t.maps[size_t(kMapRtoR) + c];
      for (int k = 0; k < kTex; ++k) {
        const float v = m.values[size_t(k * m.size / kTex)];
        const float clamped = std::clamp(v, 0.0f, 1.0f);
        lut[c][size_t(k)] = static_cast<float>(std::lrint(clamped * 255.0f)) * (1.0f / 255.0f);
      }
    }
  for (size_t p = 0; p < texels.size(); p += 4) {
    float* c = &texels[p];
    if (scaleBias)
      for (size_t k = 0; k < 4; ++k) c[k] = c[k] * t.scale[k] + t.bias[k];
    if (t.mapColor) {
      // Two lookups: (r, g) then (b, a) as texture coordinates, nearest, clamp to edge.
      const int ir = texelIndex(c[0], kTex), ig = texelIndex(c[1], kTex);
      // The reference's second lookup names no texture, so it samples texture unit 0, the
      // image itself, at (b, a) and keeps that texel's red and green: the B and A maps are
      // never used.
      c[0] = lut[0][size_t(ir)];
      c[1] = lut[1][size_t(ig)];
      const float* second = &image[(size_t(texelIndex(c[3], height)) * size_t(width) + size_t(texelIndex(c[2], width))) * 4];
      c[2] = second[0];
      c[3] = second[1];
    }
  }
}

}  // namespace fgl::pix
