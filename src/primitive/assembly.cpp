#include "primitive/assembly.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "raster/point_setup.hpp"
#include "raster/shade.hpp"
#include "raster/smooth_prims.hpp"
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
  s.v[raster::kFog] = p.fog;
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

bool isTriangleMode(GLenum mode) {
  return (mode >= GL_TRIANGLES && mode <= GL_POLYGON) || mode == GL_TRIANGLES_ADJACENCY ||
         mode == GL_TRIANGLE_STRIP_ADJACENCY;
}
bool isLineMode(GLenum mode) {
  return mode == GL_LINES || mode == GL_LINE_STRIP || mode == GL_LINE_LOOP || mode == GL_LINES_ADJACENCY ||
         mode == GL_LINE_STRIP_ADJACENCY;
}
bool isAdjacencyMode(GLenum mode) { return mode >= GL_LINES_ADJACENCY && mode <= GL_TRIANGLE_STRIP_ADJACENCY; }

// Window-space determinant of the draw module: e = v0 - v2, f = v1 - v2.
float determinant(const ProcessedVertex& v0, const ProcessedVertex& v1, const ProcessedVertex& v2) {
  const float ex = v0.window[0] - v2.window[0], ey = v0.window[1] - v2.window[1];
  const float fx = v1.window[0] - v2.window[0], fy = v1.window[1] - v2.window[1];
  return ex * fy - ey * fx;
}

constexpr uint32_t kColorVaryings = 0xffu;  // kColor0 and kColor1, 4 floats each

// Smooth lines and points (raster/smooth_prims.hpp): the AA stages' triangles
// reach llvmpipe's triangle setup under the draw module's "no cull" rasterizer
// state (no culling, offset, stipple or two-sided colours), with the coverage
// varying interpolated perspective-correctly.
void shadeSmoothTriangles(const raster::SmoothTriangles& t, raster::SmoothKind kind, const DerivedState& d,
                          uint32_t flatMask, Framebuffer& fb) {
  raster::TriangleState ts;
  ts.flatMask = flatMask;
  ts.numVaryings = raster::kVaryingCount;
  ts.perspectiveMask = d.perspectiveMask | (0xfu << raster::kSmooth);
  for (const auto& tri : t.tri) {
    raster::RasterPrim prim;
    if (!raster::setupTriangle(tri[0], tri[1], tri[2], ts, prim)) continue;
    prim.smooth = kind;
    raster::shadePrimitive(prim, d.fragment, fb, d.specialisedKernels);
  }
}

}  // namespace

PrimitiveAssembler::PrimitiveAssembler(const DerivedState& d, Framebuffer& fb, raster::LineStipple& stipple,
                                       bool constantColors)
    : d_(d), fb_(fb), stipple_(stipple) {
  clipper_.configure(d.viewport, d.userPlanes, d.userPlaneMask, d.flatShade);
  colorFlatMask_ = (d.flatShade || constantColors) ? kColorVaryings : 0u;
  constantInterp_ = d.flatShade && !constantColors;
  line_ = d.line;
  line_.flatMask |= colorFlatMask_;
}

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
  // Adjacency primitives (no geometry shader) exist only in the draw module's decomposition.
  pipeline_ = anyClip != 0 || (isTriangleMode(mode) && d_.trianglesNeedPipeline) ||
              (isLineMode(mode) && d_.linesNeedPipeline) || isAdjacencyMode(mode);
  const Edges all{true, true, true, true};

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
      for (int i = 0; i + 2 < n; i += 3) triangle(v[i], v[i + 1], v[i + 2], all);
      break;
    case GL_TRIANGLE_STRIP:
      // The last vertex stays last (provoking); odd triangles swap the first two.
      for (int i = 2; i < n; ++i) triangle((i & 1) ? v[i - 1] : v[i - 2], (i & 1) ? v[i - 2] : v[i - 1], v[i], all);
      break;
    case GL_TRIANGLE_FAN:
      for (int i = 2; i < n; ++i) triangle(v[0], v[i - 1], v[i], all);
      break;
    case GL_QUADS:
      for (int i = 0; i + 3 < n; i += 4) {
        const ProcessedVertex &a = v[i], &b = v[i + 1], &c = v[i + 2], &e = v[i + 3];
        if (!pipeline_ && !constantInterp_ && !indexed) {
          // llvmpipe's own split of smooth, unclipped, non-indexed quads: diagonal a-c.
          triangle(a, b, c, all);
          triangle(a, c, e, all);
        } else {
          triangle(a, b, e, {true, false, true, true});
          triangle(b, c, e, {true, true, false, false});
        }
      }
      break;
    case GL_QUAD_STRIP:
      for (int i = 0; i + 3 < n; i += 2) {
        const ProcessedVertex &a = v[i], &b = v[i + 1], &c = v[i + 2], &e = v[i + 3];
        if (pipeline_) {
          triangle(c, a, e, {true, false, true, true});
          triangle(a, b, e, {true, true, false, false});
        } else {
          triangle(a, b, e, all);
          triangle(c, a, e, all);
        }
      }
      break;
    case GL_POLYGON:
      // The first vertex is provoking and goes last.
      for (int i = 2; i < n; ++i) triangle(v[i - 1], v[i], v[0], {true, i == n - 1, i == 2, i == 2});
      break;
    case GL_LINES_ADJACENCY:
      for (int i = 0; i + 3 < n; i += 4) line(v[i + 1], v[i + 2], true);
      break;
    case GL_LINE_STRIP_ADJACENCY:
      for (int i = 1; i + 2 < n; ++i) line(v[i], v[i + 1], i == 1);
      break;
    case GL_TRIANGLES_ADJACENCY:
      for (int i = 0; i + 5 < n; i += 6) triangle(v[i], v[i + 2], v[i + 4], all);
      break;
    case GL_TRIANGLE_STRIP_ADJACENCY:
      // The draw module's walk: vertices 2i are the strip, odd ones the adjacency.
      for (int i = 0; i + 5 < n; i += 2) {
        if (i & 2)
          triangle(v[i + 2], v[i], v[i + 4], all);
        else
          triangle(v[i], v[i + 2], v[i + 4], all);
      }
      break;
    default:
      break;
  }
}

void PrimitiveAssembler::triangle(const ProcessedVertex& a, const ProcessedVertex& b, const ProcessedVertex& c,
                                  Edges e) {
  if (!pipeline_) {
    setupAndShade(a, b, c, d_.twoSideColors, true);
    return;
  }
  const uint32_t all = a.clipMask | b.clipMask | c.clipMask;
  if (all == 0) {
    pipelineTriangle(ClipTriangle{{&a, &b, &c}, {e.e0, e.e1, e.e2}, e.reset});
  } else if ((a.clipMask & b.clipMask & c.clipMask) == 0) {
    const bool edges[3] = {e.e0, e.e1, e.e2};
    clipper_.clipTriangle(a, b, c, edges, [&](const ClipTriangle& t) {
      ClipTriangle u = t;
      u.resetStipple = t.resetStipple && e.reset;
      pipelineTriangle(u);
    });
  }
}

// The draw-module stages after clipping: cull, then (when the draw module owns
// them) two-side, offset, flat shade and the unfilled modes.
void PrimitiveAssembler::pipelineTriangle(const ClipTriangle& t) {
  const ProcessedVertex& v0 = *t.v[0];
  const ProcessedVertex& v1 = *t.v[1];
  const ProcessedVertex& v2 = *t.v[2];
  const float det = determinant(v0, v1, v2);
  if (d_.cullFront || d_.cullBack || d_.drawModuleTwoSideOffset) {
    // det < 0 is counter-clockwise in this Y-down space; zero area counts as back.
    const bool front = det != 0.0f && ((det < 0.0f) == d_.frontIsCCW);
    if ((front && d_.cullFront) || (!front && d_.cullBack)) return;
  }
  if (!d_.drawModuleTwoSideOffset) {
    setupAndShade(v0, v1, v2, d_.twoSideColors, true);
    return;
  }

  ProcessedVertex tv[3] = {v0, v1, v2};
  // Two-side stage: back iff det * sign < 0 (sign -1 when CCW is front), so the
  // reference colours a zero-area polygon with the front colour; the spec's
  // a <= 0 rule gives it the back colour (spec and exact modes).
  const bool zeroAreaIsBack = d_.mode != Mode::Reference;
  const bool back = d_.frontIsCCW ? (det > 0.0f || (zeroAreaIsBack && det == 0.0f))
                                  : (det < 0.0f || (zeroAreaIsBack && det == 0.0f));
  if (d_.twoSideColors && back)
    for (auto& p : tv) std::memcpy(p.front, p.back, sizeof(p.front));
  // Unfilled stage's facing: det >= 0 is clockwise.
  const bool modeFront = d_.frontIsCCW ? det < 0.0f : det >= 0.0f;
  const GLenum mode = modeFront ? d_.polygonModeFront : d_.polygonModeBack;
  // Offset stage: enabled for the first triangle's fill mode, kept until flush.
  if (d_.offsetAny) {
    if (!offsetDecided_) {
      const bool on = mode == GL_FILL ? d_.offsetFill : mode == GL_LINE ? d_.offsetLine : d_.offsetPoint;
      offsetFactor_ = on ? d_.offsetFactor : 0.0f;
      offsetUnits_ = on ? static_cast<float>(d_.offsetUnits * (1.0 / 16777215.0) * 2) : 0.0f;
      offsetDecided_ = true;
    }
    const float invDet = 1.0f / det;
    const float ex = tv[0].window[0] - tv[2].window[0], ey = tv[0].window[1] - tv[2].window[1];
    const float ez = tv[0].window[2] - tv[2].window[2];
    const float fx = tv[1].window[0] - tv[2].window[0], fy = tv[1].window[1] - tv[2].window[1];
    const float fz = tv[1].window[2] - tv[2].window[2];
    const float a = ey * fz - ez * fy;
    const float b = ez * fx - ex * fz;
    const float dzdx = std::fabs(a * invDet), dzdy = std::fabs(b * invDet);
    const float mult = std::max(dzdx, dzdy) * offsetFactor_;
    const float zoffset = offsetUnits_ + mult;
    for (auto& p : tv) p.window[2] = std::clamp(p.window[2] + zoffset, 0.0f, 1.0f);
  }
  // Flat-shade stage: every vertex takes the provoking (last) vertex's colours.
  if (d_.flatShade)
    for (int i = 0; i < 2; ++i) std::memcpy(tv[i].front, tv[2].front, sizeof(tv[i].front));

  switch (mode) {
    case GL_LINE:
      // Edges (v2,v0), (v0,v1), (v1,v2), each needing its flag and its start vertex's edge flag.
      if (t.edge[2] && tv[2].edgeFlag) rasterLine(tv[2], tv[0], t.resetStipple);
      if (t.edge[0] && tv[0].edgeFlag) rasterLine(tv[0], tv[1], false);
      if (t.edge[1] && tv[1].edgeFlag) rasterLine(tv[1], tv[2], false);
      return;
    case GL_POINT:
      for (int i = 0; i < 3; ++i)
        if (t.edge[i] && tv[i].edgeFlag) point(tv[i]);
      return;
    default:
      setupAndShade(tv[0], tv[1], tv[2], false, false);
      return;
  }
}

void PrimitiveAssembler::setupAndShade(const ProcessedVertex& a, const ProcessedVertex& b, const ProcessedVertex& c,
                                       bool llvmpipeTwoSide, bool llvmpipeOffset) {
  raster::TriangleState ts;
  ts.cullFront = d_.cullFront;
  ts.cullBack = d_.cullBack;
  ts.frontIsCCW = d_.frontIsCCW;
  ts.flatMask = colorFlatMask_;
  ts.numVaryings = d_.numVaryings;
  ts.perspectiveMask = d_.perspectiveMask;
  ts.offsetEnabled = llvmpipeOffset && !d_.drawModuleTwoSideOffset && d_.offsetFill &&
                     (d_.offsetFactor != 0.0f || d_.offsetUnits != 0.0f);
  ts.offsetFactor = d_.offsetFactor;
  ts.offsetUnits = d_.offsetUnits;
  const raster::SetupVertex sa = toSetup(a, false), sb = toSetup(b, false), sc = toSetup(c, false);
  raster::RasterPrim prim;
  bool ok;
  if (llvmpipeTwoSide && !d_.drawModuleTwoSideOffset) {
    const raster::SetupVertex back[3] = {toSetup(a, true), toSetup(b, true), toSetup(c, true)};
    ok = raster::setupTriangle(sa, sb, sc, ts, prim, back);
  } else {
    ok = raster::setupTriangle(sa, sb, sc, ts, prim);
  }
  prim.stipple = d_.polygonStipple;  // (only filled triangles get here)
  if (ok) raster::shadePrimitive(prim, d_.fragment, fb_, d_.specialisedKernels);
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
  const raster::SetupVertex sa = toSetup(a, false), sb = toSetup(b, false);
  raster::RasterPrim prim;
  // Smooth lines: the AA-line stage follows the stipple stage, which then
  // measures Euclidean lengths.
  if (d_.lineSmooth) {
    raster::SmoothTriangles tris;
    if (d_.lineStipple) {
      raster::stippleSmoothLine(sa, sb, line_, resetStipple, stipple_, segments_);
      for (const auto& seg : segments_) {
        raster::smoothLineTriangles(seg.v0, seg.v1, line_, line_.width, tris);
        shadeSmoothTriangles(tris, raster::SmoothKind::kLine, d_, colorFlatMask_, fb_);
      }
    } else {
      raster::smoothLineTriangles(sa, sb, line_, line_.width, tris);
      shadeSmoothTriangles(tris, raster::SmoothKind::kLine, d_, colorFlatMask_, fb_);
    }
    return;
  }
  if (d_.lineStipple) {
    raster::stippleLine(sa, sb, line_, resetStipple, stipple_, segments_);
    for (const auto& seg : segments_)
      if (raster::setupLine(seg.v0, seg.v1, line_, prim)) raster::shadePrimitive(prim, d_.fragment, fb_, d_.specialisedKernels);
    return;
  }
  if (raster::setupLine(sa, sb, line_, prim)) raster::shadePrimitive(prim, d_.fragment, fb_, d_.specialisedKernels);
}

void PrimitiveAssembler::point(const ProcessedVertex& a) {
  if (a.clipMask != 0) return;  // points are clipped by their centre
  if (d_.pointSmooth) {  // the AA-point stage's triangle pair
    raster::SmoothTriangles tris;
    raster::smoothPointTriangles(toSetup(a, false), d_.point.size, tris);
    shadeSmoothTriangles(tris, raster::SmoothKind::kPoint, d_, colorFlatMask_, fb_);
    return;
  }
  raster::RasterPrim prim;
  // Flat and constant colours are constant inputs of the reference's point
  // setup (exact values); only the others carry v * (1/w) through the divide.
  raster::PointState ps = d_.point;
  ps.perspectiveMask &= ~colorFlatMask_;
  if (raster::setupPoint(toSetup(a, false), ps, prim)) raster::shadePrimitive(prim, d_.fragment, fb_, d_.specialisedKernels);
}

}  // namespace fgl
