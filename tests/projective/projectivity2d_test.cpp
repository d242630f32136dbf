#include "og/projective/projectivity2d.h"

#include <gtest/gtest.h>

#include <random>

#include "og/core/error.h"
#include "og/projective/cross_ratio.h"
#include "random_projective.h"

namespace og {
namespace {

TEST(Projectivity2d, MapsItsThreePairsAndKeepsCrossRatios) {
  ProjScale2d s1, s2;
  s1.Def(P2d(0, 0), P2d(1, 0), P2d(3, 0));
  s2.Def(P2d(0, 1), P2d(2, 3), P2d(5, 6));
  Projectivity2d p;
  p.Def(s1, s2);
  EXPECT_TRUE(p.MapPoint(P2d(0, 0)).IsNear(P2d(0, 1), 1e-12));
  EXPECT_TRUE(p.MapPoint(P2d(1, 0)).IsNear(P2d(2, 3), 1e-12));
  EXPECT_TRUE(p.MapPoint(P2d(3, 0)).IsNear(P2d(5, 6), 1e-12));
  const P2d X(-2, 0), Y(7.5, 0);
  EXPECT_NEAR(CrossRatio(P2d(0, 0), P2d(1, 0), X, Y),
              CrossRatio(P2d(0, 1), P2d(2, 3), p.MapPoint(X), p.MapPoint(Y)), 1e-12);
  // Inverse.
  EXPECT_TRUE(p.Inverse().MapPoint(p.MapPoint(X)).IsNear(X, 1e-12));
}

TEST(Projectivity2d, PencilsAndMixedScales) {
  ProjScale2d pencil, row;
  pencil.DefPencil(P2d(0, 5), P2d(-2, 0), P2d(0, 0), P2d(3, 0));
  row.Def(P2d(-2, 0), P2d(0, 0), P2d(3, 0));
  Projectivity2d p;
  p.Def(pencil, row);  // the perspectivity: each line to its intersection with y = 0
  const StrL2d x(P2d(0, 5), V2d(1, -1));
  EXPECT_TRUE(p.MapLineToPoint(x).IsNear(P2d(5, 0), 1e-12));
  EXPECT_THROW(p.MapPoint(P2d(1, 0)), Error);
  EXPECT_TRUE(p.Inverse().MapPointToLine(P2d(5, 0)).Distance(P2d(5, 0)) < 1e-12);
}

TEST(Projectivity2d, FixedPointsAndInvolutions) {
  // t → 2t on the x-axis: fixed points 0 and ∞ (only 0 is finite).
  ProjScale2d a, b;
  a.Def(P2d(0, 0), P2d(1, 0), P2d(2, 0));
  b.Def(P2d(0, 0), P2d(2, 0), P2d(4, 0));
  Projectivity2d p;
  p.Def(a, b);
  P2d F1, F2;
  ASSERT_EQ(p.FixedPoints(F1, F2), 1);
  EXPECT_TRUE(F1.IsNear(Origin2d, 1e-12));
  // t → 6 / t fixes ±√6, and swaps 1 and 6: an involution.
  b.Def(P2d(6, 0), P2d(3, 0), P2d(2, 0));  // the images of 1, 2, 3
  a.Def(P2d(1, 0), P2d(2, 0), P2d(3, 0));
  p.Def(a, b);
  ASSERT_EQ(p.FixedPoints(F1, F2), 2);
  EXPECT_NEAR(std::fabs(F1.x), std::sqrt(6.0), 1e-12);
  EXPECT_NEAR(F1.x + F2.x, 0, 1e-12);
  EXPECT_TRUE(p.IsInvolution());
  // Every projectivity swapping two points is an involution; the fixed points are harmonic to each pair.
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> u(-5, 5);
  for (int trial = 0; trial < 200; ++trial) {
    const StrL2d line(test::RandomPoint(rng), test::RandomPoint(rng, 1) - Origin2d + V2d(0.1, 0.3));
    const P2d A = line.InBetweenPoint(u(rng)), A1 = line.InBetweenPoint(u(rng) + 11), B = line.InBetweenPoint(u(rng) - 11);
    const P2d B1 = line.InBetweenPoint(u(rng) + 23);
    Projectivity2d inv;
    inv.DefInvolution(A, A1, B, B1);
    ASSERT_TRUE(inv.IsInvolution()) << "trial " << trial;
    EXPECT_TRUE(inv.MapPoint(A1).IsNear(A, 1e-9)) << "trial " << trial;
    EXPECT_TRUE(inv.MapPoint(B1).IsNear(B, 1e-9)) << "trial " << trial;
    if (inv.FixedPoints(F1, F2) == 2) {
      EXPECT_NEAR(CrossRatio(F1, F2, A, A1), -1, 1e-8) << "trial " << trial;
    }
  }
}

TEST(Projectivity2d, SteinersGeneratedPointsLieOnTheConic) {
  std::mt19937 rng(1234);
  int conics = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const P2d U = test::RandomPoint(rng), V = test::RandomPoint(rng);
    ProjScale2d s1, s2;
    try {
      s1.DefPencil(U, test::RandomPoint(rng), test::RandomPoint(rng), test::RandomPoint(rng));
      s2.DefPencil(V, test::RandomPoint(rng), test::RandomPoint(rng), test::RandomPoint(rng));
    } catch (const Error&) {
      continue;  // a random point fell on the centre
    }
    Projectivity2d p;
    p.Def(s1, s2);
    // Five well separated points fix the conic well.
    bool separated = true;
    std::vector<P2d> five{U, V};
    try {
      for (int i = 1; i <= 3; ++i) five.push_back(p.GeneratedPoint(s1.GetLine(i)));
    } catch (const Error&) {
      continue;  // a pair of parallel lines
    }
    for (std::size_t i = 0; i < 5; ++i)
      for (std::size_t j = i + 1; j < 5; ++j) separated = separated && five[i].Distance(five[j]) > 1 && five[i].Distance(five[j]) < 50;
    if (!separated) continue;
    Conic c;
    try {
      c = p.SteinerConic(Black);
    } catch (const Error&) {
      continue;  // nearly perspective pencils
    }
    ++conics;
    for (Real deg = 0; deg < 180; deg += 7.3) {
      const StrL2d x = s1.LineAt(deg);
      const auto y = p.MapLine(x);
      if (x.IsParallel(y, 1e-3)) continue;  // the generated point is far away
      const P2d X = p.GeneratedPoint(x);
      if (X.Distance(Origin2d) > 100) continue;
      ASSERT_TRUE(c.ContainsPoint(X, 1e-9 * (1 + X.Distance(Origin2d)))) << "trial " << trial << " angle " << deg << " value " << c.Value(X);
    }
  }
  EXPECT_GT(conics, 100);
}

TEST(Projectivity2d, SteinerConicOfPointRowsTouchesTheJoiningLines) {
  ProjScale2d r1, r2;
  r1.Def(P2d(-6, 0), P2d(-3, 0), P2d(0, 0));
  r2.Def(P2d(0, 6), P2d(2, 4), P2d(5, 1));
  Projectivity2d p;
  p.Def(r1, r2);
  const Conic c = p.SteinerConic(Black);
  for (Real t = -5; t <= 5; t += 0.7) {
    // A tangent's pole is its point of contact: on the line and on the conic.
    const StrL2d g = p.GeneratedLine(r1.PointAt(t));
    const P2d contact = c.GetPole(g);
    EXPECT_LT(g.Distance(contact), 1e-9 * (1 + contact.Distance(Origin2d))) << "t=" << t;
    EXPECT_TRUE(c.ContainsPoint(contact, 1e-9 * (1 + contact.Distance(Origin2d)))) << "t=" << t;
  }
}

TEST(Projectivity2d, BadInputNamesTheRule) {
  ProjScale2d s;
  try {
    s.Def(P2d(0, 0), P2d(0, 0), P2d(1, 0));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ProjScale2d::Def: two of the reference points coincide"), std::string::npos) << e.what();
  }
  EXPECT_THROW(s.Def(P2d(0, 0), P2d(1, 0), P2d(1, 1)), Error);
  // Perspective pencils generate a line, not a conic.
  ProjScale2d a, b;
  a.DefPencil(P2d(0, 5), P2d(-1, 0), P2d(1, 0), P2d(2, 0));
  b.DefPencil(P2d(3, 5), P2d(-1, 0), P2d(1, 0), P2d(2, 0));
  Projectivity2d p;
  p.Def(a, b);
  EXPECT_THROW(p.SteinerConic(Black), Error);
}

}  // namespace
}  // namespace og
