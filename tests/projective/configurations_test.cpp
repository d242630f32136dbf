// Desargues' configuration, the complete quadrangle and quadrilateral.
#include <gtest/gtest.h>

#include <random>

#include "og/core/error.h"
#include "og/projective/complete_quadrangle.h"
#include "og/projective/complete_quadrilateral.h"
#include "og/projective/cross_ratio.h"
#include "og/projective/desargues.h"
#include "random_projective.h"

namespace og {
namespace {

TEST(Desargues, TheThreePointsAreCollinearForTrianglesInPerspective) {
  std::mt19937 rng(4711);
  std::uniform_real_distribution<Real> ratio(-2.5, 2.5);
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const P2d Z = test::RandomPoint(rng);
    const P2d T[3] = {test::RandomPoint(rng), test::RandomPoint(rng), test::RandomPoint(rng)};
    if (std::fabs(Cross(T[1] - T[0], T[2] - T[0])) < 2) continue;
    const Real ta = ratio(rng), tb = ratio(rng), tc = ratio(rng);
    if (std::fabs(ta - 1) < 0.1 || std::fabs(tb - 1) < 0.1 || std::fabs(tc - 1) < 0.1) continue;
    DesarguesConfiguration d;
    try {
      d.Def(Z, T, ta, tb, tc);
    } catch (const Error&) {
      continue;  // the second triangle degenerated
    }
    ASSERT_TRUE(d.IsPerspective()) << "trial " << trial;
    const auto z = d.Center();
    ASSERT_TRUE(z.has_value()) << "trial " << trial;
    EXPECT_TRUE(z->IsNear(Z, 1e-8 * (1 + Z.Distance(Origin2d)))) << "trial " << trial;
    const auto s = d.AxisPoints();
    if (!s[0] || !s[1] || !s[2]) continue;
    if (s[0]->Distance(Origin2d) > 1e3 || s[1]->Distance(Origin2d) > 1e3 || s[2]->Distance(Origin2d) > 1e3) continue;
    const Real spread = std::max({s[0]->Distance(*s[1]), s[1]->Distance(*s[2]), s[0]->Distance(*s[2]), 1.0});
    ASSERT_LT(std::fabs(Cross(*s[1] - *s[0], *s[2] - *s[0])), 1e-9 * spread * spread)
        << "trial " << trial << ": Z=(" << Z.x << ", " << Z.y << ") ratios " << ta << " " << tb << " " << tc;
    ++checked;
  }
  EXPECT_GT(checked, 1500);
}

TEST(Desargues, TrianglesNotInPerspectiveHaveNoAxis) {
  const P2d T[3] = {{0, 0}, {4, 0}, {0, 3}}, T1[3] = {{1, 1}, {5, 2}, {-1, 5}};
  DesarguesConfiguration d;
  d.Def(T, T1);
  EXPECT_FALSE(d.IsPerspective());
  EXPECT_THROW(d.Axis(), Error);
  const P2d degenerate[3] = {{0, 0}, {1, 1}, {2, 2}};
  EXPECT_THROW(d.Def(T, degenerate), Error);
}

TEST(Desargues, InSpaceTheAxisIsTheMeetOfThePlanes) {
  const P3d Z(0, 0, 10);
  const P3d T[3] = {{-3, -2, 0}, {4, -1, 1}, {0, 4, -1}};
  const Real t[3] = {0.4, 0.6, 0.5};
  P3d T1[3];
  for (int i = 0; i < 3; ++i) T1[i] = Z + t[i] * (T[i] - Z);
  std::array<P3d, 3> s{};
  const StrL3d axis = DesarguesAxis(T, T1, &s);
  for (const P3d& p : s) EXPECT_LT(axis.Distance(p), 1e-9);
}

TEST(CompleteQuadrangle, EverySideCarriesAHarmonicQuadruple) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 500; ++trial) {
    CompleteQuadrangle q;
    try {
      q.Def(test::RandomPoint(rng), test::RandomPoint(rng), test::RandomPoint(rng), test::RandomPoint(rng));
    } catch (const Error&) {
      continue;
    }
    for (int side : {1, 3, 5}) {
      const auto d = q.DiagonalPoint((side + 1) / 2);
      const auto h = q.HarmonicPoint(side);
      if (!d || !h || d->Distance(Origin2d) > 1e3 || h->Distance(Origin2d) > 1e3) continue;
      const int b = (side + 3) / 2;  // sides 1, 3, 5 are AB, AC, AD
      ASSERT_NEAR(CrossRatio(q.Vertex(1), q.Vertex(b), *d, *h), -1, 1e-7) << "trial " << trial << " side " << side;
    }
  }
  CompleteQuadrangle q;
  EXPECT_THROW(q.Def(P2d(0, 0), P2d(1, 1), P2d(2, 2), P2d(3, 0)), Error);
}

TEST(CompleteQuadrilateral, VerticesDiagonalsAndHarmonicPencils) {
  CompleteQuadrilateral q;
  q.Def(StrL2d(P2d(0, 0), V2d(1, 0)), StrL2d(P2d(0, 0), V2d(0, 1)), StrL2d(P2d(5, 0), V2d(-1, 2)),
        StrL2d(P2d(0, -1), V2d(1, 1)));
  EXPECT_TRUE(q.Vertex(1).IsNear(Origin2d, 1e-12));
  // At vertex a∩b: the sides a, b, the diagonal through it and the line to the meet of the other
  // two diagonals are harmonic.
  const P2d V = q.Vertex(1);
  const auto m = q.DiagonalMeet(2, 3);
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(CrossRatio(q.Side(1), q.Side(2), q.Diagonal(1), StrL2d(V, *m)), -1, 1e-12);
  EXPECT_THROW(q.Def(StrL2d(P2d(0, 0), V2d(1, 0)), StrL2d(P2d(0, 0), V2d(0, 1)), StrL2d(P2d(0, 0), V2d(1, 1)),
                     StrL2d(P2d(0, -1), V2d(1, 3))),
               Error);
}

}  // namespace
}  // namespace og
