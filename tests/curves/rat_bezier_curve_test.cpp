// Rational Bézier curves: exact circular arcs, the three conic types of the lecture, points at
// infinity (zero weights), splitting and elevation in homogeneous coordinates, derivatives.
#include <gtest/gtest.h>

#include "og/core/error.h"
#include "og/core/null_space.h"
#include "og/curves/bezier_curve.h"
#include "test_helpers.h"

namespace og {
namespace {

// b² − 4ac of the conic through six curve points, the conic normalised to unit length.
Real Discriminant(RatBezierCurve2d& c) {
  std::vector<std::vector<Real>> rows;
  for (Real u : {0.0, 0.17, 0.35, 0.5, 0.71, 0.9, 1.0}) {
    const P2d p = c.CurvePoint(u);
    rows.push_back({p.x * p.x, p.x * p.y, p.y * p.y, p.x, p.y, 1});
  }
  const auto r = NullVector(rows);
  EXPECT_LT(r.smallest, 1e-12);  // the points lie on a conic
  return r.x[1] * r.x[1] - 4 * r.x[0] * r.x[2];
}

TEST(RatBezierCurve2d, QuadraticWithWeightCosHalfAngleIsAnExactCircularArc) {
  const P2d m(1, -2);
  for (Real degrees : {30.0, 90.0, 120.0, 170.0}) {
    const Real half = Arc(degrees) / 2, r = 3;
    const P2d p[3] = {m + r * V2d(std::cos(-half), std::sin(-half)), m + (r / std::cos(half)) * V2d(1, 0),
                      m + r * V2d(std::cos(half), std::sin(half))};
    const Real w[3] = {1, std::cos(half), 1};
    RatBezierCurve2d c;
    c.Def(Black, 50, 3, p, w);
    for (Real u = 0; u <= 1; u += 1.0 / 64) EXPECT_NEAR(c.CurvePoint(u).Distance(m), r, 1e-14 * r) << degrees << " " << u;
    // The batch kernel draws the same circle.
    for (const P2d& q : c.CurvePoints(0, 1, 101)) EXPECT_NEAR(q.Distance(m), r, 1e-13 * r);
    // Curvature 1/r everywhere.
    for (Real u = 0.1; u < 1; u += 0.2) EXPECT_NEAR(c.Curvature(u), 1 / r, 1e-12);
  }
}

TEST(RatBezierCurve2d, TheMiddleWeightGivesEllipseParabolaOrHyperbola) {
  const P2d p[3] = {{-4, 0}, {0, 5}, {4, 1}};
  for (Real w : {0.3, 0.8, 1.0, 1.5, 4.0}) {
    const Real weights[3] = {1, w, 1};
    RatBezierCurve2d c;
    c.Def(Black, 50, 3, p, weights);
    const Real d = Discriminant(c);
    if (w < 1) {
      EXPECT_LT(d, -1e-6) << "w = " << w << ": an ellipse";
    }
    if (w == 1) {
      EXPECT_NEAR(d, 0, 1e-10) << "w = 1: a parabola";
    }
    if (w > 1) {
      EXPECT_GT(d, 1e-6) << "w = " << w << ": a hyperbola";
    }
  }
}

TEST(RatBezierCurve2d, EqualWeightsGiveTheIntegralCurve) {
  std::mt19937_64 rng(11);
  const auto b = test::RandomPoints2d(rng, 6);
  RatBezierCurve2d r;
  BezierCurve2d c;
  r.Def(Black, 50, b, std::vector<Real>(6, 2.5));
  c.Def(Black, 50, b);
  for (Real u = 0; u <= 1; u += 0.05) EXPECT_TRUE(r.CurvePoint(u).IsNear(c.CurvePoint(u), 1e-12));
}

TEST(RatBezierCurve2d, AZeroWeightPutsTheControlPointAtInfinity) {
  // Weight 0 at the middle: the point (x, y) is a direction, C = ((1−u)² P0 + 2u(1−u) d + u² P2) / ((1−u)² + u²).
  const P2d p[3] = {{0, 0}, {1, 1}, {4, 0}};
  const Real w[3] = {1, 0, 1};
  RatBezierCurve2d c;
  c.Def(Black, 50, 3, p, w);
  for (Real u = 0; u <= 1; u += 0.1) {
    const Real a = (1 - u) * (1 - u), b = 2 * u * (1 - u), e = u * u;
    const P2d expected((a * 0 + b * 1 + e * 4) / (a + e), (b * 1) / (a + e));
    EXPECT_TRUE(c.CurvePoint(u).IsNear(expected, 1e-13)) << u;
  }
  // Weight 0 at an end: the curve starts at infinity; drawing it leaves a gap there, no NaN.
  const Real w0[3] = {0, 1, 1};
  c.Def(Black, 50, 3, p, w0);
  EXPECT_FALSE(std::isfinite(c.CurvePoint(0).x) && std::isfinite(c.CurvePoint(0).y));
  EXPECT_TRUE(std::isfinite(c.CurvePoint(0.5).x));
}

TEST(RatBezierCurve3d, SplitAndElevationWorkInHomogeneousCoordinates) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<Real> weight(0.2, 3);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 2 + trial % 6;
    const auto b = test::RandomPoints3d(rng, n + 1);
    std::vector<Real> w;
    for (int i = 0; i <= n; ++i) w.push_back(weight(rng));
    RatBezierCurve3d c, first, second, elevated;
    c.Def(Black, 50, b, w);
    first = second = elevated = c;
    first.Split(0.3);
    second.Split(0.3, true);
    second.ReverseOrder();
    elevated.ElevateDegree(2);
    for (Real s = 0; s <= 1; s += 0.05) {
      EXPECT_LT(first.CurvePoint(s).Distance(c.CurvePoint(0.3 * s)), 1e-10);
      EXPECT_LT(second.CurvePoint(s).Distance(c.CurvePoint(0.3 + 0.7 * s)), 1e-10);
      EXPECT_LT(elevated.CurvePoint(s).Distance(c.CurvePoint(s)), 1e-10);
    }
  }
}

TEST(RatBezierCurve3d, DerivativesAgreeWithDifferences) {
  std::mt19937_64 rng(13);
  const auto b = test::RandomPoints3d(rng, 5);
  RatBezierCurve3d c;
  c.Def(Black, 50, b, {1, 2, 0.5, 3, 1});
  const Real h = 1e-4;
  for (Real u = 0.05; u < 1; u += 0.15) {
    const V3d d1 = (c.CurvePoint(u + h) - c.CurvePoint(u - h)) / (2 * h);
    const V3d d2 = (c.CurvePoint(u + h).ToVector() - 2 * c.CurvePoint(u).ToVector() + c.CurvePoint(u - h).ToVector()) / (h * h);
    EXPECT_LT((c.FirstDerivative(u) - d1).Length(), 1e-6 * (1 + d1.Length()));
    EXPECT_LT((c.SecondDerivative(u) - d2).Length(), 1e-3 * (1 + d2.Length()));
  }
}

TEST(RatBezierCurve2d, NegativeWeightsAreAnError) {
  const P2d p[3] = {{0, 0}, {1, 1}, {2, 0}};
  const Real w[3] = {1, -0.5, 1};
  RatBezierCurve2d c;
  try {
    c.Def(Black, 50, 3, p, w);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("RatBezierCurve2d::Def"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("non-negative"), std::string::npos) << e.what();
  }
  const Real ok[3] = {1, 1, 1};
  c.Def(Black, 50, 3, p, ok);
  EXPECT_THROW(c.SetWeight(1, -1), Error);
  BezierCurve2d integral;
  integral.Def(Black, 50, 3, p);
  EXPECT_THROW(integral.SetWeight(0, 2), Error);
}

}  // namespace
}  // namespace og
