// Evaluator state (glMap1/glMap2 control points, glMapGrid) and the Bezier
// math that evaluates it, in the reference's float operation order.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <vector>

namespace fgl::eval {

// GL_MAX_EVAL_ORDER, the reference's value.
constexpr int kMaxOrder = 30;
// Map targets per dimension: GL_MAP1_COLOR_4 .. GL_MAP1_VERTEX_4 (and the MAP2 ones) are consecutive.
constexpr int kTargets = 9;

// Components of a map target (0: not a target), as glMap/glGetMap count them.
int components(GLenum target);
// 0..kTargets-1 for a GL_MAP1_* target, -1 otherwise (mapIndex2 for GL_MAP2_*).
int mapIndex1(GLenum target);
int mapIndex2(GLenum target);

struct Map1 {
  int order = 1;
  float u1 = 0, u2 = 1;
  // 1 / (u2 - u1). The reference leaves it 0 for the initial maps (never set
  // before the first glMap1), which only matters for order 1: a constant.
  float du = 0;
  std::vector<float> points;  // order * components values; empty: the map has no points
};

struct Map2 {
  int uorder = 1, vorder = 1;
  float u1 = 0, u2 = 1, v1 = 0, v2 = 1;
  float du = 0, dv = 0;  // reciprocals of the domain lengths (0 for the initial maps, as in the reference)
  // uorder * vorder * components control points followed by the scratch space
  // the evaluation writes (the reference keeps both in one allocation, and its
  // algorithms address the scratch relative to the points).
  std::vector<float> buffer;
  bool hasPoints = true;
};

struct Grid {
  GLint un1 = 1;
  float u11 = 0, u12 = 1;
  float du1 = 0;  // (u2 - u1) / un, set by glMapGrid1 only: 0 until then, as in the reference
  GLint un2 = 1, vn2 = 1;
  float u21 = 0, u22 = 1, v21 = 0, v22 = 1;
  float du2 = 0, dv2 = 0;  // likewise set by glMapGrid2 only
};

struct EvalState {
  std::array<Map1, kTargets> map1;
  std::array<Map2, kTargets> map2;
  Grid grid;
  EvalState();
};

// Control points copied into the reference's packed layout (components
// consecutive, then u, and for surfaces v inside u), converted to float.
// Strides and orders must have been checked by the caller (non-negative, order in range).
template <class T>
std::vector<float> copyPoints1(int comps, GLint stride, GLint order, const T* points);
template <class T>
std::vector<float> copyPoints2(int comps, GLint ustride, GLint uorder, GLint vstride, GLint vorder, const T* points);
// The buffer of a 2D map: the packed points plus zeroed scratch of the size the
// evaluation needs (a little more than the reference's, so degenerate orders stay in bounds).
std::vector<float> surfaceBuffer(std::vector<float> packed, int comps, int uorder, int vorder);

// A point of a Bezier curve of `order` control points of `dim` components at t in [0,1].
void bezierCurve(const float* cp, float* out, float t, int dim, int order);
// A point of a Bezier surface; cn is a Map2 buffer (its scratch is overwritten).
void bezierSurface(float* cn, float* out, float u, float v, int dim, int uorder, int vorder);
// A point of a Bezier surface and its partial derivatives (for GL_AUTO_NORMAL),
// by de Casteljau steps; cn is a Map2 buffer (its scratch is overwritten).
void bezierSurfaceDerivs(float* cn, float* out, float* du, float* dv, float u, float v, int dim, int uorder,
                         int vorder);

}  // namespace fgl::eval
