#include <algorithm>
#include <cmath>
#include <sstream>

#include "og/core/error.h"
#include "og/curves/spline_core.h"

namespace og::curves {

namespace {

std::string Num(Real x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

void BasisDerivatives(const std::vector<Real>& t, int r, int p, Real u, int nd, std::vector<Real>& ders) {
  const int w = p + 1;
  // Scratch kept per thread: single-point derivatives allocate nothing after the first call.
  thread_local std::vector<Real> ndu, left, right, a;
  ndu.resize(static_cast<std::size_t>(w * w));
  left.resize(static_cast<std::size_t>(w));
  right.resize(static_cast<std::size_t>(w));
  auto NDU = [&](int i, int j) -> Real& { return ndu[static_cast<std::size_t>(i * w + j)]; };
  NDU(0, 0) = 1;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - t[r + 1 - j];
    right[j] = t[r + j] - u;
    Real saved = 0;
    for (int q = 0; q < j; ++q) {
      NDU(j, q) = right[q + 1] + left[j - q];  // lower triangle: knot differences
      const Real temp = NDU(q, j - 1) / NDU(j, q);
      NDU(q, j) = saved + right[q + 1] * temp;  // upper triangle: basis functions
      saved = left[j - q] * temp;
    }
    NDU(j, j) = saved;
  }
  ders.assign(static_cast<std::size_t>((nd + 1) * w), 0);
  for (int j = 0; j <= p; ++j) ders[j] = NDU(j, p);
  a.resize(static_cast<std::size_t>(2 * w));
  auto A = [&](int s, int j) -> Real& { return a[static_cast<std::size_t>(s * w + j)]; };
  for (int q = 0; q <= p; ++q) {
    int s1 = 0, s2 = 1;
    A(0, 0) = 1;
    for (int kk = 1; kk <= std::min(nd, p); ++kk) {
      Real d = 0;
      const int rk = q - kk, pk = p - kk;
      if (q >= kk) {
        A(s2, 0) = A(s1, 0) / NDU(pk + 1, rk);
        d = A(s2, 0) * NDU(rk, pk);
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (q - 1 <= pk) ? kk - 1 : p - q;
      for (int j = j1; j <= j2; ++j) {
        A(s2, j) = (A(s1, j) - A(s1, j - 1)) / NDU(pk + 1, rk + j);
        d += A(s2, j) * NDU(rk + j, pk);
      }
      if (q <= pk) {
        A(s2, kk) = -A(s1, kk - 1) / NDU(pk + 1, q);
        d += A(s2, kk) * NDU(q, pk);
      }
      ders[static_cast<std::size_t>(kk * w + q)] = d;
      std::swap(s1, s2);
    }
  }
  Real factor = p;
  for (int kk = 1; kk <= std::min(nd, p); ++kk) {
    for (int j = 0; j <= p; ++j) ders[static_cast<std::size_t>(kk * w + j)] *= factor;
    factor *= p - kk;
  }
}

int KnotSpan(const std::vector<Real>& t, int k, int n, Real u) {
  const auto first = t.begin() + (k - 1), last = t.begin() + (n + 2);
  int r = static_cast<int>(std::upper_bound(first, last, u) - t.begin()) - 1;
  r = std::clamp(r, k - 1, n);
  while (r > k - 1 && t[r] == t[r + 1]) --r;  // u at the right end of the domain
  while (r < n && t[r] == t[r + 1]) ++r;      // u before an empty first span
  return r;
}

void CheckKnots(const std::string& name, int order, const std::vector<Real>& knots, int n_points) {
  if (order < 1) throw Error(name + ": the order must be at least 1, got " + std::to_string(order));
  if (n_points < order)
    throw Error(name + ": a spline of order " + std::to_string(order) + " needs at least " + std::to_string(order) +
                " control points, got " + std::to_string(n_points));
  if (static_cast<int>(knots.size()) != n_points + order)
    throw Error(name + ": " + std::to_string(n_points) + " control points of order " + std::to_string(order) +
                " need " + std::to_string(n_points + order) + " knots, got " + std::to_string(knots.size()));
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) throw Error(name + ": knot " + std::to_string(i) + " is not finite");
    if (i > 0 && knots[i] < knots[i - 1])
      throw Error(name + ": the knots must not decrease, but knot " + std::to_string(i) + " = " + Num(knots[i]) +
                  " < knot " + std::to_string(i - 1) + " = " + Num(knots[i - 1]));
  }
  if (!(knots[static_cast<std::size_t>(order - 1)] < knots[static_cast<std::size_t>(n_points)]))
    throw Error(name + ": the domain [t_" + std::to_string(order - 1) + ", t_" + std::to_string(n_points) +
                "] is empty; the knots there must differ");
  for (std::size_t i = 0; i + static_cast<std::size_t>(order) < knots.size(); ++i)
    if (order > 1 && knots[i] == knots[i + static_cast<std::size_t>(order)])
      throw Error(name + ": knot " + Num(knots[i]) + " occurs more than " + std::to_string(order) +
                  " times (the order)");
}

template <int D>
void BSplineCore<D>::Def(const std::string& name, int order, std::vector<Real> knots, std::vector<H> points) {
  const int n_points = static_cast<int>(points.size());
  CheckKnots(name, order, knots, n_points);
  for (int i = 0; i < n_points; ++i)
    for (int c = 0; c < D; ++c)
      if (!std::isfinite(points[static_cast<std::size_t>(i)][c]))
        throw Error(name + ": control point " + std::to_string(i) + " is not finite");
  name_ = name;
  k_ = order;
  t_ = std::move(knots);
  d_ = std::move(points);
  cache_valid_ = false;
}

template <int D>
void BSplineCore<D>::SetPoint(int i, const H& p) {
  d_[static_cast<std::size_t>(i)] = p;
  cache_valid_ = false;
}

template <int D>
void BSplineCore<D>::CheckDomain(Real u) const {
  // The end spans continue a hundredth of the domain beyond it, so that difference quotients
  // at the ends (associated curves, user code) still work; farther out is a mistake.
  const Real slack = 0.01 * (Hi() - Lo());
  if (!(u >= Lo() - slack && u <= Hi() + slack))
    throw Error(name_ + ": the parameter " + Num(u) + " lies outside the domain [" + Num(Lo()) + ", " + Num(Hi()) +
                "]");
}

template <int D>
int BSplineCore<D>::FindSpan(Real u) const {
  return KnotSpan(t_, k_, PointNum() - 1, u);
}

template <int D>
HPoint<D> BSplineCore<D>::DeBoor(Real u) const {
  CheckDomain(u);
  const int r = FindSpan(u), k = k_;
  std::array<H, 32> small;
  std::vector<H> big;
  H* e = small.data();
  if (k > static_cast<int>(small.size())) {
    big.resize(static_cast<std::size_t>(k));
    e = big.data();
  }
  for (int j = 0; j < k; ++j) e[j] = d_[static_cast<std::size_t>(r - k + 1 + j)];
  // Level l replaces d_j^{l−1} by d_j^l from the top down, so one array holds the triangle.
  for (int l = 1; l < k; ++l)
    for (int j = r; j >= r - k + 1 + l; --j) {
      const Real denominator = t_[j + k - l] - t_[j];
      const Real alpha = denominator > 0 ? (u - t_[j]) / denominator : 0;
      H& x = e[j - (r - k + 1)];
      const H& y = e[j - 1 - (r - k + 1)];
      for (int c = 0; c < D; ++c) x[c] = (1 - alpha) * y[c] + alpha * x[c];
    }
  return e[k - 1];
}

template <int D>
void BSplineCore<D>::Derivatives(Real u, int nd, H* out) const {
  CheckDomain(u);
  const int r = FindSpan(u), p = k_ - 1;
  thread_local std::vector<Real> ders;
  BasisDerivatives(t_, r, p, u, std::min(nd, p), ders);
  for (int j = 0; j <= nd; ++j) {
    H sum{};
    if (j <= p)
      for (int i = 0; i <= p; ++i) {
        const Real f = ders[static_cast<std::size_t>(j * (p + 1) + i)];
        const H& d = d_[static_cast<std::size_t>(r - p + i)];
        for (int c = 0; c < D; ++c) sum[c] += f * d[c];
      }
    out[j] = sum;
  }
}

template <int D>
Real BSplineCore<D>::Basis(int i, int order, Real u) const {
  if (order == 1) {
    // t_i ≤ u < t_{i+1}, except that the domain is closed on the right (its last non-empty span
    // owns u = Hi) and the end spans continue beyond it as in de Boor's algorithm.
    return i == FindSpan(u) ? 1 : 0;
  }
  Real sum = 0;
  const Real d1 = t_[i + order - 1] - t_[i], d2 = t_[i + order] - t_[i + 1];
  if (d1 > 0) sum += (u - t_[i]) / d1 * Basis(i, order - 1, u);  // 0/0 counts as 0
  if (d2 > 0) sum += (t_[i + order] - u) / d2 * Basis(i + 1, order - 1, u);
  return sum;
}

template <int D>
void BSplineCore<D>::InsertKnot(Real u) {
  if (!(u >= Lo() && u <= Hi()))
    throw Error(name_ + "::InsertKnot: the knot " + Num(u) + " lies outside the domain [" + Num(Lo()) + ", " +
                Num(Hi()) + "]");
  const long multiplicity = std::count(t_.begin(), t_.end(), u);
  if (multiplicity >= k_)
    throw Error(name_ + "::InsertKnot: the knot " + Num(u) + " already occurs " + std::to_string(multiplicity) +
                " times, the order");
  const int r = FindSpan(u), p = k_ - 1;
  std::vector<H> q(d_.size() + 1);
  for (int j = 0; j <= r - p; ++j) q[j] = d_[j];
  for (int j = r; j < PointNum(); ++j) q[j + 1] = d_[j];
  for (int i = std::max(r - p + 1, 0); i <= r; ++i) {
    const Real denominator = t_[i + p] - t_[i];
    const Real alpha = denominator > 0 ? (u - t_[i]) / denominator : 0;
    for (int c = 0; c < D; ++c) q[i][c] = (1 - alpha) * d_[i - 1][c] + alpha * d_[i][c];
  }
  t_.insert(t_.begin() + r + 1, u);
  d_ = std::move(q);
  cache_valid_ = false;
}

template <int D>
void BSplineCore<D>::BuildCache() const {
  const int n = PointNum() - 1, p = k_ - 1;
  cache_.clear();
  cache_span_.clear();
  cache_center_.clear();
  std::vector<Real> ders;
  for (int r = k_ - 1; r <= n; ++r) {
    if (!(t_[r] < t_[r + 1])) continue;
    // About the midpoint: |u − c| ≤ h/2 keeps the Taylor form as accurate as de Boor.
    const Real c = 0.5 * (t_[r] + t_[r + 1]);
    BasisDerivatives(t_, r, p, c, p, ders);
    Real factorial = 1;
    for (int j = 0; j <= p; ++j) {
      if (j > 0) factorial *= j;
      for (int comp = 0; comp < D; ++comp) {
        Real sum = 0;
        for (int i = 0; i <= p; ++i) sum += ders[static_cast<std::size_t>(j * (p + 1) + i)] * d_[r - p + i][comp];
        cache_.push_back(sum / factorial);
      }
    }
    cache_span_.push_back(r);
    cache_center_.push_back(c);
  }
  cache_valid_ = true;
}

namespace {

template <int D>
void Kernel(bool rational, const Real* coef, int degree, Real center, const Real* u, int m, Real* out) {
  if constexpr (D >= 3) {
    if (rational) return EvaluatePolynomial<D, true>(coef, degree, center, u, m, out);
  }
  EvaluatePolynomial<D, false>(coef, degree, center, u, m, out);
}

template <int D>
void GridKernel(bool rational, const Real* coef, int degree, Real center, Real u0, Real h, long i0, int m, Real* out) {
  if constexpr (D >= 3) {
    if (rational) return EvaluatePolynomialGrid<D, true>(coef, degree, center, u0, h, i0, m, out);
  }
  EvaluatePolynomialGrid<D, false>(coef, degree, center, u0, h, i0, m, out);
}

}  // namespace

template <int D>
void BSplineCore<D>::CheckSorted(std::span<const Real> u) const {
  for (std::size_t i = 1; i < u.size(); ++i)
    if (!(u[i] >= u[i - 1]))
      throw Error(name_ + ": batch parameters must be sorted, but u[" + std::to_string(i) + "] = " + Num(u[i]) +
                  " < u[" + std::to_string(i - 1) + "] = " + Num(u[i - 1]));
  CheckDomain(u.front());
  CheckDomain(u.back());
  if (!cache_valid_) BuildCache();
}

template <int D>
template <class F>
void BSplineCore<D>::ForEachSpanRun(std::span<const Real> u, F f) const {
  const std::size_t spans = cache_span_.size();
  std::size_t begin = 0;
  // Walk the spans once: each takes the parameters below its right knot (the last takes the rest).
  for (std::size_t s = 0; s < spans && begin < u.size(); ++s) {
    std::size_t end = u.size();
    if (s + 1 < spans) {
      const Real right = t_[cache_span_[s] + 1];
      end = begin;
      while (end < u.size() && u[end] < right) ++end;
    }
    if (end > begin) f(s, begin, end - begin);
    begin = end;
  }
}

template <int D>
void BSplineCore<D>::Evaluate(std::span<const Real> u, bool rational, Real* out) const {
  if (u.empty()) return;
  CheckSorted(u);
  const int dim = rational ? D - 1 : D, k = k_;
  ForEachSpanRun(u, [&](std::size_t s, std::size_t first, std::size_t count) {
    Kernel<D>(rational, &cache_[s * k * D], k - 1, cache_center_[s], u.data() + first, static_cast<int>(count),
              out + first * dim);
  });
}

template <int D>
void BSplineCore<D>::EvaluateDerivative(std::span<const Real> u, bool rational, Real* out) const {
  if (u.empty()) return;
  CheckSorted(u);
  const int dim = rational ? D - 1 : D, k = k_;
  ForEachSpanRun(u, [&](std::size_t s, std::size_t first, std::size_t count) {
    const Real* coef = &cache_[s * k * D];
    if constexpr (D >= 3) {
      if (rational)
        return EvaluatePolynomialDerivative<D, true>(coef, k - 1, cache_center_[s], u.data() + first,
                                                     static_cast<int>(count), out + first * dim);
    }
    EvaluatePolynomialDerivative<D, false>(coef, k - 1, cache_center_[s], u.data() + first, static_cast<int>(count),
                                           out + first * dim);
  });
}

template <int D>
void BSplineCore<D>::EvaluateGrid(Real a, Real b, int n, bool rational, Real* out) const {
  if (n < 1) throw Error(name_ + ": a batch grid needs at least one parameter, got " + std::to_string(n));
  CheckDomain(a);
  CheckDomain(b);
  if (n > 1 && !(b >= a)) throw Error(name_ + ": a batch grid needs a ≤ b, got [" + Num(a) + ", " + Num(b) + "]");
  if (!cache_valid_) BuildCache();
  const int dim = rational ? D - 1 : D, k = k_;
  const Real h = n > 1 ? (b - a) / (n - 1) : 0;
  const std::size_t spans = cache_span_.size();
  long begin = 0;
  for (std::size_t s = 0; s < spans && begin < n; ++s) {
    long end = n;
    if (s + 1 < spans && h > 0) {
      const Real right = t_[cache_span_[s] + 1];
      // The first grid index at or beyond the span's right knot, by the kernel's own formula;
      // limited before the conversion, since a tiny step puts it far beyond any integer.
      const Real first = std::ceil((right - a) / h);
      end = !(first < n) ? n : first <= begin ? begin : static_cast<long>(first);
      while (end > begin && a + (end - 1) * h >= right) --end;
      while (end < n && a + end * h < right) ++end;
    } else if (s + 1 < spans) {
      end = a < t_[cache_span_[s] + 1] ? n : 0;
    }
    if (end > begin)
      GridKernel<D>(rational, &cache_[s * k * D], k - 1, cache_center_[s], a, h, begin, static_cast<int>(end - begin),
                    out + begin * dim);
    begin = std::max(begin, end);
  }
}

template class BSplineCore<2>;
template class BSplineCore<3>;
template class BSplineCore<4>;

template <int D>
std::vector<Real> ChordLengthParameters(const std::vector<HPoint<D>>& points) {
  std::vector<Real> u(points.size(), 0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    Real d = 0;
    for (int c = 0; c < D; ++c) d += (points[i][c] - points[i - 1][c]) * (points[i][c] - points[i - 1][c]);
    u[i] = u[i - 1] + std::sqrt(d);
  }
  const Real total = u.back();
  for (Real& x : u) x = total > 0 ? x / total : 0;
  if (!u.empty()) u.back() = 1;
  return u;
}

std::vector<Real> AveragedKnots(const std::vector<Real>& params, int order) {
  const int m = static_cast<int>(params.size()), p = order - 1;
  std::vector<Real> t(static_cast<std::size_t>(m + order));
  for (int i = 0; i < order; ++i) {
    t[i] = params.front();
    t[m + i] = params.back();
  }
  for (int j = 1; j < m - p; ++j) {
    Real sum = 0;
    for (int i = j; i < j + p; ++i) sum += params[i];
    t[j + p] = sum / p;
  }
  return t;
}

template <int D>
std::vector<HPoint<D>> InterpolationPoints(const std::string& name, const std::vector<HPoint<D>>& points,
                                           const std::vector<Real>& params, const std::vector<Real>& knots,
                                           int order) {
  const int m = static_cast<int>(points.size()), p = order - 1;
  // The collocation matrix N_j(u_i) is banded (row i is non-zero from span − p to span) and
  // totally positive, so elimination without pivoting is stable (de Boor); band width 2p + 1.
  const int w = 2 * p + 1;
  std::vector<Real> band(static_cast<std::size_t>(m * w), 0);
  auto A = [&](int i, int j) -> Real& { return band[static_cast<std::size_t>(i * w + (j - i + p))]; };
  std::vector<Real> ders;
  for (int i = 0; i < m; ++i) {
    const int r = KnotSpan(knots, order, m - 1, params[i]);
    BasisDerivatives(knots, r, p, params[i], 0, ders);
    for (int q = 0; q <= p; ++q) {
      const int j = r - p + q;
      if (std::abs(j - i) > p)
        throw Error(name + ": the interpolation system is singular (parameter " + std::to_string(i) + ")");
      A(i, j) = ders[q];
    }
  }
  std::vector<HPoint<D>> x = points;
  for (int i = 0; i < m; ++i) {
    const Real pivot = A(i, i);
    if (!(std::fabs(pivot) > 1e-14))
      throw Error(name + ": the interpolation system is singular (coinciding points or parameters)");
    for (int r = i + 1; r <= std::min(m - 1, i + p); ++r) {
      const Real f = A(r, i) / pivot;
      if (f == 0) continue;
      for (int j = i; j <= std::min(m - 1, i + p); ++j) A(r, j) -= f * A(i, j);
      for (int c = 0; c < D; ++c) x[r][c] -= f * x[i][c];
    }
  }
  for (int i = m - 1; i >= 0; --i) {
    for (int j = i + 1; j <= std::min(m - 1, i + p); ++j)
      for (int c = 0; c < D; ++c) x[i][c] -= A(i, j) * x[j][c];
    for (int c = 0; c < D; ++c) x[i][c] /= A(i, i);
  }
  return x;
}

template std::vector<Real> ChordLengthParameters<2>(const std::vector<HPoint<2>>&);
template std::vector<Real> ChordLengthParameters<3>(const std::vector<HPoint<3>>&);
template std::vector<HPoint<2>> InterpolationPoints<2>(const std::string&, const std::vector<HPoint<2>>&,
                                                       const std::vector<Real>&, const std::vector<Real>&, int);
template std::vector<HPoint<4>> InterpolationPoints<4>(const std::string&, const std::vector<HPoint<4>>&,
                                                       const std::vector<Real>&, const std::vector<Real>&, int);
template std::vector<HPoint<3>> InterpolationPoints<3>(const std::string&, const std::vector<HPoint<3>>&,
                                                       const std::vector<Real>&, const std::vector<Real>&, int);

}  // namespace og::curves
