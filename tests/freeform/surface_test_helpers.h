// Seeded random nets, weights and knot vectors, and numerical derivatives for the surface tests.
#pragma once
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "og/core/ridders.h"
#include "og/draw/shape.h"
#include "og/freeform/spline_surface.h"
#include "../curves/random_knots.h"

namespace og {

// The norm Ridders' extrapolation measures vectors with (found by argument-dependent lookup).
inline Real Norm(const V3d& v) { return v.Length(); }

}  // namespace og

namespace og::test {

inline freeform::Net RandomNet(std::mt19937_64& rng, int rows, int cols, Real spread = 10) {
  std::uniform_real_distribution<Real> x(-spread, spread);
  freeform::Net net(static_cast<std::size_t>(rows));
  for (auto& row : net)
    for (int j = 0; j < cols; ++j) row.emplace_back(x(rng), x(rng), x(rng));
  return net;
}

inline freeform::NetWeights RandomWeights(std::mt19937_64& rng, int rows, int cols, Real lo = 0.5, Real hi = 2) {
  std::uniform_real_distribution<Real> x(lo, hi);
  freeform::NetWeights w(static_cast<std::size_t>(rows));
  for (auto& row : w)
    for (int j = 0; j < cols; ++j) row.push_back(x(rng));
  return w;
}

inline Real NetScale(const freeform::Net& net) {
  Real s = 1;
  for (const auto& row : net)
    for (const P3d& p : row) s = std::max(s, p.ToVector().Length());
  return s;
}

// Ridders' extrapolation of central differences of SurfacePoint in u and in v.
inline void NumericalFirst(ParamSurface& s, Real u, Real v, V3d& su, V3d& sv, Real h) {
  su = RiddersLimit<V3d>([&](Real d) { return (s.SurfacePoint(u + d, v) - s.SurfacePoint(u - d, v)) / (2 * d); }, h);
  sv = RiddersLimit<V3d>([&](Real d) { return (s.SurfacePoint(u, v + d) - s.SurfacePoint(u, v - d)) / (2 * d); }, h);
}

// The second derivatives as differences of the exact first ones.
inline void NumericalSecond(ParamSurface& s, Real u, Real v, V3d& suu, V3d& suv, V3d& svv, Real h) {
  auto first = [&](Real a, Real b, bool in_u) {
    V3d x, y;
    s.FirstDerivatives(a, b, x, y);
    return in_u ? x : y;
  };
  suu = RiddersLimit<V3d>([&](Real d) { return (first(u + d, v, true) - first(u - d, v, true)) / (2 * d); }, h);
  suv = RiddersLimit<V3d>([&](Real d) { return (first(u + d, v, false) - first(u - d, v, false)) / (2 * d); }, h);
  svv = RiddersLimit<V3d>([&](Real d) { return (first(u, v + d, false) - first(u, v - d, false)) / (2 * d); }, h);
}

// The point of a bicubic patch (a POV-Ray bicubic_patch) at (s, t) in [0, 1]²: the Bernstein sum.
inline P3d BicubicPoint(const BezierPatchShape::Patch& b, Real s, Real t) {
  const auto bernstein = [](int i, Real x) {
    const Real c[4] = {1, 3, 3, 1};
    return c[i] * std::pow(x, i) * std::pow(1 - x, 3 - i);
  };
  V3d sum(0, 0, 0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) sum += bernstein(i, s) * bernstein(j, t) * b[static_cast<std::size_t>(4 * i + j)].ToVector();
  return P3d(sum);
}

// The ends of the spans of the knots t in [lo, hi]: the parameters where the patches meet.
inline std::vector<Real> SpanEnds(const std::vector<Real>& t, Real lo, Real hi) {
  std::vector<Real> ends{lo};
  for (const Real x : t)
    if (x > ends.back() && x < hi) ends.push_back(x);
  ends.push_back(hi);
  return ends;
}

}  // namespace og::test
