// Projective geometry in space: reguli from projective point rows, polarity of a quadric.
#include <gtest/gtest.h>

#include <random>

#include "og/core/error.h"
#include "og/projective/cross_ratio.h"
#include "og/projective/quadric_polarity.h"
#include "og/projective/regulus.h"

namespace og {
namespace {

Projectivity3d SkewRows() {
  ProjScale3d a, b;
  a.Def(P3d(-4, 0, -3), P3d(0, 0, -3), P3d(3, 0, -3));
  b.Def(P3d(0, -5, 3), P3d(0, 1, 3), P3d(0, 4, 3));
  Projectivity3d p;
  return p.Def(a, b);
}

TEST(Projectivity3d, KeepsTheCrossRatioOfPointRows) {
  const Projectivity3d p = SkewRows();
  const P3d X(-1, 0, -3), Y(7, 0, -3);
  EXPECT_NEAR(CrossRatio(P3d(-4, 0, -3), P3d(0, 0, -3), X, Y),
              CrossRatio(P3d(0, -5, 3), P3d(0, 1, 3), p.MapPoint(X), p.MapPoint(Y)), 1e-12);
}

TEST(Regulus, ItsGeneratorsLieOnOneQuadric) {
  Regulus r;
  r.Def(Yellow, SkewRows(), 20, 10, -3, 2.5);
  const QuadricPolarity q = r.Quadric();
  for (Real u = -3; u <= 2.5; u += 0.37)
    for (Real v = -0.5; v <= 1.5; v += 0.25) {
      const P3d X = r.Point(u, v);
      ASSERT_TRUE(q.Contains(X, 1e-9)) << "u=" << u << " v=" << v << " value " << q.Value(X);
    }
  // The generators are pairwise skew: a regulus, not a cone or a pencil.
  const StrL3d g1 = r.Generator(-2), g2 = r.Generator(1);
  EXPECT_FALSE(g1.Intersection(g2).has_value());
  EXPECT_TRUE(q.IsRegular());
}

TEST(Regulus, SkewLinesAreRequired) {
  ProjScale3d a, b;
  a.Def(P3d(0, 0, 0), P3d(1, 0, 0), P3d(2, 0, 0));
  b.Def(P3d(0, 0, 0), P3d(0, 1, 0), P3d(0, 2, 0));
  Projectivity3d p;
  p.Def(a, b);
  Regulus r;
  EXPECT_THROW(r.Def(Yellow, p, 10, 10, 0, 1), Error);
}

TEST(QuadricPolarity, PolePolarAndTangentPlanes) {
  QuadricPolarity e;
  e.DefCentral(P3d(1, 2, 3), 4, 3, 2);  // an ellipsoid
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> u(-8, 8);
  for (int trial = 0; trial < 300; ++trial) {
    const P3d P(u(rng), u(rng), u(rng));
    if (P.Distance(P3d(1, 2, 3)) < 0.5) continue;
    const Plane polar = e.PolarPlane(P);
    ASSERT_LT(e.Pole(polar).Distance(P), 1e-9 * (1 + P.Distance(Origin))) << "trial " << trial;
    // Points of the polar plane are conjugate to P, and conjugacy is symmetric.
    const P3d R = polar.NormalProjectionOfPoint(P3d(u(rng), u(rng), u(rng)));
    EXPECT_TRUE(e.AreConjugate(P, R)) << "trial " << trial;
    EXPECT_TRUE(e.PolarPlane(R).Distance(P) < 1e-8 * (1 + P.Distance(Origin))) << "trial " << trial;
  }
  // On the quadric the polar plane is the tangent plane.
  const P3d S(1 + 4 * std::cos(0.3) * std::cos(0.7), 2 + 3 * std::cos(0.3) * std::sin(0.7), 3 + 2 * std::sin(0.3));
  ASSERT_TRUE(e.Contains(S));
  const Plane t = e.PolarPlane(S);
  EXPECT_LT(t.Distance(S), 1e-12);
  const V3d gradient((S.x - 1) / 16, (S.y - 2) / 9, (S.z - 3) / 4);
  EXPECT_LT((t.GetNormal() ^ gradient.Normalized()).Length(), 1e-12);
  EXPECT_THROW(e.PolarPlane(P3d(1, 2, 3)), Error);  // the centre: the plane at infinity
  EXPECT_THROW(e.Pole(Plane(P3d(1, 2, 3), V3d(0, 0, 1))), Error);
}

}  // namespace
}  // namespace og
