// The transition curves of handbook Example 2.34: GC¹ by the intersection of the end tangents,
// GC² by continuing both curves (Split at ±2, then at 1/2) and sliding the middle point, and
// Cⁿ by continuations of degree 2n + 1 — checked on random curves.
#include <gtest/gtest.h>

#include "og/curves/bezier_curve.h"
#include "og/geo2d/str_l2d.h"
#include "test_helpers.h"

namespace og {
namespace {


// The continuation of c beyond its end point (at_start false) or beyond its start point, with
// the given number of control points, starting at the joint.
BezierCurve2d Continuation(const BezierCurve2d& c, bool at_start, int points) {
  BezierCurve2d e = c;
  if (e.GetPNum() < points) e.ElevateDegree(points - e.GetPNum());
  if (!at_start) {
    e.Split(2.0);
    e.Split(0.5, true);
    e.ReverseOrder();
  } else {
    e.Split(-2.0);
    e.Split(0.5);
  }
  return e;
}

// Two cubics c, d with d to the right of c (so that the constructions are not degenerate).
void RandomPair(std::mt19937_64& rng, BezierCurve2d& c, BezierCurve2d& d) {
  auto p = test::RandomPoints2d(rng, 4, 3), q = test::RandomPoints2d(rng, 4, 3);
  for (auto& x : p) x = x + V2d(-8, 0);
  for (auto& x : q) x = x + V2d(8, 0);
  c.Def(Black, 50, p);
  d.Def(Black, 50, q);
}

TEST(Transition, Gc1SharesTheTangentsAtBothJoints) {
  std::mt19937_64 rng(31);
  for (int trial = 0; trial < 100; ++trial) {
    BezierCurve2d c, d, s;
    RandomPair(rng, c, d);
    const StrL2d t1(c.GetControlPoint(3), c.GetControlPoint(2)), t2(d.GetControlPoint(0), d.GetControlPoint(1));
    const auto meet = t1.Intersection(t2);
    if (!meet) continue;
    s.Def(Black, 50, {c.GetControlPoint(3), *meet, d.GetControlPoint(0)});
    EXPECT_TRUE(s.CurvePoint(0).IsNear(c.CurvePoint(1), 1e-12));
    EXPECT_TRUE(s.CurvePoint(1).IsNear(d.CurvePoint(0), 1e-12));
    const V2d a = c.FirstDerivative(1).Normalized(), b = s.FirstDerivative(0).Normalized();
    const V2d e = s.FirstDerivative(1).Normalized(), f = d.FirstDerivative(0).Normalized();
    EXPECT_NEAR(std::fabs(Cross(a, b)), 0, 1e-9);
    EXPECT_NEAR(std::fabs(Cross(e, f)), 0, 1e-9);
  }
}

TEST(Transition, Gc2SharesTheOsculatingCirclesAtBothJoints) {
  std::mt19937_64 rng(32);
  int checked = 0;
  for (int trial = 0; trial < 100; ++trial) {
    BezierCurve2d c, d;
    RandomPair(rng, c, d);
    const BezierCurve2d e = Continuation(c, false, 5), f = Continuation(d, true, 5);
    const StrL2d s1(e.GetControlPoint(2), e.GetControlPoint(1) - e.GetControlPoint(0));
    const StrL2d s2(f.GetControlPoint(2), f.GetControlPoint(0) - f.GetControlPoint(1));
    const auto middle = s1.Intersection(s2);
    if (!middle) continue;
    BezierCurve2d s;
    s.Def(Black, 50, {e.GetControlPoint(0), e.GetControlPoint(1), *middle, f.GetControlPoint(1), f.GetControlPoint(0)});
    const Real k1 = c.Curvature(1), k2 = d.Curvature(0);
    EXPECT_NEAR(s.Curvature(0), k1, 1e-8 * (1 + std::fabs(k1))) << "trial " << trial;
    EXPECT_NEAR(s.Curvature(1), k2, 1e-8 * (1 + std::fabs(k2))) << "trial " << trial;
    EXPECT_NEAR(std::fabs(Cross(c.FirstDerivative(1).Normalized(), s.FirstDerivative(0).Normalized())), 0, 1e-9);
    EXPECT_NEAR(std::fabs(Cross(s.FirstDerivative(1).Normalized(), d.FirstDerivative(0).Normalized())), 0, 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(Transition, ContinuationsOfDegree2nPlus1GiveCn) {
  std::mt19937_64 rng(33);
  for (int n = 1; n <= 4; ++n) {
    BezierCurve2d c, d;
    RandomPair(rng, c, d);
    const int degree = 2 * n + 1;
    const BezierCurve2d e = Continuation(c, false, degree + 1), f = Continuation(d, true, degree + 1);
    std::vector<P2d> r(static_cast<std::size_t>(degree + 1));
    for (int i = 0; i <= degree; ++i) r[i] = i <= n ? e.GetControlPoint(i) : f.GetControlPoint(degree - i);
    BezierCurve2d s;
    s.Def(Black, 50, r);
    // The continuation e(t) = c(1 + t) and f(t) = d(−t): derivatives match with these signs.
    for (int j = 0; j <= n; ++j) {
      const V2d cj = c.Derivative(1, j), sj = s.Derivative(0, j);
      EXPECT_LT((cj - sj).Length(), 1e-8 * (1 + cj.Length())) << "n " << n << " derivative " << j;
      const V2d dj = d.Derivative(0, j), tj = s.Derivative(1, j);
      EXPECT_LT((dj - tj).Length(), 1e-8 * (1 + dj.Length())) << "n " << n << " derivative " << j;
    }
  }
}

}  // namespace
}  // namespace og
