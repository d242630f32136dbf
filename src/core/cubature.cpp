#include "og/core/cubature.h"

#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

namespace og {

namespace {

constexpr std::array<Real, 7> kX7 = {0.0, -0.4058451513773972, 0.4058451513773972, -0.7415311855993945,
                                     0.7415311855993945, -0.9491079123427585, 0.9491079123427585};
constexpr std::array<Real, 7> kW7 = {0.4179591836734694, 0.3818300505051189, 0.3818300505051189, 0.2797053914892767,
                                     0.2797053914892767, 0.1294849661688697, 0.1294849661688697};
constexpr std::array<Real, 5> kX5 = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                     0.9061798459386640};
constexpr std::array<Real, 5> kW5 = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
                                     0.2369268850561891};

struct Cell {
  Real u1, u2, v1, v2, value, error;
  bool operator<(const Cell& other) const { return error < other.error; }
};

template <std::size_t n>
Real Rule(const std::function<Real(Real, Real)>& f, const Cell& c, const std::array<Real, n>& x,
          const std::array<Real, n>& w) {
  const Real mu = 0.5 * (c.u1 + c.u2), hu = 0.5 * (c.u2 - c.u1), mv = 0.5 * (c.v1 + c.v2), hv = 0.5 * (c.v2 - c.v1);
  Real sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Real row = 0;
    for (std::size_t j = 0; j < n; ++j) row += w[j] * f(mu + hu * x[i], mv + hv * x[j]);
    sum += w[i] * row;
  }
  return sum * hu * hv;
}

Cell Make(const std::function<Real(Real, Real)>& f, Real u1, Real u2, Real v1, Real v2) {
  Cell c{u1, u2, v1, v2, 0, 0};
  c.value = Rule(f, c, kX7, kW7);
  const Real coarse = Rule(f, c, kX5, kW5);
  c.error = std::fabs(c.value - coarse);
  if (!std::isfinite(c.error)) c.error = std::numeric_limits<Real>::infinity();
  return c;
}

}  // namespace

CubatureResult AdaptiveCubature(const std::function<Real(Real, Real)>& f, Real u1, Real u2, Real v1, Real v2,
                                Real relative, Real absolute, int start, int max_cells) {
  if (start < 1) start = 1;
  std::priority_queue<Cell> cells;
  Real value = 0, error = 0;
  for (int i = 0; i < start; ++i)
    for (int j = 0; j < start; ++j) {
      const Cell c = Make(f, u1 + (u2 - u1) * i / start, u1 + (u2 - u1) * (i + 1) / start,
                          v1 + (v2 - v1) * j / start, v1 + (v2 - v1) * (j + 1) / start);
      value += c.value;
      error += c.error;
      cells.push(c);
    }
  CubatureResult result;
  while (std::isfinite(value) && error > std::max(relative * std::fabs(value), absolute) &&
         static_cast<int>(cells.size()) + 3 <= max_cells) {
    const Cell worst = cells.top();
    if (!std::isfinite(worst.error)) break;  // a non-finite integrand: no splitting helps
    cells.pop();
    value -= worst.value;
    error -= worst.error;
    const Real mu = 0.5 * (worst.u1 + worst.u2), mv = 0.5 * (worst.v1 + worst.v2);
    for (const Cell& c : {Make(f, worst.u1, mu, worst.v1, mv), Make(f, mu, worst.u2, worst.v1, mv),
                          Make(f, worst.u1, mu, mv, worst.v2), Make(f, mu, worst.u2, mv, worst.v2)}) {
      value += c.value;
      error += c.error;
      cells.push(c);
    }
  }
  // Sums of many small terms drift: add them up afresh.
  value = error = 0;
  result.cells = static_cast<int>(cells.size());
  while (!cells.empty()) {
    value += cells.top().value;
    error += cells.top().error;
    cells.pop();
  }
  result.value = value;
  result.error = error;
  result.converged = std::isfinite(value) && error <= std::max(relative * std::fabs(value), absolute);
  return result;
}

}  // namespace og
