// A Bezier surface point with its partial derivatives, for GL_AUTO_NORMAL, by
// the reference's de Casteljau scheme (Mesa's _math_de_casteljau_surf): one
// component at a time, the intermediate points in the map's scratch (rows of
// vorder values after the control points), bilinear steps while both
// directions have points left, linear steps in the longer direction after,
// the derivatives taken from the last step's differences. Same operation
// order as the reference so every float rounds alike.
#include <algorithm>

#include "eval/eval_state.hpp"

namespace fgl::eval {
namespace {

struct Grid2 {
  float* cn;
  float* dcn;
  int dim, uinc, vorder;
  float& cp(int i, int j, int k) const { return cn[i * uinc + j * dim + k]; }
  float& d(int i, int j) const { return dcn[i * vorder + j]; }
};

// Both orders at most 2 and equal: one bilinear step gives everything.
void bilinearOnly(const Grid2& g, int k, float u, float v, float* out, float* du, float* dv) {
  const float us = 1.0f - u, vs = 1.0f - v;
  du[k] = vs * (g.cp(1, 0, k) - g.cp(0, 0, k)) + v * (g.cp(1, 1, k) - g.cp(0, 1, k));
  dv[k] = us * (g.cp(0, 1, k) - g.cp(0, 0, k)) + u * (g.cp(1, 1, k) - g.cp(1, 0, k));
  out[k] = us * (vs * g.cp(0, 0, k) + v * g.cp(0, 1, k)) + u * (vs * g.cp(1, 0, k) + v * g.cp(1, 1, k));
}

// uorder < 3 and uorder < vorder: row 0 carries the point, row 1 the u difference, reduced along v.
void shortU(const Grid2& g, int k, int minorder, float u, float v, float* out, float* du, float* dv) {
  const float us = 1.0f - u, vs = 1.0f - v;
  const int vorder = g.vorder;
  g.d(1, 0) = g.cp(1, 0, k) - g.cp(0, 0, k);
  g.d(0, 0) = us * g.cp(0, 0, k) + u * g.cp(1, 0, k);
  for (int j = 0; j < vorder - 1; ++j) {
    g.d(1, j + 1) = g.cp(1, j + 1, k) - g.cp(0, j + 1, k);
    g.d(1, j) = vs * g.d(1, j) + v * g.d(1, j + 1);
    g.d(0, j + 1) = us * g.cp(0, j + 1, k) + u * g.cp(1, j + 1, k);
    g.d(0, j) = vs * g.d(0, j) + v * g.d(0, j + 1);
  }
  for (int h = minorder; h < vorder - 1; ++h)
    for (int j = 0; j < vorder - h; ++j) {
      g.d(1, j) = vs * g.d(1, j) + v * g.d(1, j + 1);
      g.d(0, j) = vs * g.d(0, j) + v * g.d(0, j + 1);
    }
  dv[k] = g.d(0, 1) - g.d(0, 0);
  du[k] = vs * g.d(1, 0) + v * g.d(1, 1);
  out[k] = vs * g.d(0, 0) + v * g.d(0, 1);
}

// vorder < 3 and vorder < uorder: column 0 the point, column 1 the v difference, reduced along u.
void shortV(const Grid2& g, int k, int minorder, int uorder, float u, float v, float* out, float* du, float* dv) {
  const float us = 1.0f - u, vs = 1.0f - v;
  g.d(0, 1) = g.cp(0, 1, k) - g.cp(0, 0, k);
  g.d(0, 0) = vs * g.cp(0, 0, k) + v * g.cp(0, 1, k);
  for (int i = 0; i < uorder - 1; ++i) {
    g.d(i + 1, 1) = g.cp(i + 1, 1, k) - g.cp(i + 1, 0, k);
    g.d(i, 1) = us * g.d(i, 1) + u * g.d(i + 1, 1);
    g.d(i + 1, 0) = vs * g.cp(i + 1, 0, k) + v * g.cp(i + 1, 1, k);
    g.d(i, 0) = us * g.d(i, 0) + u * g.d(i + 1, 0);
  }
  for (int h = minorder; h < uorder - 1; ++h)
    for (int i = 0; i < uorder - h; ++i) {
      g.d(i, 1) = us * g.d(i, 1) + u * g.d(i + 1, 1);
      g.d(i, 0) = us * g.d(i, 0) + u * g.d(i + 1, 0);
    }
  du[k] = g.d(1, 0) - g.d(0, 0);
  dv[k] = us * g.d(0, 1) + u * g.d(1, 1);
  out[k] = us * g.d(0, 0) + u * g.d(1, 0);
}

// Both orders >= 3: bilinear steps until two points are left in the shorter direction.
void bilinearSteps(const Grid2& g, int k, int minorder, int uorder, float u, float v) {
  const float us = 1.0f - u, vs = 1.0f - v;
  const int vorder = g.vorder;
  for (int i = 0; i < uorder - 1; ++i) {
    g.d(i, 0) = us * g.cp(i, 0, k) + u * g.cp(i + 1, 0, k);
    for (int j = 0; j < vorder - 1; ++j) {
      g.d(i, j + 1) = us * g.cp(i, j + 1, k) + u * g.cp(i + 1, j + 1, k);
      g.d(i, j) = vs * g.d(i, j) + v * g.d(i, j + 1);
    }
  }
  for (int h = 2; h < minorder - 1; ++h)
    for (int i = 0; i < uorder - h; ++i) {
      g.d(i, 0) = us * g.d(i, 0) + u * g.d(i + 1, 0);
      for (int j = 0; j < vorder - h; ++j) {
        g.d(i, j + 1) = us * g.d(i, j + 1) + u * g.d(i + 1, j + 1);
        g.d(i, j) = vs * g.d(i, j) + v * g.d(i, j + 1);
      }
    }
}

}  // namespace

void bezierSurfaceDerivs(float* cn, float* out, float* du, float* dv, float u, float v, int dim, int uorder,
                         int vorder) {
  const Grid2 g{cn, cn + uorder * vorder * dim, dim, vorder * dim, vorder};
  const float us = 1.0f - u, vs = 1.0f - v;
  const int minorder = std::min(uorder, vorder);
  for (int k = 0; k < dim; ++k) {
    if (minorder < 3) {
      if (uorder == vorder)
        bilinearOnly(g, k, u, v, out, du, dv);
      else if (minorder == uorder)
        shortU(g, k, minorder, u, v, out, du, dv);
      else
        shortV(g, k, minorder, uorder, u, v, out, du, dv);
      continue;
    }
    bilinearSteps(g, k, minorder, uorder, u, v);
    if (uorder == vorder) {
      du[k] = vs * (g.d(1, 0) - g.d(0, 0)) + v * (g.d(1, 1) - g.d(0, 1));
      dv[k] = us * (g.d(0, 1) - g.d(0, 0)) + u * (g.d(1, 1) - g.d(1, 0));
      out[k] = us * (vs * g.d(0, 0) + v * g.d(0, 1)) + u * (vs * g.d(1, 0) + v * g.d(1, 1));
    } else if (minorder == uorder) {
      // Two rows left: finish u (row 0 the point, row 2 the u difference), then reduce along v.
      g.d(2, 0) = g.d(1, 0) - g.d(0, 0);
      g.d(0, 0) = us * g.d(0, 0) + u * g.d(1, 0);
      for (int j = 0; j < vorder - 1; ++j) {
        g.d(2, j + 1) = g.d(1, j + 1) - g.d(0, j + 1);
        g.d(2, j) = vs * g.d(2, j) + v * g.d(2, j + 1);
        g.d(0, j + 1) = us * g.d(0, j + 1) + u * g.d(1, j + 1);
        g.d(0, j) = vs * g.d(0, j) + v * g.d(0, j + 1);
      }
      for (int h = minorder; h < vorder - 1; ++h)
        for (int j = 0; j < vorder - h; ++j) {
          g.d(2, j) = vs * g.d(2, j) + v * g.d(2, j + 1);
          g.d(0, j) = vs * g.d(0, j) + v * g.d(0, j + 1);
        }
      dv[k] = g.d(0, 1) - g.d(0, 0);
      du[k] = vs * g.d(2, 0) + v * g.d(2, 1);
      out[k] = vs * g.d(0, 0) + v * g.d(0, 1);
    } else {
      // Two columns left: finish v (column 0 the point, column 2 the v difference), then reduce along u.
      g.d(0, 2) = g.d(0, 1) - g.d(0, 0);
      g.d(0, 0) = vs * g.d(0, 0) + v * g.d(0, 1);
      for (int i = 0; i < uorder - 1; ++i) {
        g.d(i + 1, 2) = g.d(i + 1, 1) - g.d(i + 1, 0);
        g.d(i, 2) = us * g.d(i, 2) + u * g.d(i + 1, 2);
        g.d(i + 1, 0) = vs * g.d(i + 1, 0) + v * g.d(i + 1, 1);
        g.d(i, 0) = us * g.d(i, 0) + u * g.d(i + 1, 0);
      }
      for (int h = minorder; h < uorder - 1; ++h)
        for (int i = 0; i < uorder - h; ++i) {
          g.d(i, 2) = us * g.d(i, 2) + u * g.d(i + 1, 2);
          g.d(i, 0) = us * g.d(i, 0) + u * g.d(i + 1, 0);
        }
      du[k] = g.d(1, 0) - g.d(0, 0);
      dv[k] = us * g.d(0, 2) + u * g.d(1, 2);
      out[k] = us * g.d(0, 0) + u * g.d(1, 0);
    }
  }
}

}  // namespace fgl::eval
