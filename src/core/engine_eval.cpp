// Evaluators: glMap1/glMap2, glGetMap, glMapGrid, glEvalCoord, glEvalPoint,
// glEvalMesh, with the reference's error order and arithmetic (Mesa's
// main/eval.c, vbo/vbo_exec_eval.c, the EvalMesh/EvalPoint loops of draw.c and
// vbo_exec_api.c, and dlist.c's compiled forms).
//
// An evaluated vertex takes the evaluated colour / normal / texture coordinate
// and the current values of everything else; the current values themselves
// are left as they were (the reference saves and restores its current vertex
// around the evaluation). The evaluated colour still makes the batch's colour
// per-vertex, as the reference's vertex format gains the attribute.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "core/engine.hpp"

namespace fgl {
namespace {

using eval::components;
using eval::kMaxOrder;

// Beyond these an evaluator mesh records GL_OUT_OF_MEMORY instead of drawing:
// vertices in one glBegin/glEnd (the batch holds them all), and evaluations
// plus primitives in one mesh (bounds the time of absurd grids).
constexpr int64_t kMaxMeshPrimitiveVertices = int64_t(1) << 22;
constexpr int64_t kMaxMeshWork = int64_t(1) << 25;
// A mesh flushes between its strips once this many vertices are buffered.
constexpr size_t kMeshFlushVertices = size_t(1) << 16;

// The map of each attribute that the enables select (the reference's priority:
// the largest texture coordinate map, GL_MAP*_VERTEX_4 over _3). -1: none.
struct Selected {
  int color = -1, normal = -1, texCoord = -1, vertex = -1;
};

constexpr int kColor = 0, kNormal = 2, kTex1 = 3, kVertex3 = 7;

}  // namespace

bool Engine::evalEnabled(GLenum cap) const {
  const int i = TrackedCaps::indexOf(cap);
  return i >= 0 && st_.trackedCaps.enabled[static_cast<size_t>(i)];
}

// ---------------------------------------------------------------- maps

template <class T>
void Engine::map1Impl(GLenum target, float u1, float u2, GLint stride, GLint order, const T* points) {
  if (compile_.active) {
    // The reference copies the points now with the given stride, unchecked,
    // and replays glMap1f with the packed stride; the errors come at execution.
    // (Points it could not copy safely replay as a null pointer.)
    const int k = components(target);
    const bool copy = points && k > 0 && order >= 1 && order <= kMaxOrder && stride >= 0;
    auto packed = std::make_shared<const std::vector<float>>(copy ? eval::copyPoints1(k, stride, order, points)
                                                                  : std::vector<float>{});
    if (!recordCompiled([=](Engine& e) { e.map1(target, u1, u2, k, order, copy ? packed->data() : nullptr); }))
      return;
  }
  if (rejectInsideBeginEnd()) return;
  if (u1 == u2) return recordError(GL_INVALID_VALUE);
  if (order < 1 || order > kMaxOrder) return recordError(GL_INVALID_VALUE);
  if (!points) return recordError(GL_INVALID_VALUE);
  const int k = components(target);
  if (k == 0) return recordError(GL_INVALID_ENUM);
  if (stride < k) return recordError(GL_INVALID_VALUE);
  const int index = eval::mapIndex1(target);
  if (index < 0) return recordError(GL_INVALID_ENUM);  // a GL_MAP2_* target
  std::vector<float> packed = eval::copyPoints1(k, stride, order, points);
  flushVertices();
  touchAttribGroups(GL_EVAL_BIT);
  eval::Map1& m = eval_.map1[static_cast<size_t>(index)];
  m.order = order;
  m.u1 = u1;
  m.u2 = u2;
  m.du = 1.0f / (u2 - u1);
  m.points = std::move(packed);
}

void Engine::map1(GLenum target, float u1, float u2, GLint stride, GLint order, const float* points) {
  map1Impl(target, u1, u2, stride, order, points);
}
void Engine::map1(GLenum target, float u1, float u2, GLint stride, GLint order, const double* points) {
  map1Impl(target, u1, u2, stride, order, points);
}

template <class T>
void Engine::map2Impl(GLenum target, float u1, float u2, GLint ustride, GLint uorder, float v1, float v2,
                      GLint vstride, GLint vorder, const T* points) {
  if (compile_.active) {
    const int k = components(target);
    const bool copy = points && k > 0 && uorder >= 1 && uorder <= kMaxOrder && vorder >= 1 && vorder <= kMaxOrder &&
                      ustride >= 0 && vstride >= 0;
    auto packed = std::make_shared<const std::vector<float>>(
        copy ? eval::copyPoints2(k, ustride, uorder, vstride, vorder, points) : std::vector<float>{});
    if (!recordCompiled([=](Engine& e) {
          e.map2(target, u1, u2, k * vorder, uorder, v1, v2, k, vorder, copy ? packed->data() : nullptr);
        }))
      return;
  }
  if (rejectInsideBeginEnd()) return;
  if (u1 == u2 || v1 == v2) return recordError(GL_INVALID_VALUE);
  if (uorder < 1 || uorder > kMaxOrder || vorder < 1 || vorder > kMaxOrder) return recordError(GL_INVALID_VALUE);
  const int k = components(target);
  if (k == 0) return recordError(GL_INVALID_ENUM);
  if (ustride < k || vstride < k) return recordError(GL_INVALID_VALUE);
  const int index = eval::mapIndex2(target);
  if (index < 0) return recordError(GL_INVALID_ENUM);  // a GL_MAP1_* target
  // The reference does not reject a null pointer here: the map is then left
  // without points (it would crash evaluating it; fixedgl evaluates nothing).
  std::vector<float> buffer;
  if (points) buffer = eval::surfaceBuffer(eval::copyPoints2(k, ustride, uorder, vstride, vorder, points), k, uorder, vorder);
  flushVertices();
  touchAttribGroups(GL_EVAL_BIT);
  eval::Map2& m = eval_.map2[static_cast<size_t>(index)];
  m.uorder = uorder;
  m.vorder = vorder;
  m.u1 = u1;
  m.u2 = u2;
  m.du = 1.0f / (u2 - u1);
  m.v1 = v1;
  m.v2 = v2;
  m.dv = 1.0f / (v2 - v1);
  m.hasPoints = points != nullptr;
  m.buffer = std::move(buffer);
}

void Engine::map2(GLenum target, float u1, float u2, GLint ustride, GLint uorder, float v1, float v2, GLint vstride,
                  GLint vorder, const float* points) {
  map2Impl(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}
void Engine::map2(GLenum target, float u1, float u2, GLint ustride, GLint uorder, float v1, float v2, GLint vstride,
                  GLint vorder, const double* points) {
  map2Impl(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}

template <class T>
void Engine::getMapImpl(GLenum target, GLenum query, T* v) {
  if (rejectInsideBeginEnd()) return;
  const int comps = components(target);
  if (comps == 0) return recordError(GL_INVALID_ENUM);
  if (query != GL_COEFF && query != GL_ORDER && query != GL_DOMAIN) return recordError(GL_INVALID_ENUM);
  if (!v) return;
  // Floats reach an integer query rounded (lroundf, as the reference); orders are exact.
  auto value = [](float x) -> T {
    if constexpr (std::is_same_v<T, GLint>)
      return static_cast<GLint>(std::lroundf(x));
    else
      return static_cast<T>(x);
  };
  const int i1 = eval::mapIndex1(target);
  if (i1 >= 0) {
    const eval::Map1& m = eval_.map1[static_cast<size_t>(i1)];
    if (query == GL_COEFF) {
      for (size_t i = 0; i < m.points.size(); ++i) v[i] = value(m.points[i]);
    } else if (query == GL_ORDER) {
      v[0] = static_cast<T>(m.order);
    } else {
      v[0] = value(m.u1);
      v[1] = value(m.u2);
    }
    return;
  }
  const eval::Map2& m = eval_.map2[static_cast<size_t>(eval::mapIndex2(target))];
  if (query == GL_COEFF) {
    if (!m.hasPoints) return;
    const size_t n = static_cast<size_t>(m.uorder) * static_cast<size_t>(m.vorder) * static_cast<size_t>(comps);
    for (size_t i = 0; i < n; ++i) v[i] = value(m.buffer[i]);
  } else if (query == GL_ORDER) {
    v[0] = static_cast<T>(m.uorder);
    v[1] = static_cast<T>(m.vorder);
  } else {
    v[0] = value(m.u1);
    v[1] = value(m.u2);
    v[2] = value(m.v1);
    v[3] = value(m.v2);
  }
}

void Engine::getMap(GLenum target, GLenum query, GLfloat* v) { getMapImpl(target, query, v); }
void Engine::getMap(GLenum target, GLenum query, GLdouble* v) { getMapImpl(target, query, v); }
void Engine::getMap(GLenum target, GLenum query, GLint* v) { getMapImpl(target, query, v); }

// ---------------------------------------------------------------- grids

void Engine::mapGrid1(GLint un, float u1, float u2) {
  FGL_COMPILED(mapGrid1(un, u1, u2));
  if (rejectInsideBeginEnd()) return;
  if (un < 1) return recordError(GL_INVALID_VALUE);
  flushVertices();
  touchAttribGroups(GL_EVAL_BIT);
  eval::Grid& g = eval_.grid;
  g.un1 = un;
  g.u11 = u1;
  g.u12 = u2;
  g.du1 = (u2 - u1) / static_cast<float>(un);
}

void Engine::mapGrid2(GLint un, float u1, float u2, GLint vn, float v1, float v2) {
  FGL_COMPILED(mapGrid2(un, u1, u2, vn, v1, v2));
  if (rejectInsideBeginEnd()) return;
  if (un < 1 || vn < 1) return recordError(GL_INVALID_VALUE);
  flushVertices();
  touchAttribGroups(GL_EVAL_BIT);
  eval::Grid& g = eval_.grid;
  g.un2 = un;
  g.u21 = u1;
  g.u22 = u2;
  g.du2 = (u2 - u1) / static_cast<float>(un);
  g.vn2 = vn;
  g.v21 = v1;
  g.v22 = v2;
  g.dv2 = (v2 - v1) / static_cast<float>(vn);
}

// ---------------------------------------------------------------- evaluation

namespace {

template <class Enabled>
Selected selectMaps(bool two, const Enabled& enabled) {
  const GLenum base = two ? GL_MAP2_COLOR_4 : GL_MAP1_COLOR_4;
  auto on = [&](int index) { return enabled(base + static_cast<GLenum>(index)); };
  Selected s;
  if (on(kColor)) s.color = kColor;
  for (int t = kTex1 + 3; t >= kTex1; --t)
    if (on(t)) {
      s.texCoord = t;
      break;
    }
  if (on(kNormal)) s.normal = kNormal;
  if (on(kVertex3 + 1))
    s.vertex = kVertex3 + 1;
  else if (on(kVertex3))
    s.vertex = kVertex3;
  return s;
}

RawVertex currentVertex(const GLState& st) {
  RawVertex v;
  v.position[0] = v.position[1] = v.position[2] = 0;
  v.position[3] = 1;
  std::memcpy(v.color, st.current.color.data(), sizeof(v.color));
  std::memcpy(v.secondaryColor, st.current.secondaryColor.data(), sizeof(v.secondaryColor));
  std::memcpy(v.normal, st.current.normal.data(), sizeof(v.normal));
  std::memcpy(v.texCoord, st.current.texCoord.data(), sizeof(v.texCoord));
  v.edgeFlag = st.current.edgeFlag;
  return v;
}

// Where an evaluated attribute goes: all four components of the evaluation
// (those the map does not give are 0, 0, 0, 1), three for the normal.
void store(RawVertex& v, int index, const float data[4]) {
  if (index == kColor)
    std::memcpy(v.color, data, sizeof(v.color));
  else if (index == kNormal)
    std::memcpy(v.normal, data, sizeof(v.normal));
  else
    std::memcpy(v.texCoord, data, sizeof(v.texCoord));
}

}  // namespace

// The vertex format change an evaluation makes, then the vertex itself
// (inside glBegin/glEnd only: elsewhere a vertex has no effect).
void Engine::emitEvaluated(RawVertex& v, bool colorEvaluated, bool hasVertex) {
  if (colorEvaluated && !formatHasColor_) {
    if (!inBeginEnd_ && !prims_.empty()) flushVerticesKeepFormat();
    formatHasColor_ = true;
  }
  if (!hasVertex || !inBeginEnd_) return;
  formatHasPosition_ = true;
  batch_.push_back(v);
}

void Engine::evalCoord1(float u) {
  if (compile_.active) {
    // Valid inside glBegin/glEnd; a compiled block is cut there (the reference's dlist fallback).
    if (!recordCompiled([u](Engine& e) { e.evalCoord1(u); }, true)) return;
    compile_.active = false;
    evalCoord1(u);
    compile_.active = true;
    return;
  }
  const Selected s = selectMaps(false, [this](GLenum cap) { return evalEnabled(cap); });
  RawVertex v = currentVertex(st_);
  for (const int index : {s.color, s.normal, s.texCoord}) {
    if (index < 0) continue;
    const eval::Map1& m = eval_.map1[static_cast<size_t>(index)];
    if (m.points.empty()) continue;
    const float uu = (u - m.u1) * m.du;
    float data[4] = {0, 0, 0, 1};
    eval::bezierCurve(m.points.data(), data, uu, components(GL_MAP1_COLOR_4 + static_cast<GLenum>(index)), m.order);
    store(v, index, data);
  }
  bool hasVertex = false;
  if (s.vertex >= 0) {
    const eval::Map1& m = eval_.map1[static_cast<size_t>(s.vertex)];
    if (!m.points.empty()) {
      const float uu = (u - m.u1) * m.du;
      eval::bezierCurve(m.points.data(), v.position, uu, s.vertex == kVertex3 ? 3 : 4, m.order);
      hasVertex = true;
    }
  }
  emitEvaluated(v, s.color >= 0, hasVertex);
}

void Engine::evalCoord2(float u, float w) {
  if (compile_.active) {
    if (!recordCompiled([u, w](Engine& e) { e.evalCoord2(u, w); }, true)) return;
    compile_.active = false;
    evalCoord2(u, w);
    compile_.active = true;
    return;
  }
  const Selected s = selectMaps(true, [this](GLenum cap) { return evalEnabled(cap); });
  RawVertex v = currentVertex(st_);
  for (const int index : {s.color, s.normal, s.texCoord}) {
    if (index < 0) continue;
    eval::Map2& m = eval_.map2[static_cast<size_t>(index)];
    if (!m.hasPoints) continue;
    const float uu = (u - m.u1) * m.du;
    const float vv = (w - m.v1) * m.dv;
    float data[4] = {0, 0, 0, 1};
    eval::bezierSurface(m.buffer.data(), data, uu, vv, components(GL_MAP2_COLOR_4 + static_cast<GLenum>(index)),
                        m.uorder, m.vorder);
    store(v, index, data);
  }
  bool hasVertex = false;
  if (s.vertex >= 0 && eval_.map2[static_cast<size_t>(s.vertex)].hasPoints) {
    eval::Map2& m = eval_.map2[static_cast<size_t>(s.vertex)];
    const int dim = s.vertex == kVertex3 ? 3 : 4;
    const float uu = (u - m.u1) * m.du;
    const float vv = (w - m.v1) * m.dv;
    float* p = v.position;
    if (evalEnabled(GL_AUTO_NORMAL)) {
      // The normal is du x dv of the surface (for a rational one, of the
      // numerators' derivatives times w minus w's times the point), normalised.
      float du[4] = {0, 0, 0, 0}, dv[4] = {0, 0, 0, 0};
      eval::bezierSurfaceDerivs(m.buffer.data(), p, du, dv, uu, vv, dim, m.uorder, m.vorder);
      if (dim == 4) {
        for (int k = 0; k < 3; ++k) du[k] = du[k] * p[3] - du[3] * p[k];
        for (int k = 0; k < 3; ++k) dv[k] = dv[k] * p[3] - dv[3] * p[k];
      }
      float n[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
      const float len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
      if (len2 != 0.0f) {
        const float inv = 1.0f / std::sqrt(len2);
        for (float& c : n) c *= inv;
      }
      std::memcpy(v.normal, n, sizeof(n));
    } else {
      eval::bezierSurface(m.buffer.data(), p, uu, vv, dim, m.uorder, m.vorder);
    }
    hasVertex = true;
  }
  emitEvaluated(v, s.color >= 0, hasVertex);
}

void Engine::evalPoint1(GLint i) {
  if (compile_.active) {
    if (!recordCompiled([i](Engine& e) { e.evalPoint1(i); }, true)) return;
    compile_.active = false;
    evalPoint1(i);
    compile_.active = true;
    return;
  }
  // The reference recomputes the step here (not glMapGrid's stored one).
  const eval::Grid& g = eval_.grid;
  const float du = (g.u12 - g.u11) / static_cast<float>(g.un1);
  evalCoord1(static_cast<float>(i) * du + g.u11);
}

void Engine::evalPoint2(GLint i, GLint j) {
  if (compile_.active) {
    if (!recordCompiled([i, j](Engine& e) { e.evalPoint2(i, j); }, true)) return;
    compile_.active = false;
    evalPoint2(i, j);
    compile_.active = true;
    return;
  }
  const eval::Grid& g = eval_.grid;
  const float du = (g.u22 - g.u21) / static_cast<float>(g.un2);
  const float dv = (g.v22 - g.v21) / static_cast<float>(g.vn2);
  const float u = static_cast<float>(i) * du + g.u21;
  const float v = static_cast<float>(j) * dv + g.v21;
  evalCoord2(u, v);
}

// ---------------------------------------------------------------- meshes

// glEvalMesh1: one glBegin/glEnd of GL_POINTS or GL_LINE_STRIP over the grid,
// the parameter advanced by repeated addition of glMapGrid1's step (in float,
// as the reference: the last point need not land on u2 exactly).
void Engine::evalMesh1(GLenum mode, GLint i1, GLint i2) {
  if (compile_.active) {
    if (!recordCompiled([=](Engine& e) { e.evalMesh1(mode, i1, i2); })) return;
    compile_.active = false;
    evalMesh1(mode, i1, i2);
    compile_.active = true;
    return;
  }
  if (rejectInsideBeginEnd()) return;
  GLenum prim = GL_POINTS;
  if (mode == GL_LINE)
    prim = GL_LINE_STRIP;
  else if (mode != GL_POINT)
    return recordError(GL_INVALID_ENUM);
  if (!evalEnabled(GL_MAP1_VERTEX_4) && !evalEnabled(GL_MAP1_VERTEX_3)) return;  // no effect, no error
  const int64_t n = std::max<int64_t>(0, int64_t(i2) - i1 + 1);
  if (n > kMaxMeshPrimitiveVertices) return recordError(GL_OUT_OF_MEMORY);
  const eval::Grid& g = eval_.grid;
  const float du = g.du1;
  float u = g.u11 + static_cast<float>(i1) * du;
  begin(prim);
  for (int64_t i = 0; i < n; ++i, u += du) evalCoord1(u);
  end();
}

// glEvalMesh2 as the reference draws it: GL_POINT one GL_POINTS block row by
// row; GL_LINE a line strip per row then one per column; GL_FILL a triangle
// strip per row pair, each pair of vertices (u, v) then (u, v + dv).
void Engine::evalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  if (compile_.active) {
    if (!recordCompiled([=](Engine& e) { e.evalMesh2(mode, i1, i2, j1, j2); })) return;
    compile_.active = false;
    evalMesh2(mode, i1, i2, j1, j2);
    compile_.active = true;
    return;
  }
  if (rejectInsideBeginEnd()) return;
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) return recordError(GL_INVALID_ENUM);
  if (!evalEnabled(GL_MAP2_VERTEX_4) && !evalEnabled(GL_MAP2_VERTEX_3)) return;
  const int64_t ni = std::max<int64_t>(0, int64_t(i2) - i1 + 1), nj = std::max<int64_t>(0, int64_t(j2) - j1 + 1);
  const int64_t rows = std::max<int64_t>(0, int64_t(j2) - j1);  // GL_FILL's strips
  // Counts up to 2^32 each: multiply and add saturating, so nothing overflows.
  constexpr int64_t kBig = int64_t(1) << 40;
  auto mul = [](int64_t a, int64_t b) { return a != 0 && b > kBig / a ? kBig : a * b; };
  int64_t perPrimitive = 0, work = 0;
  switch (mode) {
    case GL_POINT: perPrimitive = work = mul(ni, nj); break;
    case GL_LINE: perPrimitive = ni && nj ? std::max(ni, nj) : 0; work = mul(nj, ni + 1) + mul(ni, nj + 1); break;
    default: perPrimitive = rows ? 2 * ni : 0; work = mul(rows, 2 * ni + 1); break;
  }
  if (perPrimitive > kMaxMeshPrimitiveVertices || work > kMaxMeshWork) return recordError(GL_OUT_OF_MEMORY);
  const eval::Grid& g = eval_.grid;
  const float du = g.du2, dv = g.dv2;
  const float v1 = g.v21 + static_cast<float>(j1) * dv;
  const float u1 = g.u21 + static_cast<float>(i1) * du;
  // Between strips a large mesh draws what it buffered (the reference's vertex
  // buffer wraps far more often; the vertex format stays).
  auto strip = [&](GLenum prim, const auto& body) {
    begin(prim);
    body();
    end();
    if (batch_.size() >= kMeshFlushVertices) flushVerticesKeepFormat();
  };
  if (mode == GL_POINT) {
    strip(GL_POINTS, [&] {
      float v = v1;
      for (int64_t j = 0; j < nj; ++j, v += dv) {
        float u = u1;
        for (int64_t i = 0; i < ni; ++i, u += du) evalCoord2(u, v);
      }
    });
  } else if (mode == GL_LINE) {
    float v = v1;
    for (int64_t j = 0; j < nj; ++j, v += dv)
      strip(GL_LINE_STRIP, [&] {
        float u = u1;
        for (int64_t i = 0; i < ni; ++i, u += du) evalCoord2(u, v);
      });
    float u = u1;
    for (int64_t i = 0; i < ni; ++i, u += du)
      strip(GL_LINE_STRIP, [&] {
        float vv = v1;
        for (int64_t j = 0; j < nj; ++j, vv += dv) evalCoord2(u, vv);
      });
  } else {
    float v = v1;
    for (int64_t j = 0; j < rows; ++j, v += dv)
      strip(GL_TRIANGLE_STRIP, [&] {
        float u = u1;
        for (int64_t i = 0; i < ni; ++i, u += du) {
          evalCoord2(u, v);
          evalCoord2(u, v + dv);
        }
      });
  }
}

}  // namespace fgl
