#include "raster/triangle_setup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fgl::raster {

int32_t snapToFixed(float v) {
  const float scaled = (v - 0.5f) * static_cast<float>(kSubpixelOne);
  // cvtps2dq: round to nearest even; NaN or out of range gives the "integer indefinite" value.
  if (!(scaled >= -2147483648.0f && scaled < 2147483648.0f)) return std::numeric_limits<int32_t>::min();
  return static_cast<int32_t>(std::nearbyint(scaled));
}

void PlaneSetup::init(const SetupVertex& v0, const SetupVertex& v1, const SetupVertex& v2) {
  x0c = v0.x - 0.5f;
  y0c = v0.y - 0.5f;
  const float dx01 = v0.x - v1.x, dy01 = v0.y - v1.y;
  const float dx20 = v2.x - v0.x, dy20 = v2.y - v0.y;
  const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
  dx20o = dx20 * ooa;
  dy20o = dy20 * ooa;
  dx01o = dx01 * ooa;
  dy01o = dy01 * ooa;
}

Plane PlaneSetup::plane(float a0, float a1, float a2) const {
  const float da01 = a0 - a1;
  const float da20 = a2 - a0;
  Plane p;
  p.dadx = da01 * dy20o - da20 * dy01o;
  p.dady = da20 * dx01o - da01 * dx20o;
  p.a0 = a0 - (p.dadx * x0c + p.dady * y0c);
  return p;
}

namespace {

struct Fixed {
  int64_t x, y;
};

// Edge v_i -> v_j: covered side has c + stepX*px + stepY*py > 0. The +1 bias
// makes left edges and (GL) bottom edges inclusive: llvmpipe's bottom-left rule
// in a Y-down buffer.
EdgeFn makeEdge(Fixed a, Fixed b) {
  const int64_t dcdx = a.y - b.y;
  const int64_t dcdy = a.x - b.x;
  EdgeFn e;
  e.c = dcdx * a.x - dcdy * a.y;
  if (dcdx < 0 || (dcdx == 0 && dcdy < 0)) e.c += 1;
  e.stepX = -dcdx * kSubpixelOne;
  e.stepY = dcdy * kSubpixelOne;
  return e;
}

int floorDiv(int64_t v, int64_t d) {
  int64_t q = v / d;
  if ((v % d != 0) && ((v < 0) != (d < 0))) --q;
  return static_cast<int>(std::clamp<int64_t>(q, -(1 << 30), 1 << 30));
}

}  // namespace

bool setupTriangle(const SetupVertex& in0, const SetupVertex& in1, const SetupVertex& in2, const TriangleState& st,
                   RasterPrim& out, const SetupVertex* back) {
  const SetupVertex* v[3] = {&in0, &in1, &in2};
  // Non-finite positions (NaN/Inf vertices that slipped past the clip test)
  // draw nothing; this also keeps every product below in range.
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(v[i]->x) || !std::isfinite(v[i]->y)) return false;
  Fixed f[3];
  for (int i = 0; i < 3; ++i) f[i] = {snapToFixed(v[i]->x), snapToFixed(v[i]->y)};
  // Snapped coordinates beyond +-2^29 (2^21 pixels; real vertices stay within
  // +-65536, only the clipper's rounding at ~1e30 coordinates goes further)
  // could overflow the 64-bit area and edge products: draw nothing. The
  // out-of-range value INT32_MIN keeps its meaning (and stays overflow-free).
  constexpr int64_t kMaxFixed = int64_t(1) << 29;
  for (const Fixed& p : f)
    for (const int64_t c : {p.x, p.y})
      if (c != std::numeric_limits<int32_t>::min() && (c >= kMaxFixed || c <= -kMaxFixed)) return false;
  const int64_t area = (f[0].x - f[1].x) * (f[2].y - f[0].y) - (f[2].x - f[0].x) * (f[0].y - f[1].y);
  if (area == 0) return false;
  // Positive area in this Y-down space is counter-clockwise in GL window space.
  const bool ccw = area > 0;
  const bool front = (ccw == st.frontIsCCW);
  if ((front && st.cullFront) || (!front && st.cullBack)) return false;
  int order[3] = {0, 1, 2};
  if (!ccw) {  // swap v0/v1 so the area is positive; the provoking vertex keeps slot 2
    order[0] = 1;
    order[1] = 0;
  }
  const SetupVertex* s[3] = {v[order[0]], v[order[1]], v[order[2]]};
  const Fixed g[3] = {f[order[0]], f[order[1]], f[order[2]]};

  out.numEdges = 3;
  for (int i = 0; i < 3; ++i) out.edges[static_cast<size_t>(i)] = makeEdge(g[i], g[(i + 1) % 3]);
  const int64_t minX = std::min({g[0].x, g[1].x, g[2].x}), maxX = std::max({g[0].x, g[1].x, g[2].x});
  const int64_t minY = std::min({g[0].y, g[1].y, g[2].y}), maxY = std::max({g[0].y, g[1].y, g[2].y});
  out.xmin = floorDiv(minX, kSubpixelOne);
  out.xmax = floorDiv(maxX, kSubpixelOne);
  out.ymin = floorDiv(minY, kSubpixelOne);
  out.ymax = floorDiv(maxY, kSubpixelOne);
  out.frontFacing = front;

  PlaneSetup ps;
  ps.init(*s[0], *s[1], *s[2]);
  out.z = ps.plane(s[0]->z, s[1]->z, s[2]->z);
  out.w = ps.plane(s[0]->invW, s[1]->invW, s[2]->invW);

  // Two-sided lighting: the back-facing triangle takes the back varyings.
  const SetupVertex* attr[3] = {s[0], s[1], s[2]};
  if (back && !front)
    for (int i = 0; i < 3; ++i) attr[i] = &back[order[i]];

  out.numVaryings = st.numVaryings;
  out.perspectiveMask = st.perspectiveMask & ~st.flatMask;
  for (int k = 0; k < st.numVaryings; ++k) {
    const size_t kk = static_cast<size_t>(k);
    if (st.flatMask & (1u << k)) {
      out.planes[kk] = Plane{attr[2]->v[kk], 0.0f, 0.0f};
    } else if (st.perspectiveMask & (1u << k)) {
      out.planes[kk] = ps.plane(attr[0]->v[kk] * s[0]->invW, attr[1]->v[kk] * s[1]->invW, attr[2]->v[kk] * s[2]->invW);
    } else {
      out.planes[kk] = ps.plane(attr[0]->v[kk], attr[1]->v[kk], attr[2]->v[kk]);
    }
  }

  out.zOffset = 0.0f;
  if (st.offsetEnabled) {
    // Polygon offset from the plane's own z slopes (lp_do_offset_tri's order).
    const float dx01 = s[0]->x - s[1]->x, dy01 = s[0]->y - s[1]->y;
    const float dx20 = s[2]->x - s[0]->x, dy20 = s[2]->y - s[0]->y;
    const float dz01 = s[0]->z - s[1]->z, dz20 = s[2]->z - s[0]->z;
    const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
    const float dzdx = std::fabs((dz20 * dy01 - dy20 * dz01) * ooa);
    const float dzdy = std::fabs((dx20 * dz01 - dz20 * dx01) * ooa);
    const float units = static_cast<float>(st.offsetUnits * (2.0 / 16777215.0));
    out.zOffset = units + std::max(dzdx, dzdy) * st.offsetFactor;
  }
  return true;
}

}  // namespace fgl::raster
