// Seeded random control polygons and tolerances shared by the spline tests.
#pragma once
#include <cmath>
#include <random>
#include <vector>

#include "og/core/p2d.h"
#include "og/core/p3d.h"
#include "og/curves/b_spline_curve.h"

namespace og::test {

inline std::vector<P2d> RandomPoints2d(std::mt19937_64& rng, int n, Real spread = 10) {
  std::uniform_real_distribution<Real> x(-spread, spread);
  std::vector<P2d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(x(rng), x(rng));
  return p;
}

inline std::vector<P3d> RandomPoints3d(std::mt19937_64& rng, int n, Real spread = 10) {
  std::uniform_real_distribution<Real> x(-spread, spread);
  std::vector<P3d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(x(rng), x(rng), x(rng));
  return p;
}

// The quadratic NURBS circle of radius r about the origin: the corners of the square with weight
// √2/2, knots in quarters; n points when drawn.
inline void DefNurbsCircle(NURBS2d& c, Real r, int n) {
  const Real s = std::sqrt(0.5);
  const P2d p[9] = {{r, 0}, {r, r}, {0, r}, {-r, r}, {-r, 0}, {-r, -r}, {0, -r}, {r, -r}, {r, 0}};
  const Real w[9] = {1, s, 1, s, 1, s, 1, s, 1};
  const Real t[12] = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
  c.Def(Black, n, 12, t, 9, p, w);
}

inline Real Binomial(int n, int k) {
  Real b = 1;
  for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
  return b;
}

inline Real Bernstein(int n, int i, Real u) { return Binomial(n, i) * std::pow(u, i) * std::pow(1 - u, n - i); }

}  // namespace og::test
