// Seeded random knot vectors for the spline tests of curves and surfaces.
#pragma once
#include <algorithm>
#include <random>
#include <vector>

#include "og/core/real.h"

namespace og::test {

// A random non-decreasing knot vector of `count` knots for the degree: interior knots at most
// `degree` times, the ends at most degree + 1 times (OpenCASCADE's rules too), clamped or not.
inline std::vector<Real> RandomKnots(std::mt19937_64& rng, int count, int degree, bool clamped) {
  std::uniform_real_distribution<Real> unit(0, 1);
  for (;;) {
    std::vector<Real> t;
    Real x = unit(rng) - 0.5;
    for (int i = 0; i < count; ++i) {
      if (t.empty() || unit(rng) > 0.2) x += 0.05 + unit(rng);
      t.push_back(x);
    }
    if (clamped)
      for (int i = 0; i <= degree; ++i) {
        t[i] = t[degree];
        t[count - 1 - i] = t[count - 1 - degree];
      }
    bool ok = t[count - 1 - degree] > t[degree];
    for (int i = 0; i < count && ok; ++i) {
      const long m = std::count(t.begin(), t.end(), t[i]);
      const bool end = t[i] == t.front() || t[i] == t.back();
      ok = m <= (end ? degree + 1 : degree);
    }
    if (ok) return t;
  }
}

}  // namespace og::test
