#include <algorithm>

#include "og/curves/spline_core.h"

namespace og::curves {

namespace {

template <int D>
HPoint<D> Lerp(const HPoint<D>& a, const HPoint<D>& b, Real u) {
  HPoint<D> r;
  for (int c = 0; c < D; ++c) r[c] = (1 - u) * a[c] + u * b[c];
  return r;
}

}  // namespace

template <int D>
HPoint<D> BezierCore<D>::Point(Real u) const {
  // One reusable row instead of the triangle: level r overwrites level r − 1 in place.
  std::array<H, 32> small;
  std::vector<H> big;
  H* row = small.data();
  if (b.size() > small.size()) {
    big = b;
    row = big.data();
  } else {
    std::copy(b.begin(), b.end(), small.begin());
  }
  const int n = Degree();
  for (int r = 1; r <= n; ++r)
    for (int i = 0; i <= n - r; ++i) row[i] = Lerp<D>(row[i], row[i + 1], u);
  return row[0];
}

template <int D>
HPoint<D> BezierCore<D>::Derivative(Real u, int order) const {
  const int n = Degree();
  H zero{};
  if (order > n) return zero;
  // The k-th derivative is n!/(n−k)! times the Bézier curve of the k-th forward differences.
  BezierCore<D> diff;
  diff.b = b;
  Real factor = 1;
  for (int k = 1; k <= order; ++k) {
    for (int i = 0; i + k <= n; ++i)
      for (int c = 0; c < D; ++c) diff.b[i][c] = diff.b[i + 1][c] - diff.b[i][c];
    diff.b.pop_back();
    factor *= n - k + 1;
  }
  H p = diff.Point(u);
  for (int c = 0; c < D; ++c) p[c] *= factor;
  return p;
}

template <int D>
std::vector<std::vector<HPoint<D>>> BezierCore<D>::Construction(Real u) const {
  std::vector<std::vector<H>> levels{b};
  for (int r = 1; r <= Degree(); ++r) {
    const auto& prev = levels.back();
    std::vector<H> next(prev.size() - 1);
    for (std::size_t i = 0; i < next.size(); ++i) next[i] = Lerp<D>(prev[i], prev[i + 1], u);
    levels.push_back(std::move(next));
  }
  return levels;
}

template <int D>
void BezierCore<D>::Split(Real u, bool second_half) {
  const auto levels = Construction(u);
  const int n = Degree();
  for (int r = 0; r <= n; ++r)
    b[static_cast<std::size_t>(r)] = second_half ? levels[static_cast<std::size_t>(r)].back() : levels[static_cast<std::size_t>(r)].front();
}

template <int D>
void BezierCore<D>::ElevateDegree(int times) {
  for (int t = 0; t < times; ++t) {
    const int n = Degree();
    std::vector<H> e(b.size() + 1);
    e.front() = b.front();
    e.back() = b.back();
    // b'_i = i/(n+1) b_{i−1} + (1 − i/(n+1)) b_i: the edges divided in the ratio i : n + 1 − i.
    for (int i = 1; i <= n; ++i) e[static_cast<std::size_t>(i)] = Lerp<D>(b[i], b[i - 1], Real(i) / (n + 1));
    b = std::move(e);
  }
}

template <int D>
void BezierCore<D>::Reverse() {
  std::reverse(b.begin(), b.end());
}

template <int D>
void BezierCore<D>::TaylorCoefficients(std::vector<Real>& coef, Real& center) const {
  const int n = Degree();
  center = 0.5;
  coef.assign(static_cast<std::size_t>((n + 1) * D), 0);
  Real factorial = 1;
  for (int j = 0; j <= n; ++j) {
    if (j > 0) factorial *= j;
    const H d = Derivative(center, j);
    for (int c = 0; c < D; ++c) coef[static_cast<std::size_t>(j * D + c)] = d[c] / factorial;
  }
}

template class BezierCore<2>;
template class BezierCore<3>;
template class BezierCore<4>;

}  // namespace og::curves
