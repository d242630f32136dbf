// The arithmetic under every Bézier and B-spline class: control points as D-tuples (homogeneous
// coordinates with the weight last for the rational kinds), de Casteljau, de Boor, basis
// functions, knot insertion, and span-by-span batch evaluation. One implementation for 2D/3D,
// integral/rational; the handbook classes (BezierCurve2d … NURBS3d) are thin wrappers over it.
#pragma once
#include <array>
#include <span>
#include <string>
#include <vector>

#include "og/core/real.h"

namespace og::curves {

template <int D>
using HPoint = std::array<Real, D>;

// The non-zero basis functions N_{r−p} … N_r of degree p at u and their derivatives up to nd
// (The NURBS Book, A2.3): ders[j·(p + 1) + i] is the j-th derivative of N_{r−p+i}. Any real u
// is allowed: outside [t_r, t_{r+1}] it continues the span's polynomials.
void BasisDerivatives(const std::vector<Real>& t, int r, int p, Real u, int nd, std::vector<Real>& ders);
// The span r in [k − 1, n] with t_r ≤ u < t_{r+1}, non-empty, of a spline of order k with control
// points 0 … n; the last non-empty one for u at (or beyond) the right end, the first before the left.
int KnotSpan(const std::vector<Real>& t, int k, int n, Real u);
// The rules a knot vector of n_points control points and order k obeys (order ≥ 1, at least k
// points, n + k + 1 knots, finite and non-decreasing, at most k equal, a domain of positive
// length); og::Error starting with `name` otherwise.
void CheckKnots(const std::string& name, int order, const std::vector<Real>& knots, int n_points);

/// A Bézier curve of degree n = b.size( ) − 1 over [0, 1]; any real u is allowed (enlarging).
template <int D>
class BezierCore {
 public:
  using H = HPoint<D>;
  std::vector<H> b;

  int Degree() const { return static_cast<int>(b.size()) - 1; }
  H Point(Real u) const;                  // de Casteljau
  H Derivative(Real u, int order) const;  // order ≥ 0; zero beyond the degree
  // The whole triangle of Figure 2.48: level r holds the n − r + 1 points b_i^r.
  std::vector<std::vector<H>> Construction(Real u) const;
  // Keeps the part over [0, u] (second_half false) or over [u, 1], then starting at the old end
  // point as the handbook specifies.
  void Split(Real u, bool second_half);
  void ElevateDegree(int times);
  void Reverse();
  // Taylor coefficients about u = 1/2 (the one span of the batch kernel), (n + 1)·D reals.
  void TaylorCoefficients(std::vector<Real>& coef, Real& center) const;
};

/// A B-spline of order k (degree k − 1) with control points d_0 … d_n and knots t_0 … t_{n+k}
/// (the handbook's names). Its domain is [t_{k−1}, t_{n+1}].
template <int D>
class BSplineCore {
 public:
  using H = HPoint<D>;

  // Checks the rules (order ≥ 1, at least k points, n + k + 1 knots, non-decreasing, a domain of
  // positive length) and throws og::Error starting with `name`.
  void Def(const std::string& name, int order, std::vector<Real> knots, std::vector<H> points);

  int Order() const { return k_; }
  int PointNum() const { return static_cast<int>(d_.size()); }
  int KnotNum() const { return static_cast<int>(t_.size()); }
  Real Knot(int i) const { return t_[static_cast<std::size_t>(i)]; }
  const H& Point(int i) const { return d_[static_cast<std::size_t>(i)]; }
  void SetPoint(int i, const H& p);
  const std::vector<Real>& Knots() const { return t_; }
  const std::vector<H>& Points() const { return d_; }
  Real Lo() const { return t_[static_cast<std::size_t>(k_ - 1)]; }
  Real Hi() const { return t_[d_.size()]; }

  // The span r with t_r ≤ u < t_{r+1} inside the domain (u = Hi gives the last non-empty span).
  int FindSpan(Real u) const;
  H DeBoor(Real u) const;                     // the handbook's subdivision algorithm
  void Derivatives(Real u, int nd, H* out) const;  // out[0 … nd]: the point and its derivatives
  // The basis function N_i^order by the Cox–de Boor recursion (10) of the handbook.
  Real Basis(int i, int order, Real u) const;
  // Inserts the knot u once (Boehm); the curve is unchanged. u must lie in the domain.
  void InsertKnot(Real u);

  // Batch evaluation: the points for sorted parameters, or for n parameters evenly from a to b;
  // `out` gets dim reals a point (dim = D, or D − 1 with rational: divided by the weight).
  // Each span is converted once to Taylor coefficients and evaluated with vector lanes; no
  // allocation per point. Throws og::Error for unsorted parameters or ones outside the domain.
  void Evaluate(std::span<const Real> u, bool rational, Real* out) const;
  void EvaluateGrid(Real a, Real b, int n, bool rational, Real* out) const;
  // The first derivatives at sorted parameters the same way (the Taylor polynomials differentiated).
  void EvaluateDerivative(std::span<const Real> u, bool rational, Real* out) const;

 private:
  void CheckSorted(std::span<const Real> u) const;
  // Calls f( span index, first, count ) for the runs of sorted parameters in each span.
  template <class F>
  void ForEachSpanRun(std::span<const Real> u, F f) const;
  void CheckDomain(Real u) const;
  void BuildCache() const;
  int k_ = 0;
  std::string name_ = "B-spline";
  std::vector<Real> t_;
  std::vector<H> d_;
  // Taylor coefficients of every non-empty span about its midpoint, built on first use.
  mutable std::vector<Real> cache_;        // span after span: k·D reals
  mutable std::vector<int> cache_span_;    // the knot index r of each cached span
  mutable std::vector<Real> cache_center_;
  mutable bool cache_valid_ = false;
};

// Evaluates the polynomial sum_j c_j (u − center)^j, c_j a D-tuple, for many u on vector lanes
// (AVX-512, AVX2 or portable, chosen at run time); out gets D or D − 1 (rational) reals a point.
template <int D, bool Rational>
void EvaluatePolynomial(const Real* coef, int degree, Real center, const Real* u, int m, Real* out);
// Its first derivative (of the projected curve when rational), D or D − 1 reals a point.
template <int D, bool Rational>
void EvaluatePolynomialDerivative(const Real* coef, int degree, Real center, const Real* u, int m, Real* out);
// Points and unit normals along one parameter line u = const of a tensor-product surface: coef
// is the line's polynomial in v (the points), coef_u that of the u-derivative, both D-tuples
// (homogeneous when rational; D = 3 integral or 4 rational). points and normals get 3 reals a
// point; the normal is S_u × S_v normalised, or zero where that vanishes.
template <int D, bool Rational>
void EvaluatePolynomialNormals(const Real* coef, const Real* coef_u, int degree, Real center, const Real* v, int m,
                               Real* points, Real* normals);
// The same on the grid u_i = u0 + (i0 + i)·h, i = 0 … m − 1.
template <int D, bool Rational>
void EvaluatePolynomialGrid(const Real* coef, int degree, Real center, Real u0, Real h, long i0, int m,
                            Real* out);

// The instruction set the kernels use here ("avx512", "avx2" or "portable"); kernels can be
// forced to a lesser one for tests and benchmarks.
const char* SplineKernelIsa();
void ForceSplineKernelIsa(const char* isa);  // "best" restores the choice

// Chord-length parameters for interpolation through the points (0 … 1), and the knot vector of
// order k by averaging (The NURBS Book, 9.8), clamped at both ends.
template <int D>
std::vector<Real> ChordLengthParameters(const std::vector<HPoint<D>>& points);
std::vector<Real> AveragedKnots(const std::vector<Real>& params, int order);
// The control points of the B-spline of order k through the points at the parameters (solves the
// banded collocation system); throws og::Error naming `name` when it is singular.
template <int D>
std::vector<HPoint<D>> InterpolationPoints(const std::string& name, const std::vector<HPoint<D>>& points,
                                           const std::vector<Real>& params, const std::vector<Real>& knots,
                                           int order);

}  // namespace og::curves
