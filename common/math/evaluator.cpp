#include "common/math/evaluator.hpp"

#include <vector>

namespace lab::eval {

void curve(const float* cp, int dim, int order, float t, float* out) {
  // b(t) = sum B_i^n(t) b_i, evaluated as s^n (b_0 + C(n,1) (t/s) b_1 + ...) by Horner's scheme
  // with the binomial coefficients built as it goes (s = 1 - t).
  if (order < 2) {
    for (int k = 0; k < dim; ++k) out[k] = cp[k];
    return;
  }
  float bincoeff = float(order - 1);
  const float s = 1.0f - t;
  for (int k = 0; k < dim; ++k) out[k] = s * cp[k] + bincoeff * t * cp[dim + k];
  float powert = t * t;
  const float* p = cp + 2 * dim;
  for (int i = 2; i < order; ++i, powert *= t, p += dim) {
    bincoeff *= float(order - i);
    bincoeff *= 1.0f / float(i);
    for (int k = 0; k < dim; ++k) out[k] = s * out[k] + bincoeff * powert * p[k];
  }
}

void surface(const float* cp, int dim, int uorder, int vorder, float u, float v, float* out) {
  // Each row of constant u-index is a curve in v; the points they give are a curve in u.
  std::vector<float> rows(size_t(uorder) * size_t(dim));
  for (int i = 0; i < uorder; ++i) curve(cp + size_t(i) * size_t(vorder) * size_t(dim), dim, vorder, v, &rows[size_t(i * dim)]);
  curve(rows.data(), dim, uorder, u, out);
}

// de Casteljau on a polygon of `order` points, keeping the last two points: b(t) and b'(t).
static void casteljau(std::vector<float>& pts, int dim, int order, float t, float* point, float* deriv) {
  const float s = 1.0f - t;
  for (int r = order - 1; r >= 1; --r) {
    if (r == 1) {  // the last level: b'(t) = n (b_1^{n-1} - b_0^{n-1})
      for (int k = 0; k < dim; ++k) deriv[k] = float(order - 1) * (pts[size_t(dim + k)] - pts[size_t(k)]);
    }
    for (int i = 0; i < r; ++i)
      for (int k = 0; k < dim; ++k)
        pts[size_t(i * dim + k)] = s * pts[size_t(i * dim + k)] + t * pts[size_t((i + 1) * dim + k)];
  }
  if (order == 1)
    for (int k = 0; k < dim; ++k) deriv[k] = 0;
  for (int k = 0; k < dim; ++k) point[k] = pts[size_t(k)];
}

void surfaceDerivatives(const float* cp, int dim, int uorder, int vorder, float u, float v, float* point, float* du,
                        float* dv) {
  // Along v in each row: the row's point and v-derivative; then along u over those.
  std::vector<float> rowPoint(size_t(uorder * dim)), rowDv(size_t(uorder * dim)), pts;
  std::vector<float> scratch(static_cast<size_t>(dim));
  for (int i = 0; i < uorder; ++i) {
    pts.assign(cp + size_t(i) * size_t(vorder) * size_t(dim), cp + size_t(i + 1) * size_t(vorder) * size_t(dim));
    casteljau(pts, dim, vorder, v, &rowPoint[size_t(i * dim)], &rowDv[size_t(i * dim)]);
  }
  pts = rowPoint;
  casteljau(pts, dim, uorder, u, point, du);
  pts = rowDv;
  casteljau(pts, dim, uorder, u, dv, scratch.data());
}

}  // namespace lab::eval
