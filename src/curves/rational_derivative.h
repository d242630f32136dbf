// The derivative of a rational curve C = A / w from the derivatives of its homogeneous form.
#pragma once
#include <array>
#include <vector>

#include "og/curves/spline_core.h"

namespace og::curves {

// a[0 … order]: A and its derivatives, the weight last. Leibniz on A = w·C gives
// C^(k) = (A^(k) − Σ_{j=1..k} binom(k, j) w^(j) C^(k−j)) / w.
template <int D>
std::array<Real, D - 1> RationalDerivative(const HPoint<D>* a, int order) {
  constexpr int kDim = D - 1;
  std::array<std::array<Real, kDim>, 8> small{};
  std::vector<std::array<Real, kDim>> big;
  std::array<Real, kDim>* c = small.data();
  if (order >= static_cast<int>(small.size())) {
    big.resize(static_cast<std::size_t>(order + 1));
    c = big.data();
  }
  const Real w = a[0][kDim];
  for (int k = 0; k <= order; ++k) {
    Real binom = 1;
    for (int i = 0; i < kDim; ++i) c[k][i] = a[k][i];
    for (int j = 1; j <= k; ++j) {
      binom = binom * (k - j + 1) / j;
      for (int i = 0; i < kDim; ++i) c[k][i] -= binom * a[j][kDim] * c[k - j][i];
    }
    for (int i = 0; i < kDim; ++i) c[k][i] /= w;
  }
  return c[order];
}

}  // namespace og::curves
