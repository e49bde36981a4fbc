#include "primitive/assembly.hpp"

#include <algorithm>
#include <cstring>

#include "raster/point_setup.hpp"
#include "raster/shade.hpp"
#include "raster/triangle_setup.hpp"

namespace fgl {
namespace {

// The draw module splits linear draws into chunks of this many vertices and
// decides the path per chunk.
constexpr int kChunkVertices = 4096;

raster::SetupVertex toSetup(const ProcessedVertex& p, bool back) {
  raster::SetupVertex s;
  s.x = p.window[0];
  s.y = p.window[1];
  s.z = p.window[2];
  s.invW = p.window[3];
  const auto& colors = back ? p.back : p.front;
  std::memcpy(&s.v[raster::kColor0], colors[0], sizeof(float) * 4);
  std::memcpy(&s.v[raster::kColor1], colors[1], sizeof(float) * 4);
  std::memcpy(&s.v[raster::kTex0], p.texCoord, sizeof(float) * 4);
  return s;
}

int verticesPerPrimitive(GLenum mode) {
  switch (mode) {
    case GL_LINES: return 2;
    case GL_TRIANGLES: return 3;
    case GL_QUADS: return 4;
    default: return 1;
  }
}

}  // namespace

void PrimitiveAssembler::draw(GLenum mode, const ProcessedVertex* v, int count, bool indexed) {
  const bool independent = mode == GL_POINTS || mode == GL_LINES || mode == GL_TRIANGLES || mode == GL_QUADS;
  if (!independent || count <= kChunkVertices) {
    drawChunk(mode, v, count, indexed);
    return;
  }
  const int per = verticesPerPrimitive(mode);
  const int chunk = kChunkVertices - kChunkVertices % per;
  for (int start = 0; start < count; start += chunk) drawChunk(mode, v + start, std::min(chunk, count - start), indexed);
}

void PrimitiveAssembler::drawChunk(GLenum mode, const ProcessedVertex* v, int n, bool indexed) {
  uint32_t anyClip = 0;
  for (int i = 0; i < n; ++i) anyClip |= v[i].clipMask;
  const bool unfilled = d_.polygonModeFront != GL_FILL || d_.polygonModeBack != GL_FILL;
  pipeline_ = anyClip != 0 || unfilled || d_.lineStipple;

  switch (mode) {
    case GL_POINTS:
      for (int i = 0; i < n; ++i) point(v[i]);
      break;
    case GL_LINES:
      for (int i = 0; i + 1 < n; i += 2) line(v[i], v[i + 1], true);
      break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
      for (int i = 1; i < n; ++i) line(v[i - 1], v[i], i == 1);
      if (mode == GL_LINE_LOOP && n >= 2) line(v[n - 1], v[0], false);
      break;
    case GL_TRIANGLES:
      for (int i = 0; i + 2 < n; i += 3) {
        if (pipeline_)
          trianglePipeline(v[i], v[i + 1], v[i + 2], true, true, true);
        else
          triangleDirect(v[i], v[i + 1], v[i + 2]);
      }
      break;
    case GL_TRIANGLE_STRIP:
      for (int i = 2; i < n; ++i) {
        // The last vertex stays last (provoking); odd triangles swap the first two.
        const ProcessedVertex& a = (i & 1) ? v[i - 1] : v[i - 2];
        const ProcessedVertex& b = (i & 1) ? v[i - 2] : v[i - 1];
        if (pipeline_)
          trianglePipeline(a, b, v[i], true, true, true);
        else
          triangleDirect(a, b, v[i]);
      }
      break;
    case GL_TRIANGLE_FAN:
      for (int i = 2; i < n; ++i) {
        if (pipeline_)
          trianglePipeline(v[0], v[i - 1], v[i], true, true, true);
        else
          triangleDirect(v[0], v[i - 1], v[i]);
      }
      break;
    case GL_QUADS:
      for (int i = 0; i + 3 < n; i += 4) {
        const ProcessedVertex &a = v[i], &b = v[i + 1], &c = v[i + 2], &e = v[i + 3];
        if (pipeline_) {
          trianglePipeline(a, b, e, true, false, true);
          trianglePipeline(b, c, e, true, true, false);
        } else if (!d_.flatShade && !indexed) {
          // llvmpipe's own quad split for smooth, unclipped, non-indexed quads: diagonal a-c.
          triangleDirect(a, b, c);
          triangleDirect(a, c, e);
        } else {
          triangleDirect(a, b, e);
          triangleDirect(b, c, e);
        }
      }
      break;
    case GL_QUAD_STRIP:
      for (int i = 0; i + 3 < n; i += 2) {
        const ProcessedVertex &a = v[i], &b = v[i + 1], &c = v[i + 2], &e = v[i + 3];
        if (pipeline_) {
          trianglePipeline(c, a, e, true, false, true);
          trianglePipeline(a, b, e, true, true, false);
        } else {
          triangleDirect(a, b, e);
          triangleDirect(c, a, e);
        }
      }
      break;
    case GL_POLYGON:
      for (int i = 2; i < n; ++i) {
        // The first vertex is provoking and goes last.
        if (pipeline_)
          trianglePipeline(v[i - 1], v[i], v[0], true, i == n - 1, i == 2);
        else
          triangleDirect(v[i - 1], v[i], v[0]);
      }
      break;
    default:
      break;
  }
}

void PrimitiveAssembler::triangleDirect(const ProcessedVertex& a, const ProcessedVertex& b, const ProcessedVertex& c) {
  rasterTriangle(a, b, c);
}

void PrimitiveAssembler::rasterTriangle(const ProcessedVertex& a, const ProcessedVertex& b, const ProcessedVertex& c) {
  raster::TriangleState ts;
  ts.cullFront = d_.cullFront;
  ts.cullBack = d_.cullBack;
  ts.frontIsCCW = d_.frontIsCCW;
  ts.flatShade = d_.flatShade;
  ts.numVaryings = d_.numVaryings;
  ts.perspectiveMask = d_.perspectiveMask;
  ts.offsetEnabled = d_.offsetFill && (d_.offsetFactor != 0.0f || d_.offsetUnits != 0.0f);
  ts.offsetFactor = d_.offsetFactor;
  ts.offsetUnits = d_.offsetUnits;
  const raster::SetupVertex sa = toSetup(a, false), sb = toSetup(b, false), sc = toSetup(c, false);
  raster::RasterPrim prim;
  bool ok;
  if (d_.twoSideColors) {
    const raster::SetupVertex back[3] = {toSetup(a, true), toSetup(b, true), toSetup(c, true)};
    ok = raster::setupTriangle(sa, sb, sc, ts, prim, back);
  } else {
    ok = raster::setupTriangle(sa, sb, sc, ts, prim);
  }
  if (ok) raster::shadePrimitive(prim, d_.fragment, fb_);
}

void PrimitiveAssembler::trianglePipeline(const ProcessedVertex& a, const ProcessedVertex& b, const ProcessedVertex& c,
                                          bool e0, bool e1, bool e2) {
  const bool edges[3] = {e0 && a.edgeFlag, e1 && b.edgeFlag, e2 && c.edgeFlag};
  const bool unfilled = d_.polygonModeFront != GL_FILL || d_.polygonModeBack != GL_FILL;
  auto emit = [&](const ClipTriangle& t) {
    const ProcessedVertex& v0 = *t.v[0];
    const ProcessedVertex& v1 = *t.v[1];
    const ProcessedVertex& v2 = *t.v[2];
    if (d_.cullFront || d_.cullBack || unfilled) {
      // The draw module's cull stage: float determinant in window space; zero counts as back.
      const float ex = v0.window[0] - v2.window[0], ey = v0.window[1] - v2.window[1];
      const float fx = v1.window[0] - v2.window[0], fy = v1.window[1] - v2.window[1];
      const float det = ex * fy - ey * fx;
      bool front;
      if (det != 0.0f) {
        const bool ccw = det < 0.0f;
        front = (ccw == d_.frontIsCCW);
      } else {
        front = false;
      }
      if ((front && d_.cullFront) || (!front && d_.cullBack)) return;
      if (unfilled) {
        const ProcessedVertex* vs[3] = {&v0, &v1, &v2};
        unfilledTriangle(vs, t.edge);
        return;
      }
    }
    rasterTriangle(v0, v1, v2);
  };
  const uint32_t all = a.clipMask | b.clipMask | c.clipMask;
  if (all == 0) {
    ClipTriangle t{{&a, &b, &c}, {edges[0], edges[1], edges[2]}};
    emit(t);
  } else if ((a.clipMask & b.clipMask & c.clipMask) == 0) {
    clipper_.clipTriangle(a, b, c, edges, emit);
  }
}

void PrimitiveAssembler::unfilledTriangle(const ProcessedVertex* v[3], const bool edges[3]) {
  // Facing from the float determinant, as the draw module's unfilled stage sees it.
  const float ex = v[0]->window[0] - v[2]->window[0], ey = v[0]->window[1] - v[2]->window[1];
  const float fx = v[1]->window[0] - v[2]->window[0], fy = v[1]->window[1] - v[2]->window[1];
  const float det = ex * fy - ey * fx;
  const bool front = (det < 0.0f) == d_.frontIsCCW && det != 0.0f;
  const GLenum mode = front ? d_.polygonModeFront : d_.polygonModeBack;
  // Two-sided colours and flat shading resolved per triangle before it becomes lines/points.
  ProcessedVertex tv[3] = {*v[0], *v[1], *v[2]};
  for (auto& p : tv) {
    if (d_.twoSideColors && !front) std::memcpy(p.front, p.back, sizeof(p.front));
    if (d_.flatShade) std::memcpy(p.front, (d_.twoSideColors && !front) ? v[2]->back : v[2]->front, sizeof(p.front));
    p.clipMask = 0;
  }
  if (mode == GL_FILL) {
    raster::TriangleState ts;
    ts.frontIsCCW = d_.frontIsCCW;
    ts.flatShade = d_.flatShade;
    ts.numVaryings = d_.numVaryings;
    ts.perspectiveMask = d_.perspectiveMask;
    raster::RasterPrim prim;
    if (raster::setupTriangle(toSetup(tv[0], false), toSetup(tv[1], false), toSetup(tv[2], false), ts, prim))
      raster::shadePrimitive(prim, d_.fragment, fb_);
    return;
  }
  if (mode == GL_LINE) {
    for (int i = 0; i < 3; ++i)
      if (edges[i]) rasterLine(tv[i], tv[(i + 1) % 3], true);
    return;
  }
  for (int i = 0; i < 3; ++i)
    if (edges[i]) point(tv[i]);
}

void PrimitiveAssembler::line(const ProcessedVertex& a, const ProcessedVertex& b, bool resetStipple) {
  if ((a.clipMask | b.clipMask) == 0) {
    rasterLine(a, b, resetStipple);
    return;
  }
  ProcessedVertex ca, cb;
  if (clipper_.clipLine(a, b, ca, cb)) rasterLine(ca, cb, resetStipple);
}

void PrimitiveAssembler::rasterLine(const ProcessedVertex& a, const ProcessedVertex& b, bool resetStipple) {
  raster::LineState ls = d_.line;
  const raster::SetupVertex sa = toSetup(a, false), sb = toSetup(b, false);
  raster::RasterPrim prim;
  if (d_.lineStipple) {
    raster::stippleLine(sa, sb, ls, resetStipple, stipple_, segments_);
    for (const auto& seg : segments_)
      if (raster::setupLine(seg.v0, seg.v1, ls, prim)) raster::shadePrimitive(prim, d_.fragment, fb_);
    return;
  }
  if (raster::setupLine(sa, sb, ls, prim)) raster::shadePrimitive(prim, d_.fragment, fb_);
}

void PrimitiveAssembler::point(const ProcessedVertex& a) {
  if (a.clipMask != 0) return;  // points are clipped by their centre
  raster::RasterPrim prim;
  if (raster::setupPoint(toSetup(a, false), d_.point, prim)) raster::shadePrimitive(prim, d_.fragment, fb_);
}

}  // namespace fgl
