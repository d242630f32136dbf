// NUBS and NURBS: de Boor against the basis-function sum, the basis as a partition of unity,
// clamped and closed curves of the handbook's second Def, knot insertion, interpolation,
// exact circles, derivatives, and the batch kernel on every instruction set.
#include <gtest/gtest.h>

#include <algorithm>

#include "og/core/error.h"
#include "og/curves/b_spline_curve.h"
#include "test_helpers.h"

namespace og {
namespace {

// Non-decreasing knots, some of them multiple (never more than `order` times), clamped (k-fold
// end knots) or not; drawn again until the domain [t_{k−1}, t_n] has positive length.
std::vector<Real> RandomKnots(std::mt19937_64& rng, int count, int order, bool clamped) {
  std::uniform_real_distribution<Real> step(0, 1);
  for (;;) {
    std::vector<Real> t;
    Real x = -2;
    for (int i = 0; i < count; ++i) {
      if (t.empty() || step(rng) > 0.15) x += 0.1 + step(rng);
      t.push_back(x);
    }
    if (clamped) {
      for (int i = 0; i < order; ++i) t[i] = t[order - 1];
      for (int i = 0; i < order; ++i) t[count - 1 - i] = t[count - order];
    }
    bool ok = t[count - order] > t[order - 1];
    for (int i = order; i < count; ++i) ok = ok && t[i] > t[i - order];
    if (ok) return t;
  }
}

TEST(NUBS2d, DeBoorEqualsTheCoxDeBoorBasisSum) {
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 400; ++trial) {
    const int k = 1 + trial % 6, pnum = k + trial % 7;
    const auto p = test::RandomPoints2d(rng, pnum);
    const auto t = RandomKnots(rng, pnum + k, k, trial % 2 == 0);
    NUBS2d c;
    c.Def(Black, 50, pnum + k, t.data(), pnum, p.data());
    const Real a = c.GetKnot(k - 1), b = c.GetKnot(pnum);
    for (int s = 0; s <= 40; ++s) {
      const Real u = a + (b - a) * s / 40;
      P2d sum(0, 0);
      for (int i = 0; i < pnum; ++i) sum = sum + c.BaseFunction(i, u) * p[i];
      EXPECT_LT(c.CurvePoint(u).Distance(sum), 1e-11) << "order " << k << " points " << pnum << " u " << u;
    }
  }
}

TEST(NUBS2d, TheBasisIsAPartitionOfUnityAndNonNegative) {
  std::mt19937_64 rng(22);
  for (int trial = 0; trial < 200; ++trial) {
    const int k = 1 + trial % 7, pnum = k + trial % 5;
    const auto t = RandomKnots(rng, pnum + k, k, trial % 3 == 0);
    NUBS2d c;
    c.Def(Black, 50, pnum + k, t.data(), pnum, test::RandomPoints2d(rng, pnum).data());
    const Real a = c.GetKnot(k - 1), b = c.GetKnot(pnum);
    for (int s = 0; s <= 50; ++s) {
      const Real u = std::min(b, a + (b - a) * s / 50);  // inside the domain, where the basis lives
      Real sum = 0;
      for (int i = 0; i < pnum; ++i) {
        const Real n = c.BaseFunction(i, u);
        EXPECT_GE(n, 0) << "N_" << i << " at " << u;
        // The support of N_i is [t_i, t_{i+k}].
        if (u < t[i] || u > t[i + k]) {
          EXPECT_EQ(n, 0);
        }
        sum += n;
      }
      EXPECT_NEAR(sum, 1, 1e-13) << "order " << k << " u " << u;
    }
  }
}

TEST(NUBS2d, ClampedSplinesInterpolateTheirEndPointsAndEndTangents) {
  std::mt19937_64 rng(23);
  for (int continuity = 0; continuity <= 5; ++continuity) {
    const auto p = test::RandomPoints2d(rng, 8);
    NUBS2d c;
    c.Def(Black, 50, 8, p.data(), continuity);
    const int k = continuity + 2;
    EXPECT_EQ(c.GetOrder(), k);
    EXPECT_EQ(c.GetKnotNum(), 8 + k);
    EXPECT_TRUE(c.CurvePoint(c.u1).IsNear(p[0], 1e-12));
    EXPECT_TRUE(c.CurvePoint(c.u2).IsNear(p[7], 1e-12));
    // C'(t_{k−1}) = (k − 1) / (t_k − t_1) · (d_1 − d_0), and alike at the end.
    const V2d start = (k - 1) / (c.GetKnot(k) - c.GetKnot(1)) * (p[1] - p[0]);
    const V2d end = (k - 1) / (c.GetKnot(8 + k - 2) - c.GetKnot(7)) * (p[7] - p[6]);
    EXPECT_LT((c.FirstDerivative(c.u1) - start).Length(), 1e-11);
    EXPECT_LT((c.FirstDerivative(c.u2) - end).Length(), 1e-11);
  }
}

TEST(NUBS3d, ClosedSplinesJoinWithContinuityKMinus2) {
  std::mt19937_64 rng(24);
  for (int continuity = 0; continuity <= 5; ++continuity) {
    const auto p = test::RandomPoints3d(rng, 7);
    NUBS3d c;
    c.Def(Black, 50, 7, p.data(), continuity, true);
    EXPECT_TRUE(c.IsClosed());
    const int k = c.GetOrder();
    EXPECT_EQ(k, continuity + 2);
    for (int j = 0; j <= k - 2; ++j)
      EXPECT_LT((c.Derivative(c.u1, j) - c.Derivative(c.u2, j)).Length(), 1e-10 * (1 + c.Derivative(c.u1, j).Length()))
          << "C^" << continuity << " derivative " << j;
    // Periodic: parameters beyond the domain wrap around.
    const Real period = c.u2 - c.u1;
    EXPECT_LT(c.CurvePoint(c.u1 + 0.3 + 2 * period).Distance(c.CurvePoint(c.u1 + 0.3)), 1e-12);
    EXPECT_LT(c.CurvePoint(c.u1 - 0.3).Distance(c.CurvePoint(c.u2 - 0.3)), 1e-12);
    // One order more jumps (in general).
    if (k >= 2) {
      EXPECT_GT((c.Derivative(c.u1, k - 1) - c.Derivative(c.u2, k - 1)).Length(), 1e-6);
    }
  }
}

TEST(NURBS2d, KnotInsertionLeavesTheCurveUnchanged) {
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<Real> unit(0, 1);
  for (int trial = 0; trial < 60; ++trial) {
    const int k = 2 + trial % 4, pnum = k + 3;
    const auto p = test::RandomPoints2d(rng, pnum);
    std::vector<Real> w;
    for (int i = 0; i < pnum; ++i) w.push_back(0.3 + 2 * unit(rng));
    const auto t = RandomKnots(rng, pnum + k, k, trial % 2 == 0);
    NURBS2d c, d;
    c.Def(Black, 50, pnum + k, t.data(), pnum, p.data(), w.data());
    d = c;
    for (int i = 0; i < 3; ++i) d.InsertKnot(c.u1 + (c.u2 - c.u1) * unit(rng));
    // An existing interior knot once more (when it is not yet of full multiplicity).
    const Real existing = c.GetKnot(pnum - 1);
    if (existing > c.u1 && existing < c.u2 && std::count(t.begin(), t.end(), existing) < k) d.InsertKnot(existing);
    else d.InsertKnot(0.5 * (c.u1 + c.u2));
    EXPECT_EQ(d.GetPointNum(), pnum + 4);
    EXPECT_EQ(d.GetKnotNum(), pnum + k + 4);
    for (int s = 0; s <= 60; ++s) {
      const Real u = c.u1 + (c.u2 - c.u1) * s / 60;
      EXPECT_LT(d.CurvePoint(u).Distance(c.CurvePoint(u)), 1e-11) << "trial " << trial << " u " << u;
    }
  }
}

TEST(NUBS2d, InterpolatingSplinesPassThroughThePointsAtChordLengthParameters) {
  std::mt19937_64 rng(26);
  for (int continuity = 1; continuity <= 4; ++continuity) {
    const auto q = test::RandomPoints2d(rng, 12);
    NUBS2d c;
    c.DefInterpolating(Black, 100, 12, q.data(), continuity);
    EXPECT_EQ(c.GetOrder(), continuity + 2);
    Real total = 0;
    for (int i = 1; i < 12; ++i) total += q[i].Distance(q[i - 1]);
    Real length = 0;
    for (int i = 0; i < 12; ++i) {
      if (i > 0) length += q[i].Distance(q[i - 1]);
      EXPECT_NEAR(c.GetInterpolationParameter(i), length / total, 1e-14);
      EXPECT_LT(c.CurvePoint(c.GetInterpolationParameter(i)).Distance(q[i]), 1e-10) << "C^" << continuity << " point " << i;
    }
  }
  NUBS2d c;
  const P2d twice[3] = {{0, 0}, {0, 0}, {1, 1}};
  EXPECT_THROW(c.DefInterpolating(Black, 50, 3, twice, 2), Error);
}

TEST(NURBS2d, NineWeightedPointsGiveAnExactCircle) {
  // The quadratic NURBS circle: corners of the square with weight √2/2, knots in quarters.
  const Real r = 2;
  NURBS2d c;
  test::DefNurbsCircle(c, r, 50);
  for (Real u = 0; u <= 1; u += 1.0 / 128) EXPECT_NEAR(c.CurvePoint(u).Distance(P2d(0, 0)), r, 1e-14);
  for (const P2d& q : c.CurvePoints(0, 1, 1001)) EXPECT_NEAR(q.Distance(P2d(0, 0)), r, 1e-13);
  for (Real u = 0.01; u < 1; u += 0.1) EXPECT_NEAR(c.Curvature(u), 1 / r, 1e-11);
}

TEST(NURBS2d, AGridFarFinerThanItsSpansGivesItsPoints) {
  // Three parameters 1e-300 apart: the next knot lies 1e299 grid steps away, beyond any integer.
  NURBS2d c;
  test::DefNurbsCircle(c, 2, 50);
  const std::vector<P2d> grid = c.CurvePoints(0, 1e-300, 3);
  ASSERT_EQ(grid.size(), 3u);
  for (const P2d& q : grid) EXPECT_LT(q.Distance(c.CurvePoint(0)), 1e-14);
}

TEST(NURBS3d, DerivativesAgreeWithDifferences) {
  std::mt19937_64 rng(27);
  const auto p = test::RandomPoints3d(rng, 9);
  const Real w[9] = {1, 2, 0.5, 1, 3, 1, 0.7, 1.2, 1};
  NURBS3d c;
  c.Def(Black, 50, 9, p.data(), w, 2);
  const Real h = 1e-5;
  for (Real u = c.u1 + 0.03; u < c.u2; u += 0.21) {
    const V3d d1 = (c.CurvePoint(u + h) - c.CurvePoint(u - h)) / (2 * h);
    EXPECT_LT((c.FirstDerivative(u) - d1).Length(), 1e-5 * (1 + d1.Length())) << u;
    const V3d d2 = (c.FirstDerivative(u + h) - c.FirstDerivative(u - h)) / (2 * h);
    EXPECT_LT((c.SecondDerivative(u) - d2).Length(), 1e-4 * (1 + d2.Length())) << u;
  }
}

TEST(NURBS3d, BatchEqualsDeBoorOnEveryInstructionSet) {
  std::mt19937_64 rng(28);
  std::uniform_real_distribution<Real> unit(0, 1);
  for (const char* isa : {"portable", "avx2", "avx512"}) {
    curves::ForceSplineKernelIsa(isa);
    for (int trial = 0; trial < 30; ++trial) {
      const int k = 1 + trial % 6, pnum = k + 5 + trial % 9;
      const auto p = test::RandomPoints3d(rng, pnum);
      std::vector<Real> w;
      for (int i = 0; i < pnum; ++i) w.push_back(0.2 + 2 * unit(rng));
      const auto t = RandomKnots(rng, pnum + k, k, trial % 2 == 1);
      NURBS3d r;
      NUBS3d c;
      r.Def(Black, 50, pnum + k, t.data(), pnum, p.data(), w.data());
      c.Def(Black, 50, pnum + k, t.data(), pnum, p.data());
      std::vector<Real> u;
      for (int i = 0; i < 203; ++i) u.push_back(r.u1 + (r.u2 - r.u1) * unit(rng));
      std::sort(u.begin(), u.end());
      u.front() = r.u1;
      u.back() = r.u2;
      const auto rb = r.CurvePoints(u), cb = c.CurvePoints(u);
      const auto rg = r.CurvePoints(r.u1, r.u2, 203), cg = c.CurvePoints(c.u1, c.u2, 203);
      for (std::size_t i = 0; i < u.size(); ++i) {
        EXPECT_LT(rb[i].Distance(r.CurvePoint(u[i])), 1e-10) << isa << " order " << k;
        EXPECT_LT(cb[i].Distance(c.CurvePoint(u[i])), 1e-10) << isa << " order " << k;
        const Real g = r.u1 + (r.u2 - r.u1) * i / 202;
        EXPECT_LT(rg[i].Distance(r.CurvePoint(g)), 1e-10) << isa << " order " << k;
        EXPECT_LT(cg[i].Distance(c.CurvePoint(g)), 1e-10) << isa << " order " << k;
      }
    }
  }
  curves::ForceSplineKernelIsa("best");
}

TEST(NUBS2d, TheHandbooksOpenAndClosedKnotVectors) {
  const P2d p[6] = {{0, 0}, {1, 2}, {3, 3}, {5, 2}, {6, 0}, {4, -2}};
  NUBS2d open, closed;
  open.Def(Black, 50, 6, p, 2);  // order 4: knots 0 0 0 0 1 2 3 3 3 3 (Figure 2.60, right)
  const Real expected[10] = {0, 0, 0, 0, 1, 2, 3, 3, 3, 3};
  ASSERT_EQ(open.GetKnotNum(), 10);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(open.GetKnot(i), expected[i]);
  closed.Def(Black, 50, 6, p, 2, true);  // 6 + 3 points, uniform knots 0 … 12
  EXPECT_EQ(closed.GetPointNum(), 9);
  EXPECT_EQ(closed.GetKnotNum(), 13);
  for (int i = 0; i < 13; ++i) EXPECT_EQ(closed.GetKnot(i), i);
  EXPECT_TRUE(closed.GetControlPoint(7).IsNear(p[1], 0));
  // Continuity 0: the curve is its control polygon.
  NUBS2d polygon;
  polygon.Def(Black, 50, 6, p, 0);
  EXPECT_TRUE(polygon.CurvePoint(0.5).IsNear(0.5 * (p[0] + p[1]), 1e-14));
}

}  // namespace
}  // namespace og
