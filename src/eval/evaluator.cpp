// Bezier evaluation as the reference does it (Mesa's math/m_eval.c): curves
// and surfaces by a Horner-like scheme in float with running binomial
// coefficients, surfaces with derivatives (GL_AUTO_NORMAL) by de Casteljau
// steps. Every float operation keeps the reference's order (the project is
// built with -ffp-contract=off and the reference's C is not contracted
// either), because a different order rounds differently and moves pixels.
#include <algorithm>

#include "eval/eval_state.hpp"

namespace fgl::eval {
namespace {

// 1/i in float, the factors the reference multiplies the binomial coefficients by.
struct InverseTable {
  std::array<float, kMaxOrder> v{};
  InverseTable() {
    for (int i = 1; i < kMaxOrder; ++i) v[static_cast<size_t>(i)] = 1.0f / static_cast<float>(i);
  }
};
const InverseTable kInverse;

float inverse(int i) { return kInverse.v[static_cast<size_t>(i)]; }

}  // namespace

int components(GLenum target) {
  static constexpr int kComps[kTargets] = {4, 1, 3, 1, 2, 3, 4, 3, 4};  // COLOR_4 INDEX NORMAL TEX1..4 VERTEX_3/4
  int i = mapIndex1(target);
  if (i < 0) i = mapIndex2(target);
  return i < 0 ? 0 : kComps[i];
}

int mapIndex1(GLenum target) {
  return target >= GL_MAP1_COLOR_4 && target <= GL_MAP1_VERTEX_4 ? static_cast<int>(target - GL_MAP1_COLOR_4) : -1;
}

int mapIndex2(GLenum target) {
  return target >= GL_MAP2_COLOR_4 && target <= GL_MAP2_VERTEX_4 ? static_cast<int>(target - GL_MAP2_COLOR_4) : -1;
}

EvalState::EvalState() {
  // The reference's initial maps: order 1 with these single points.
  static constexpr float kVertex[4] = {0, 0, 0, 1}, kNormal[3] = {0, 0, 1}, kIndex[1] = {1}, kColor[4] = {1, 1, 1, 1},
                         kTex[4] = {0, 0, 0, 1};
  static const float* const kInitial[kTargets] = {kColor, kIndex, kNormal, kTex, kTex, kTex, kTex, kVertex, kVertex};
  static constexpr GLenum kMap1[kTargets] = {GL_MAP1_COLOR_4,         GL_MAP1_INDEX,           GL_MAP1_NORMAL,
                                             GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3,
                                             GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3,        GL_MAP1_VERTEX_4};
  for (int i = 0; i < kTargets; ++i) {
    const int n = components(kMap1[i]);
    std::vector<float> p(kInitial[i], kInitial[i] + n);
    map1[static_cast<size_t>(i)].points = p;
    map2[static_cast<size_t>(i)].buffer = surfaceBuffer(std::move(p), n, 1, 1);
  }
}

template <class T>
std::vector<float> copyPoints1(int comps, GLint stride, GLint order, const T* points) {
  std::vector<float> out;
  out.reserve(static_cast<size_t>(order) * static_cast<size_t>(comps));
  for (int64_t i = 0; i < order; ++i)
    for (int k = 0; k < comps; ++k) out.push_back(static_cast<float>(points[i * stride + k]));
  return out;
}

template <class T>
std::vector<float> copyPoints2(int comps, GLint ustride, GLint uorder, GLint vstride, GLint vorder, const T* points) {
  std::vector<float> out;
  out.reserve(static_cast<size_t>(uorder) * static_cast<size_t>(vorder) * static_cast<size_t>(comps));
  for (int64_t i = 0; i < uorder; ++i)
    for (int64_t j = 0; j < vorder; ++j)
      for (int k = 0; k < comps; ++k) out.push_back(static_cast<float>(points[i * ustride + j * vstride + k]));
  return out;
}

template std::vector<float> copyPoints1<float>(int, GLint, GLint, const float*);
template std::vector<float> copyPoints1<double>(int, GLint, GLint, const double*);
template std::vector<float> copyPoints2<float>(int, GLint, GLint, GLint, GLint, const float*);
template std::vector<float> copyPoints2<double>(int, GLint, GLint, GLint, GLint, const double*);

std::vector<float> surfaceBuffer(std::vector<float> packed, int comps, int uorder, int vorder) {
  // The reference's scratch: max(uorder, vorder) points for Horner, uorder*vorder
  // values for de Casteljau (none for 2x2). Its de Casteljau reads one row and
  // column past the points for order-1 directions; the zeroed extra keeps that in bounds.
  const size_t horner = static_cast<size_t>(std::max(uorder, vorder)) * static_cast<size_t>(comps);
  const size_t casteljau = uorder == 2 && vorder == 2 ? 0 : static_cast<size_t>(uorder) * static_cast<size_t>(vorder);
  const size_t extra = std::max(horner, casteljau) + 4 * static_cast<size_t>(kMaxOrder + 2);
  packed.resize(packed.size() + extra, 0.0f);
  return packed;
}

void bezierCurve(const float* cp, float* out, float t, int dim, int order) {
  if (order < 2) {  // a constant
    for (int k = 0; k < dim; ++k) out[k] = cp[k];
    return;
  }
  // out = sum C(n,i) t^i (1-t)^(n-i) P_i, as ((P0 s + c1 t P1) s + c2 t^2 P2) s + ...
  const float s = 1.0f - t;
  float coeff = static_cast<float>(order - 1);
  for (int k = 0; k < dim; ++k) out[k] = s * cp[k] + coeff * t * cp[dim + k];
  float power = t * t;
  for (int i = 2; i < order; ++i) {
    coeff *= static_cast<float>(order - i);
    coeff *= inverse(i);
    const float* p = cp + i * dim;
    for (int k = 0; k < dim; ++k) out[k] = s * out[k] + coeff * power * p[k];
    power *= t;
  }
}

void bezierSurface(float* cn, float* out, float u, float v, int dim, int uorder, int vorder) {
  float* cp = cn + uorder * vorder * dim;  // the scratch after the points
  const int uinc = vorder * dim;
  if (vorder > uorder) {
    if (uorder < 2) return bezierCurve(cn, out, v, dim, vorder);
    // Collapse the u direction first (the shorter one), column by column.
    const float s = 1.0f - u;
    for (int j = 0; j < vorder; ++j) {
      const float* col = cn + j * dim;
      float* q = cp + j * dim;
      float coeff = static_cast<float>(uorder - 1);
      for (int k = 0; k < dim; ++k) q[k] = s * col[k] + coeff * u * col[uinc + k];
      float power = u * u;
      for (int i = 2; i < uorder; ++i) {
        coeff *= static_cast<float>(uorder - i);
        coeff *= inverse(i);
        const float* p = col + i * uinc;
        for (int k = 0; k < dim; ++k) q[k] = s * q[k] + coeff * power * p[k];
        power *= u;
      }
    }
    return bezierCurve(cp, out, v, dim, vorder);
  }
  if (vorder < 2) return bezierCurve(cn, out, u, dim, uorder);
  // Each row (fixed u index) is a curve in v with consecutive points.
  for (int i = 0; i < uorder; ++i) bezierCurve(cn + i * uinc, cp + i * dim, v, dim, vorder);
  bezierCurve(cp, out, u, dim, uorder);
}

}  // namespace fgl::eval
