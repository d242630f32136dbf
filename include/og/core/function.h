/// Function: a real function of one variable with the handbook's root finding (CalcZeros,
/// Solution) and Integral( ), the adaptive Gauss–Kronrod quadrature.
#pragma once
#include <functional>
#include <vector>

#include "og/core/real.h"

namespace og {

class Function {
 public:
  Function() = default;
  // The handbook writes Function f( MyFunction ); lambdas work too.
  Function(std::function<Real(Real)> f) : f_(std::move(f)) {}  // NOLINT: implicit on purpose

  Real operator()(Real x) const { return f_(x); }
  Real Derivative(Real x) const;  // extrapolated central differences

  // Finds the zeros in [a, b]: n sub-intervals are searched for sign changes and touching zeros,
  // each zero is refined to machine precision (eps is the handbook's accuracy; the result is
  // better). Returns the number of zeros found, ascending. Throws og::Error for n < 1 or a >= b.
  int CalcZeros(Real a, Real b, int n, Real eps = 1e-10);
  int NumberOfSolutions() const { return static_cast<int>(zeros_.size()); }
  // The i-th zero, counted from 1; throws og::Error naming i when there is no such zero.
  Real Solution(int i) const;
  const std::vector<Real>& Solutions() const { return zeros_; }

 private:
  std::function<Real(Real)> f_;
  std::vector<Real> zeros_;
};

// ∫ f from a to b, adaptive Gauss–Kronrod (7/15 points) to the relative tolerance `tolerance`.
Real Integral(const std::function<Real(Real)>& f, Real a, Real b, Real tolerance = 1e-12);

// The zero of f between a and b, where f(a) and f(b) have opposite signs (Brent's method).
Real FindZero(const std::function<Real(Real)>& f, Real a, Real b);

}  // namespace og
