#include "og/freeform/tensor_core.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <sstream>

#include "../fractals/parallel_rows.h"
#include "og/core/error.h"

namespace og::freeform {

namespace {

std::atomic<int> grid_threads{0};

constexpr std::size_t kThreadedGrid = 65536;  // points; below this threads cost more than they save
constexpr int kRowsPerJob = 8;

std::string Num(Real x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// de Boor's algorithm in place on e[0 … k − 1] = d_{r−k+1} … d_r (the curves' scheme); e[k − 1]
// ends as the point.
template <int D>
void DeBoorInPlace(const std::vector<Real>& t, int k, int r, Real u, HPoint<D>* e) {
  for (int l = 1; l < k; ++l)
    for (int j = r; j >= r - k + 1 + l; --j) {
      const Real denominator = t[j + k - l] - t[j];
      const Real alpha = denominator > 0 ? (u - t[j]) / denominator : 0;
      HPoint<D>& x = e[j - (r - k + 1)];
      const HPoint<D>& y = e[j - 1 - (r - k + 1)];
      for (int c = 0; c < D; ++c) x[c] = (1 - alpha) * y[c] + alpha * x[c];
    }
}

// The basis N_i^order( u ) by the Cox–de Boor recursion with the domain closed on the right.
Real CoxDeBoor(const std::vector<Real>& t, int k, int n, int i, int order, Real u) {
  if (order == 1) return i == curves::KnotSpan(t, k, n, u) ? 1 : 0;
  Real sum = 0;
  const Real d1 = t[i + order - 1] - t[i], d2 = t[i + order] - t[i + 1];
  if (d1 > 0) sum += (u - t[i]) / d1 * CoxDeBoor(t, k, n, i, order - 1, u);
  if (d2 > 0) sum += (t[i + order] - u) / d2 * CoxDeBoor(t, k, n, i + 1, order - 1, u);
  return sum;
}

// The Boehm coefficients: inserting u into the knots of a curve of order k with n + 1 points
// gives q_j = d_j (j ≤ r − p), q_j = (1 − α_j) d_{j−1} + α_j d_j (r − p < j ≤ r), q_{j+1} = d_j (j ≥ r).
void CheckInsertion(const std::string& name, const std::vector<Real>& t, int k, Real lo, Real hi, Real u) {
  if (!(u >= lo && u <= hi))
    throw Error(name + ": the knot " + Num(u) + " lies outside the domain [" + Num(lo) + ", " + Num(hi) + "]");
  const long multiplicity = std::count(t.begin(), t.end(), u);
  if (multiplicity >= k)
    throw Error(name + ": the knot " + Num(u) + " already occurs " + std::to_string(multiplicity) +
                " times, the order");
}

}  // namespace

void SetGridThreads(int threads) { grid_threads.store(std::max(0, threads), std::memory_order_relaxed); }
int GridThreads() { return grid_threads.load(std::memory_order_relaxed); }

template <int D>
void TensorCore<D>::Def(const std::string& name, int order_u, int order_v, std::vector<Real> knots_u,
                        std::vector<Real> knots_v, int rows, int cols, std::vector<H> net) {
  curves::CheckKnots(name + " (in u)", order_u, knots_u, rows);
  curves::CheckKnots(name + " (in v)", order_v, knots_v, cols);
  if (net.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols))
    throw Error(name + ": a net of " + std::to_string(rows) + " × " + std::to_string(cols) + " points holds " +
                std::to_string(rows * cols) + ", got " + std::to_string(net.size()));
  for (std::size_t k = 0; k < net.size(); ++k)
    for (int c = 0; c < D; ++c)
      if (!std::isfinite(net[k][c]))
        throw Error(name + ": control point (" + std::to_string(k / static_cast<std::size_t>(cols)) + ", " +
                    std::to_string(k % static_cast<std::size_t>(cols)) + ") is not finite");
  name_ = name;
  ku_ = order_u;
  kv_ = order_v;
  rows_ = rows;
  cols_ = cols;
  tu_ = std::move(knots_u);
  tv_ = std::move(knots_v);
  net_ = std::move(net);
  cache_valid_ = false;
}

template <int D>
void TensorCore<D>::SetPoint(int i, int j, const H& p) {
  net_[static_cast<std::size_t>(i * cols_ + j)] = p;
  cache_valid_ = false;
}

template <int D>
void TensorCore<D>::CheckU(Real u) const {
  if (unbounded_) return;
  // As the curves: the end patches continue a hundredth of the domain beyond it, so that
  // difference quotients at the border (contours, user code) still work.
  const Real slack = 0.01 * (HiU() - LoU());
  if (!(u >= LoU() - slack && u <= HiU() + slack))
    throw Error(name_ + ": the parameter u = " + Num(u) + " lies outside the domain [" + Num(LoU()) + ", " +
                Num(HiU()) + "]");
}

template <int D>
void TensorCore<D>::CheckV(Real v) const {
  if (unbounded_) return;
  const Real slack = 0.01 * (HiV() - LoV());
  if (!(v >= LoV() - slack && v <= HiV() + slack))
    throw Error(name_ + ": the parameter v = " + Num(v) + " lies outside the domain [" + Num(LoV()) + ", " +
                Num(HiV()) + "]");
}

template <int D>
HPoint<D> TensorCore<D>::DeBoor(Real u, Real v) const {
  CheckU(u);
  CheckV(v);
  const int ru = curves::KnotSpan(tu_, ku_, rows_ - 1, u), rv = curves::KnotSpan(tv_, kv_, cols_ - 1, v);
  thread_local std::vector<H> column, row;
  column.resize(static_cast<std::size_t>(ku_));
  row.resize(static_cast<std::size_t>(kv_));
  for (int a = 0; a < ku_; ++a) {
    const int i = ru - ku_ + 1 + a;
    for (int b = 0; b < kv_; ++b) row[b] = Point(i, rv - kv_ + 1 + b);
    DeBoorInPlace<D>(tv_, kv_, rv, v, row.data());
    column[a] = row[kv_ - 1];
  }
  DeBoorInPlace<D>(tu_, ku_, ru, u, column.data());
  return column[ku_ - 1];
}

template <int D>
void TensorCore<D>::Derivatives(Real u, Real v, int nd, H* out) const {
  CheckU(u);
  CheckV(v);
  const int p = ku_ - 1, q = kv_ - 1;
  const int ru = curves::KnotSpan(tu_, ku_, rows_ - 1, u), rv = curves::KnotSpan(tv_, kv_, cols_ - 1, v);
  const int du = std::min(nd, p), dv = std::min(nd, q);
  thread_local std::vector<Real> nu, nv;
  thread_local std::vector<H> temp;
  curves::BasisDerivatives(tu_, ru, p, u, du, nu);
  curves::BasisDerivatives(tv_, rv, q, v, dv, nv);
  temp.resize(static_cast<std::size_t>(kv_));
  const H zero{};
  for (int a = 0; a <= nd; ++a)
    for (int b = 0; a + b <= nd; ++b) out[a * (nd + 1) + b] = zero;
  // The NURBS Book, A3.6: for each u-derivative the k_v row sums, then the v-derivatives of those.
  for (int a = 0; a <= du; ++a) {
    for (int s = 0; s <= q; ++s) {
      H sum{};
      for (int r = 0; r <= p; ++r) {
        const Real f = nu[static_cast<std::size_t>(a * (p + 1) + r)];
        const H& d = Point(ru - p + r, rv - q + s);
        for (int c = 0; c < D; ++c) sum[c] += f * d[c];
      }
      temp[s] = sum;
    }
    for (int b = 0; b <= std::min(nd - a, dv); ++b) {
      H sum{};
      for (int s = 0; s <= q; ++s) {
        const Real f = nv[static_cast<std::size_t>(b * (q + 1) + s)];
        for (int c = 0; c < D; ++c) sum[c] += f * temp[s][c];
      }
      out[a * (nd + 1) + b] = sum;
    }
  }
}

template <int D>
Real TensorCore<D>::BasisU(int i, Real u) const {
  return CoxDeBoor(tu_, ku_, rows_ - 1, i, ku_, u);
}

template <int D>
Real TensorCore<D>::BasisV(int j, Real v) const {
  return CoxDeBoor(tv_, kv_, cols_ - 1, j, kv_, v);
}

template <int D>
void TensorCore<D>::InsertKnotU(Real u) {
  CheckInsertion(name_ + "::InsertKnotU", tu_, ku_, LoU(), HiU(), u);
  const int r = curves::KnotSpan(tu_, ku_, rows_ - 1, u), p = ku_ - 1;
  std::vector<H> q(static_cast<std::size_t>((rows_ + 1) * cols_));
  auto Q = [&](int i, int j) -> H& { return q[static_cast<std::size_t>(i * cols_ + j)]; };
  for (int j = 0; j < cols_; ++j) {
    for (int i = 0; i <= r - p; ++i) Q(i, j) = Point(i, j);
    for (int i = r; i < rows_; ++i) Q(i + 1, j) = Point(i, j);
    for (int i = std::max(r - p + 1, 0); i <= r; ++i) {
      const Real denominator = tu_[i + p] - tu_[i];
      const Real alpha = denominator > 0 ? (u - tu_[i]) / denominator : 0;
      for (int c = 0; c < D; ++c) Q(i, j)[c] = (1 - alpha) * Point(i - 1, j)[c] + alpha * Point(i, j)[c];
    }
  }
  tu_.insert(tu_.begin() + r + 1, u);
  net_ = std::move(q);
  ++rows_;
  cache_valid_ = false;
}

template <int D>
void TensorCore<D>::InsertKnotV(Real v) {
  CheckInsertion(name_ + "::InsertKnotV", tv_, kv_, LoV(), HiV(), v);
  const int r = curves::KnotSpan(tv_, kv_, cols_ - 1, v), p = kv_ - 1;
  const int cols = cols_ + 1;
  std::vector<H> q(static_cast<std::size_t>(rows_ * cols));
  auto Q = [&](int i, int j) -> H& { return q[static_cast<std::size_t>(i * cols + j)]; };
  for (int i = 0; i < rows_; ++i) {
    for (int j = 0; j <= r - p; ++j) Q(i, j) = Point(i, j);
    for (int j = r; j < cols_; ++j) Q(i, j + 1) = Point(i, j);
    for (int j = std::max(r - p + 1, 0); j <= r; ++j) {
      const Real denominator = tv_[j + p] - tv_[j];
      const Real alpha = denominator > 0 ? (v - tv_[j]) / denominator : 0;
      for (int c = 0; c < D; ++c) Q(i, j)[c] = (1 - alpha) * Point(i, j - 1)[c] + alpha * Point(i, j)[c];
    }
  }
  tv_.insert(tv_.begin() + r + 1, v);
  net_ = std::move(q);
  cols_ = cols;
  cache_valid_ = false;
}

namespace {

// The ends of the spans of knots t in [lo, hi]: lo, the distinct knots in between, hi.
std::vector<Real> Breaks(const std::vector<Real>& t, Real lo, Real hi) {
  std::vector<Real> breaks{lo};
  for (const Real x : t)
    if (x > breaks.back() && x < hi) breaks.push_back(x);
  breaks.push_back(hi);
  return breaks;
}

// The index r of the span [a, t_{r+1}) that starts at the break a.
int SpanAt(const std::vector<Real>& t, Real a) {
  return static_cast<int>(std::upper_bound(t.begin(), t.end(), a) - t.begin()) - 1;
}

}  // namespace

template <int D>
std::vector<std::vector<HPoint<D>>> TensorCore<D>::BezierNets(Real u1, Real u2, Real v1, Real v2) const {
  TensorCore c = *this;
  const std::vector<Real> bu = Breaks(tu_, u1, u2), bv = Breaks(tv_, v1, v2);
  const int p = ku_ - 1, q = kv_ - 1;
  for (const Real u : bu)
    while (std::count(c.tu_.begin(), c.tu_.end(), u) < p) c.InsertKnotU(u);
  for (const Real v : bv)
    while (std::count(c.tv_.begin(), c.tv_.end(), v) < q) c.InsertKnotV(v);
  // With t_{r−p+1} … t_r = a and t_{r+1} … t_{r+p} = b, the points r − p … r of the span
  // [a, b] are its Bézier points (The NURBS Book 5.3).
  std::vector<std::vector<H>> nets;
  for (std::size_t s = 0; s + 1 < bu.size(); ++s)
    for (std::size_t t = 0; t + 1 < bv.size(); ++t) {
      const int r = SpanAt(c.tu_, bu[s]) - p, w = SpanAt(c.tv_, bv[t]) - q;
      std::vector<H>& net = nets.emplace_back();
      for (int i = 0; i <= p; ++i)
        for (int j = 0; j <= q; ++j) net.push_back(c.Point(r + i, w + j));
    }
  return nets;
}

template <int D>
void TensorCore<D>::BuildCache() const {
  const int p = ku_ - 1, q = kv_ - 1;
  span_u_.clear();
  span_v_.clear();
  center_u_.clear();
  center_v_.clear();
  for (int r = p; r < rows_; ++r)
    if (tu_[r] < tu_[r + 1]) {
      span_u_.push_back(r);
      center_u_.push_back(0.5 * (tu_[r] + tu_[r + 1]));
    }
  for (int r = q; r < cols_; ++r)
    if (tv_[r] < tv_[r + 1]) {
      span_v_.push_back(r);
      center_v_.push_back(0.5 * (tv_[r] + tv_[r + 1]));
    }
  // Basis derivatives at every span's centre, divided by the factorials: Taylor coefficients
  // of the basis functions, so that c_ab = Σ_i Σ_j Nu_a,i Nv_b,j P_ij.
  auto taylor_basis = [](const std::vector<Real>& t, int r, int deg, Real c, std::vector<Real>& out) {
    curves::BasisDerivatives(t, r, deg, c, deg, out);
    Real factorial = 1;
    for (int a = 1; a <= deg; ++a) {
      factorial *= a;
      for (int i = 0; i <= deg; ++i) out[static_cast<std::size_t>(a * (deg + 1) + i)] /= factorial;
    }
  };
  std::vector<std::vector<Real>> bu(span_u_.size()), bv(span_v_.size());
  for (std::size_t s = 0; s < span_u_.size(); ++s) taylor_basis(tu_, span_u_[s], p, center_u_[s], bu[s]);
  for (std::size_t s = 0; s < span_v_.size(); ++s) taylor_basis(tv_, span_v_[s], q, center_v_[s], bv[s]);
  const std::size_t patch = static_cast<std::size_t>(ku_ * kv_ * D);
  cache_.assign(span_u_.size() * span_v_.size() * patch, 0);
  std::vector<H> temp(static_cast<std::size_t>(kv_));
  for (std::size_t su = 0; su < span_u_.size(); ++su)
    for (std::size_t sv = 0; sv < span_v_.size(); ++sv) {
      Real* c = &cache_[(su * span_v_.size() + sv) * patch];
      const int ru = span_u_[su], rv = span_v_[sv];
      for (int a = 0; a <= p; ++a) {
        for (int s = 0; s <= q; ++s) {
          H sum{};
          for (int r = 0; r <= p; ++r) {
            const Real f = bu[su][static_cast<std::size_t>(a * (p + 1) + r)];
            const H& d = Point(ru - p + r, rv - q + s);
            for (int k = 0; k < D; ++k) sum[k] += f * d[k];
          }
          temp[s] = sum;
        }
        for (int b = 0; b <= q; ++b)
          for (int s = 0; s <= q; ++s) {
            const Real f = bv[sv][static_cast<std::size_t>(b * (q + 1) + s)];
            for (int k = 0; k < D; ++k) c[(a * kv_ + b) * D + k] += f * temp[s][k];
          }
      }
    }
  cache_valid_ = true;
}

template <int D>
int TensorCore<D>::CacheSpanU(Real u) const {
  const int r = curves::KnotSpan(tu_, ku_, rows_ - 1, u);
  return static_cast<int>(std::lower_bound(span_u_.begin(), span_u_.end(), r) - span_u_.begin());
}

template <int D>
void TensorCore<D>::Row(Real u, const std::vector<Run>& runs, const Real* v, bool rational, Real* points, Real* normals,
                        std::vector<Real>& scratch) const {
  const int p = ku_ - 1, q = kv_ - 1;
  const int su = CacheSpanU(u);
  const Real s = u - center_u_[static_cast<std::size_t>(su)];
  const std::size_t patch = static_cast<std::size_t>(ku_ * kv_ * D), nsv = span_v_.size();
  scratch.resize(static_cast<std::size_t>(2 * kv_ * D));
  Real* poly = scratch.data();            // the row's polynomial in v: Σ_a c_ab s^a
  Real* poly_u = poly + kv_ * D;          // and its u-derivative: Σ_a a c_ab s^(a−1)
  for (const Run& run : runs) {
    const Real* c = &cache_[(static_cast<std::size_t>(su) * nsv + static_cast<std::size_t>(run.span)) * patch];
    for (int b = 0; b <= q; ++b)
      for (int k = 0; k < D; ++k) {
        Real value = c[(p * kv_ + b) * D + k], slope = 0;
        for (int a = p - 1; a >= 0; --a) {
          slope = slope * s + value;
          value = value * s + c[(a * kv_ + b) * D + k];
        }
        poly[b * D + k] = value;
        poly_u[b * D + k] = slope;
      }
    const Real center = center_v_[static_cast<std::size_t>(run.span)];
    const int m = static_cast<int>(run.count);
    Real* pts = points + run.first * 3;
    if (normals) {
      if constexpr (D == 3) curves::EvaluatePolynomialNormals<3, false>(poly, poly_u, q, center, v + run.first, m, pts,
                                                                        normals + run.first * 3);
      if constexpr (D == 4) curves::EvaluatePolynomialNormals<4, true>(poly, poly_u, q, center, v + run.first, m, pts,
                                                                       normals + run.first * 3);
    } else if (rational) {
      if constexpr (D == 4) curves::EvaluatePolynomial<4, true>(poly, q, center, v + run.first, m, pts);
    } else {
      if constexpr (D == 3) curves::EvaluatePolynomial<3, false>(poly, q, center, v + run.first, m, pts);
    }
  }
}

template <int D>
void TensorCore<D>::Grid(std::span<const Real> us, std::span<const Real> vs, bool rational, Real* points,
                         Real* normals) const {
  static_assert(D == 3 || D == 4, "surfaces are integral in space (3) or rational in space (4)");
  if (us.empty() || vs.empty()) return;
  if (rational != (D == 4)) throw Error(name_ + ": a grid's rational flag must match the surface");
  for (const Real u : us) CheckU(u);
  for (const Real v : vs) CheckV(v);
  if (!cache_valid_) BuildCache();
  const std::size_t nv = vs.size();
  // The v-parameters in increasing order (a permutation only when they come unsorted).
  std::vector<std::size_t> order;
  std::vector<Real> sorted;
  const bool is_sorted = std::is_sorted(vs.begin(), vs.end());
  if (!is_sorted) {
    order.resize(nv);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return vs[a] < vs[b]; });
    sorted.resize(nv);
    for (std::size_t j = 0; j < nv; ++j) sorted[j] = vs[order[j]];
  }
  const Real* v = is_sorted ? vs.data() : sorted.data();
  // Runs of parameters within one v-span, found once for all rows.
  std::vector<Run> runs;
  for (std::size_t j = 0; j < nv; ++j) {
    const int r = curves::KnotSpan(tv_, kv_, cols_ - 1, v[j]);
    const int span = static_cast<int>(std::lower_bound(span_v_.begin(), span_v_.end(), r) - span_v_.begin());
    if (!runs.empty() && runs.back().span == span) ++runs.back().count;
    else runs.push_back({span, j, 1});
  }
  const int rows = static_cast<int>(us.size());
  const int jobs = (rows + kRowsPerJob - 1) / kRowsPerJob;
  auto job = [&](int b) {
    std::vector<Real> scratch, row_points, row_normals;
    if (!is_sorted) {
      row_points.resize(3 * nv);
      if (normals) row_normals.resize(3 * nv);
    }
    for (int i = b * kRowsPerJob; i < std::min(rows, (b + 1) * kRowsPerJob); ++i) {
      Real* pts = points + static_cast<std::size_t>(i) * nv * 3;
      Real* nrm = normals ? normals + static_cast<std::size_t>(i) * nv * 3 : nullptr;
      if (is_sorted) {
        Row(us[static_cast<std::size_t>(i)], runs, v, rational, pts, nrm, scratch);
        continue;
      }
      Row(us[static_cast<std::size_t>(i)], runs, v, rational, row_points.data(), nrm ? row_normals.data() : nullptr,
          scratch);
      for (std::size_t j = 0; j < nv; ++j)
        for (int c = 0; c < 3; ++c) {
          pts[order[j] * 3 + c] = row_points[j * 3 + c];
          if (nrm) nrm[order[j] * 3 + c] = row_normals[j * 3 + c];
        }
    }
  };
  const bool threaded = us.size() * nv >= kThreadedGrid && GridThreads() != 1;
  if (!threaded || jobs == 1) {
    for (int b = 0; b < jobs; ++b) job(b);
    return;
  }
  fractals_detail::ParallelRows(jobs, GridThreads(), job);
}

template class TensorCore<3>;
template class TensorCore<4>;

}  // namespace og::freeform
