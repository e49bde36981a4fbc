#include "select/feedback.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "lighting/reference_math.hpp"

namespace fgl::select {
namespace {

// Feedback value layout of each buffer type (the reference's FB_3D, FB_4D, FB_COLOR, FB_TEXTURE).
struct Layout {
  bool z, w, color, texture;
};
Layout layoutOf(GLenum type) {
  switch (type) {
    case GL_3D: return {true, false, false, false};
    case GL_3D_COLOR: return {true, false, true, false};
    case GL_3D_COLOR_TEXTURE: return {true, false, true, true};
    case GL_4D_COLOR_TEXTURE: return {true, true, true, true};
    default: return {false, false, false, false};  // GL_2D
  }
}

// The reference's (GLuint) of a float: x86-64 converts through a 64-bit
// truncation and keeps the low 32 bits, so 2^32 (a hit at depth 1.0) is 0 and
// out-of-range values (and NaN) give 0.
uint32_t referenceFloatToUint(float f) {
  if (!(f > -9.2233715e18f && f < 9.2233715e18f)) return 0;
  return static_cast<uint32_t>(static_cast<uint64_t>(static_cast<int64_t>(f)));
}

// Window-space determinant of the draw module's cull stage: e = v0 - v2, f = v1 - v2.
float determinant(const ProcessedVertex& v0, const ProcessedVertex& v1, const ProcessedVertex& v2) {
  const float ex = v0.window[0] - v2.window[0], ey = v0.window[1] - v2.window[1];
  const float fx = v1.window[0] - v2.window[0], fy = v1.window[1] - v2.window[1];
  return ex * fy - ey * fx;
}

}  // namespace

// ---------------------------------------------------------------- buffers

void SelectFeedbackState::token(float value) {
  if (feedbackCount < feedbackSize && feedbackBuffer) feedbackBuffer[feedbackCount] = value;
  ++feedbackCount;
}

void SelectFeedbackState::vertex(const float window[4], const float color[4], const float texCoord[4]) {
  const Layout l = layoutOf(feedbackType);
  token(window[0]);
  token(window[1]);
  if (l.z) token(window[2]);
  if (l.w) token(window[3]);
  if (l.color)
    for (int i = 0; i < 4; ++i) token(color[i]);
  if (l.texture)
    for (int i = 0; i < 4; ++i) token(texCoord[i]);
}

void SelectFeedbackState::hit(float windowZ) {
  hitFlag = true;
  if (windowZ < hitMinZ) hitMinZ = windowZ;
  if (windowZ > hitMaxZ) hitMaxZ = windowZ;
}

void SelectFeedbackState::writeHitRecord() {
  if (!hitFlag) return;
  auto write = [this](GLuint value) {
    if (selectCount < selectSize && selectBuffer) selectBuffer[selectCount] = value;
    ++selectCount;
  };
  // The reference scales [0, 1] by (float)0xffffffff = 2^32 in float and truncates.
  const float scale = static_cast<float>(0xffffffffu);
  write(static_cast<GLuint>(nameDepth));
  write(referenceFloatToUint(scale * hitMinZ));
  write(referenceFloatToUint(scale * hitMaxZ));
  for (int i = 0; i < nameDepth; ++i) write(names[static_cast<size_t>(i)]);
  hitFlag = false;
  hitMinZ = 1.0f;
  hitMaxZ = -1.0f;  // (the reference's reset value here; glSelectBuffer and glInitNames use 0)
  ++hits;
}

void SelectFeedbackState::resetNameStack() {
  nameDepth = 0;
  hitFlag = false;
  hitMinZ = 1.0f;
  hitMaxZ = 0.0f;
}

// ---------------------------------------------------------------- the pipeline

SelectFeedbackPipeline::SelectFeedbackPipeline(const DerivedState& d, int framebufferHeight, SelectFeedbackState& s)
    : d_(d),
      height_(static_cast<float>(framebufferHeight)),
      s_(s),
      select_(s.renderMode == GL_SELECT),
      polygonModeFront_(d.polygonModeFront),
      polygonModeBack_(d.polygonModeBack) {
  clipper_.configure(d.viewport, d.userPlanes, d.userPlaneMask, d.flatShade);
  // The state tracker's simplification: a culled face takes the other face's fill mode.
  if (d.cullFront) polygonModeFront_ = polygonModeBack_;
  if (d.cullBack) polygonModeBack_ = polygonModeFront_;
  const bool unfilled = polygonModeFront_ != GL_FILL || polygonModeBack_ != GL_FILL;
  needDeterminant_ = unfilled || d.offsetAny || d.twoSideColors || d.cullFront || d.cullBack;
  flatStage_ = unfilled && d.flatShade;
}

// The draw module's decomposition (draw_decompose_tmp.h, last vertex provoking):
// every primitive goes through its pipeline here, so quads always split on the
// b-d diagonal and each triangle is fed back as its own 3-vertex polygon.
void SelectFeedbackPipeline::draw(GLenum mode, const ProcessedVertex* v, int n) {
  const Edges all{true, true, true, true};
  switch (mode) {
    case GL_POINTS:
      for (int i = 0; i < n; ++i) point(v[i]);
      break;
    case GL_LINES:
      for (int i = 0; i + 1 < n; i += 2) line(v[i], v[i + 1]);
      break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
      for (int i = 1; i < n; ++i) line(v[i - 1], v[i]);
      if (mode == GL_LINE_LOOP && n >= 2) line(v[n - 1], v[0]);
      break;
    case GL_TRIANGLES:
      for (int i = 0; i + 2 < n; i += 3) triangle(v[i], v[i + 1], v[i + 2], all);
      break;
    case GL_TRIANGLE_STRIP:
      for (int i = 2; i < n; ++i) triangle((i & 1) ? v[i - 1] : v[i - 2], (i & 1) ? v[i - 2] : v[i - 1], v[i], all);
      break;
    case GL_TRIANGLE_FAN:
      for (int i = 2; i < n; ++i) triangle(v[0], v[i - 1], v[i], all);
      break;
    case GL_QUADS:
      for (int i = 0; i + 3 < n; i += 4) {
        triangle(v[i], v[i + 1], v[i + 3], {true, false, true, true});
        triangle(v[i + 1], v[i + 2], v[i + 3], {true, true, false, false});
      }
      break;
    case GL_QUAD_STRIP:
      for (int i = 0; i + 3 < n; i += 2) {
        triangle(v[i + 2], v[i], v[i + 3], {true, false, true, true});
        triangle(v[i], v[i + 1], v[i + 3], {true, true, false, false});
      }
      break;
    case GL_POLYGON:
      for (int i = 2; i < n; ++i) triangle(v[i - 1], v[i], v[0], {true, i == n - 1, i == 2, i == 2});
      break;
    case GL_LINES_ADJACENCY:
      for (int i = 0; i + 3 < n; i += 4) line(v[i + 1], v[i + 2]);
      break;
    case GL_LINE_STRIP_ADJACENCY:
      for (int i = 1; i + 2 < n; ++i) line(v[i], v[i + 1]);
      break;
    case GL_TRIANGLES_ADJACENCY:
      for (int i = 0; i + 5 < n; i += 6) triangle(v[i], v[i + 2], v[i + 4], all);
      break;
    case GL_TRIANGLE_STRIP_ADJACENCY:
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

void SelectFeedbackPipeline::triangle(const ProcessedVertex& a, const ProcessedVertex& b, const ProcessedVertex& c,
                                      Edges e) {
  if ((a.clipMask | b.clipMask | c.clipMask) == 0) {
    postClipTriangle(ClipTriangle{{&a, &b, &c}, {e.e0, e.e1, e.e2}, e.reset});
    return;
  }
  if (a.clipMask & b.clipMask & c.clipMask) return;
  const bool edges[3] = {e.e0, e.e1, e.e2};
  // The clip stage marks the first triangle of every clipped polygon as a
  // stipple reset, whatever the original triangle's flag (emit_poly).
  clipper_.clipTriangle(a, b, c, edges, [&](const ClipTriangle& t) { postClipTriangle(t); });
}

// Cull, two-side, offset, flat shade and unfilled, in the draw module's order.
void SelectFeedbackPipeline::postClipTriangle(const ClipTriangle& t) {
  ProcessedVertex tv[3] = {*t.v[0], *t.v[1], *t.v[2]};
  const float det = needDeterminant_ ? determinant(tv[0], tv[1], tv[2]) : 0.0f;
  // Cull stage: det < 0 is counter-clockwise in the Y-down space; zero area counts as back.
  const bool front = det != 0.0f && ((det < 0.0f) == d_.frontIsCCW);
  if ((front && d_.cullFront) || (!front && d_.cullBack)) return;

  if (d_.twoSideColors) {
    // Two-side stage: back iff det * sign < 0 (sign -1 when CCW is front); the
    // spec's a <= 0 rule makes a zero-area polygon back-facing (spec and exact modes).
    const bool zeroAreaIsBack = d_.mode != Mode::Reference;
    const bool back = d_.frontIsCCW ? (det > 0.0f || (zeroAreaIsBack && det == 0.0f))
                                    : (det < 0.0f || (zeroAreaIsBack && det == 0.0f));
    if (back)
      for (auto& p : tv) std::memcpy(p.front, p.back, sizeof(p.front));
  }
  // Unfilled stage's facing: det >= 0 is clockwise.
  const bool modeFront = d_.frontIsCCW ? det < 0.0f : det >= 0.0f;
  const GLenum mode = modeFront ? polygonModeFront_ : polygonModeBack_;
  if (d_.offsetAny) {
    // Offset stage, decided by the first triangle's fill mode. The private draw
    // module never learns the depth format (draw_set_zs_format is not called),
    // so its minimum resolvable depth is 0: only the slope factor moves z.
    if (!offsetDecided_) {
      const bool on = mode == GL_FILL ? d_.offsetFill : mode == GL_LINE ? d_.offsetLine : d_.offsetPoint;
      offsetFactor_ = on ? d_.offsetFactor : 0.0f;
      offsetUnits_ = on ? static_cast<float>(static_cast<double>(d_.offsetUnits) * 0.0 * 2) : 0.0f;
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
    const float zoffset = offsetUnits_ + std::max(dzdx, dzdy) * offsetFactor_;
    for (auto& p : tv) p.window[2] = std::clamp(p.window[2] + zoffset, 0.0f, 1.0f);
  }
  if (flatStage_)
    for (int i = 0; i < 2; ++i) std::memcpy(tv[i].front, tv[2].front, sizeof(tv[i].front));

  switch (mode) {
    case GL_LINE:
      // The unfilled stage resets the stipple before the triangle's edges (v2,v0), (v0,v1), (v1,v2).
      if (t.resetStipple && !select_) s_.lineResetPending = true;
      if (t.edge[2] && tv[2].edgeFlag) emitLine(tv[2], tv[0]);
      if (t.edge[0] && tv[0].edgeFlag) emitLine(tv[0], tv[1]);
      if (t.edge[1] && tv[1].edgeFlag) emitLine(tv[1], tv[2]);
      return;
    case GL_POINT:
      for (int i = 0; i < 3; ++i)
        if (t.edge[i] && tv[i].edgeFlag) emitPoint(tv[i]);
      return;
    default:
      emitTriangle(tv[0], tv[1], tv[2]);
      return;
  }
}

void SelectFeedbackPipeline::line(const ProcessedVertex& a, const ProcessedVertex& b) {
  ProcessedVertex ca, cb;
  if (!clipper_.clipLine(a, b, ca, cb)) return;
  // The flat-shade stage (present with an unfilled mode) gives the line its last vertex's colour.
  if (flatStage_) std::memcpy(ca.front, cb.front, sizeof(ca.front));
  emitLine(ca, cb);
}

void SelectFeedbackPipeline::point(const ProcessedVertex& a) {
  if (a.clipMask == 0) emitPoint(a);  // points are clipped by their centre
}

// ---------------------------------------------------------------- the select / feedback stage

void SelectFeedbackPipeline::emitVertex(const ProcessedVertex& v) {
  if (select_) {
    s_.hit(v.window[2]);
    return;
  }
  // GL window coordinates from the Y-down ones; w back from the stored 1/w.
  const float window[4] = {v.window[0], height_ - v.window[1], v.window[2], 1.0f / v.window[3]};
  // The vertex stage's clamped colour (a colour the batch did not vary is still unclamped here).
  float color[4];
  for (int i = 0; i < 4; ++i) color[i] = d_.clampVertexColor ? refmath::clampVertexColor(v.front[0][i]) : v.front[0][i];
  s_.vertex(window, color, v.texCoord);
}

void SelectFeedbackPipeline::emitTriangle(const ProcessedVertex& a, const ProcessedVertex& b,
                                          const ProcessedVertex& c) {
  if (!select_) {
    s_.token(static_cast<float>(GL_POLYGON_TOKEN));
    s_.token(3.0f);
  }
  emitVertex(a);
  emitVertex(b);
  emitVertex(c);
}

void SelectFeedbackPipeline::emitLine(const ProcessedVertex& a, const ProcessedVertex& b) {
  if (!select_) {
    s_.token(static_cast<float>(s_.lineResetPending ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN));
    s_.lineResetPending = false;
  }
  emitVertex(a);
  emitVertex(b);
}

void SelectFeedbackPipeline::emitPoint(const ProcessedVertex& a) {
  if (!select_) s_.token(static_cast<float>(GL_POINT_TOKEN));
  emitVertex(a);
}

}  // namespace fgl::select
