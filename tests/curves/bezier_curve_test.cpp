// Bézier curves: de Casteljau against the Bernstein form, splitting and enlarging, degree
// elevation, derivatives, the construction of Figure 2.48, the batch kernel on every ISA.
#include <gtest/gtest.h>

#include "og/core/error.h"
#include "og/curves/bezier_curve.h"
#include "test_helpers.h"

namespace og {
namespace {

using test::Bernstein;

P2d BernsteinSum(const std::vector<P2d>& b, Real u) {
  const int n = static_cast<int>(b.size()) - 1;
  P2d s(0, 0);
  for (int i = 0; i <= n; ++i) s = s + Bernstein(n, i, u) * b[i];
  return s;
}

TEST(BezierCurve2d, DeCasteljauEqualsTheBernsteinSum) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 10;
    const auto b = test::RandomPoints2d(rng, n + 1);
    BezierCurve2d c;
    c.Def(Black, 50, b);
    for (Real u = -0.5; u <= 1.5; u += 0.0625) {
      const P2d expected = BernsteinSum(b, u);
      EXPECT_NEAR(c.CurvePoint(u).Distance(expected), 0, 1e-10 * (1 + std::pow(2.0, n))) << "degree " << n << " u " << u;
    }
  }
}

TEST(BezierCurve2d, StartsAndEndsAtTheEndPointsTangentToTheEndEdges) {
  std::mt19937_64 rng(2);
  const auto b = test::RandomPoints2d(rng, 5);
  BezierCurve2d c;
  c.Def(Black, 50, 5, b.data());
  EXPECT_TRUE(c.CurvePoint(0).IsNear(b[0], 1e-14));
  EXPECT_TRUE(c.CurvePoint(1).IsNear(b[4], 1e-13));
  const V2d t0 = c.FirstDerivative(0), t1 = c.FirstDerivative(1);
  EXPECT_NEAR((t0 - 4 * (b[1] - b[0])).Length(), 0, 1e-12);
  EXPECT_NEAR((t1 - 4 * (b[4] - b[3])).Length(), 0, 1e-12);
}

TEST(BezierCurve2d, BothHalvesOfASplitReproduceTheCurve) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const auto b = test::RandomPoints2d(rng, 2 + trial % 7);
    BezierCurve2d c, first, second;
    c.Def(Black, 50, b);
    first.Def(Black, 50, b);
    second.Def(Black, 50, b);
    const Real u0 = 0.1 + 0.8 * (trial % 10) / 9.0;
    first.Split(u0);
    second.Split(u0, true);
    // The second half starts at the old end point (handbook); ReverseOrder undoes that.
    EXPECT_TRUE(second.GetControlPoint(0).IsNear(b.back(), 1e-12));
    for (Real s = 0; s <= 1; s += 0.05) {
      EXPECT_TRUE(first.CurvePoint(s).IsNear(c.CurvePoint(u0 * s), 1e-10));
      EXPECT_TRUE(second.CurvePoint(s).IsNear(c.CurvePoint(1 - s * (1 - u0)), 1e-10));
    }
    second.ReverseOrder();
    for (Real s = 0; s <= 1; s += 0.05) EXPECT_TRUE(second.CurvePoint(s).IsNear(c.CurvePoint(u0 + s * (1 - u0)), 1e-10));
  }
}

TEST(BezierCurve2d, SplittingOutsideTheIntervalEnlargesTheCurve) {
  std::mt19937_64 rng(4);
  const auto b = test::RandomPoints2d(rng, 4);
  BezierCurve2d c, longer, backwards;
  c.Def(Black, 50, b);
  longer.Def(Black, 50, b);
  backwards.Def(Black, 50, b);
  longer.Split(2.0);
  backwards.Split(-2.0);
  for (Real s = 0; s <= 1; s += 0.05) {
    EXPECT_TRUE(longer.CurvePoint(s).IsNear(c.CurvePoint(2 * s), 1e-9));
    EXPECT_TRUE(backwards.CurvePoint(s).IsNear(c.CurvePoint(-2 * s), 1e-9));
  }
}

TEST(BezierCurve2d, DegreeElevationLeavesTheCurveUnchanged) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    const auto b = test::RandomPoints2d(rng, 2 + trial % 6);
    BezierCurve2d c, e;
    c.Def(Black, 50, b);
    e.Def(Black, 50, b);
    e.ElevateDegree(1 + trial % 4);
    EXPECT_EQ(e.GetPNum(), c.GetPNum() + 1 + trial % 4);
    EXPECT_TRUE(e.GetControlPoint(0).IsNear(b.front(), 1e-14));
    EXPECT_TRUE(e.GetControlPoint(e.GetPNum() - 1).IsNear(b.back(), 1e-14));
    for (Real u = 0; u <= 1; u += 0.02) EXPECT_TRUE(e.CurvePoint(u).IsNear(c.CurvePoint(u), 1e-11));
  }
}

TEST(BezierCurve2d, DerivativesAgreeWithDifferencesOfTheBernsteinSum) {
  std::mt19937_64 rng(6);
  const auto b = test::RandomPoints2d(rng, 6);
  BezierCurve2d c;
  c.Def(Black, 50, b);
  const Real h = 1e-4;
  for (Real u = 0.05; u < 1; u += 0.1) {
    const V2d d1 = (BernsteinSum(b, u + h) - BernsteinSum(b, u - h)) / (2 * h);
    const V2d d2 = (BernsteinSum(b, u + h).ToVector() - 2 * BernsteinSum(b, u).ToVector() + BernsteinSum(b, u - h).ToVector()) / (h * h);
    EXPECT_NEAR((c.FirstDerivative(u) - d1).Length(), 0, 1e-6 * d1.Length());
    EXPECT_NEAR((c.SecondDerivative(u) - d2).Length(), 0, 1e-4 * (1 + d2.Length()));
  }
  EXPECT_NEAR(c.Derivative(0.3, 6).Length(), 0, 0);  // above the degree
}

TEST(BezierCurve2d, DeCasteljauPointsOfFigure248) {
  const std::vector<P2d> b = {{-10, -7}, {-8, 4}, {5, 7}, {10, -7}};
  BezierCurve2d c;
  c.Def(Black, 50, b);
  const Real u = 0.4;
  const auto levels = c.DeCasteljauPoints(u);
  ASSERT_EQ(levels.size(), 4u);
  for (int r = 0; r < 4; ++r) EXPECT_EQ(levels[r].size(), 4u - r);
  // B_{i,r} divides B_{i,r−1} B_{i+1,r−1} in the ratio u : 1 − u.
  for (int r = 1; r < 4; ++r)
    for (std::size_t i = 0; i < levels[r].size(); ++i)
      EXPECT_TRUE(levels[r][i].IsNear((1 - u) * levels[r - 1][i] + u * levels[r - 1][i + 1], 1e-13));
  EXPECT_TRUE(levels[3][0].IsNear(c.CurvePoint(u), 1e-13));
  // B_{0,2} B_{1,2} is the tangent: 3 (B_{1,2} − B_{0,2}) is the velocity.
  EXPECT_NEAR((3 * (levels[2][1] - levels[2][0]) - c.FirstDerivative(u)).Length(), 0, 1e-12);
}

TEST(BezierCurve3d, BatchEqualsDeCasteljauOnEveryInstructionSet) {
  std::mt19937_64 rng(7);
  for (const char* isa : {"portable", "avx2", "avx512"}) {
    curves::ForceSplineKernelIsa(isa);
    for (int n = 1; n <= 9; ++n) {
      const auto b = test::RandomPoints3d(rng, n + 1);
      BezierCurve3d c;
      c.Def(Black, 50, b);
      std::vector<Real> u;
      for (int i = 0; i < 37; ++i) u.push_back(i / 36.0);
      const auto batch = c.CurvePoints(u);
      const auto grid = c.CurvePoints(0, 1, 37);
      for (std::size_t i = 0; i < u.size(); ++i) {
        EXPECT_LT(batch[i].Distance(c.CurvePoint(u[i])), 1e-11) << isa << " degree " << n;
        EXPECT_LT(grid[i].Distance(c.CurvePoint(u[i])), 1e-11) << isa << " degree " << n;
      }
    }
  }
  curves::ForceSplineKernelIsa("best");
}

TEST(BezierCurve2d, ControlPointsAreIndexedFromZero) {
  BezierCurve2d c;
  const P2d p[3] = {{0, 0}, {1, 2}, {3, 0}};
  c.Def(Black, 20, 3, p);
  EXPECT_EQ(c.GetPNum(), 3);
  c.SetControlPoint(1, P2d(1, 4));
  EXPECT_TRUE(c.CurvePoint(0.5).IsNear(P2d(1.25, 2), 1e-14));
  EXPECT_THROW(c.GetControlPoint(3), Error);
  EXPECT_THROW(c.SetControlPoint(-1, P2d(0, 0)), Error);
}

TEST(BezierCurve2d, BadInputIsAnErrorNamingTheCurve) {
  BezierCurve2d c;
  const P2d one[1] = {{0, 0}};
  try {
    c.Def(Black, 20, 1, one);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("BezierCurve2d::Def"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at least 2"), std::string::npos) << e.what();
  }
  const P2d p[2] = {{0, 0}, {1, std::nan("")}};
  EXPECT_THROW(c.Def(Black, 20, 2, p), Error);
  const P2d q[2] = {{0, 0}, {1, 1}};
  c.Def(Black, 20, 2, q);
  EXPECT_THROW(c.ElevateDegree(-1), Error);
  EXPECT_THROW(c.Split(std::nan("")), Error);
}

}  // namespace
}  // namespace og
