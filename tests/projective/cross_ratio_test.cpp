#include "og/projective/cross_ratio.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "og/core/error.h"
#include "random_projective.h"

namespace og {
namespace {

std::string Show(const P2d& p) {
  std::ostringstream out;
  out << "(" << p.x << ", " << p.y << ")";
  return out.str();
}

TEST(CrossRatio, DefinitionOnALine) {
  // (A, B; C, D) = (AC · BD) / (BC · AD) with A = 0, B = 1, C = 2, D = 4: (2 · 3) / (1 · 4).
  EXPECT_DOUBLE_EQ(CrossRatio(0, 1, 2, 4), 1.5);
  EXPECT_DOUBLE_EQ(CrossRatio(P2d(0, 0), P2d(1, 1), P2d(2, 2), P2d(4, 4)), 1.5);
  EXPECT_DOUBLE_EQ(CrossRatio(P3d(1, 0, 0), P3d(1, 1, 0), P3d(1, 2, 0), P3d(1, 4, 0)), 1.5);
  EXPECT_TRUE(std::isinf(CrossRatio(0, 1, 1, 3)));  // B = C
  EXPECT_DOUBLE_EQ(CrossRatio(0, 1, 3, 1), 0);      // B = D
}

TEST(CrossRatio, OfLinesEqualsThatOfTheirPointsOnATransversal) {
  const P2d V(1, 2);
  const StrL2d t(P2d(-5, -3), V2d(3, 1));
  const P2d A = t.InBetweenPoint(-1), B = t.InBetweenPoint(0.5), C = t.InBetweenPoint(2), D = t.InBetweenPoint(6);
  const Real points = CrossRatio(A, B, C, D);
  EXPECT_NEAR(CrossRatio(StrL2d(V, A), StrL2d(V, B), StrL2d(V, C), StrL2d(V, D)), points, 1e-12);
  // Parallel lines: the pencil of a point at infinity.
  const StrL2d a(P2d(0, 0), V2d(1, 1)), b = a.GetParallel(1), c = a.GetParallel(3), d = a.GetParallel(-2);
  EXPECT_NEAR(CrossRatio(a, b, c, d), CrossRatio(0, 1, 3, -2), 1e-12);
}

TEST(CrossRatio, StaysUnderRandomCollineations) {
  std::mt19937 rng(20240501);
  for (int trial = 0; trial < 2000; ++trial) {
    const Collineation2d h = test::RandomCollineation(rng);
    const P2d P = test::RandomPoint(rng, 5);
    const V2d dir = (test::RandomPoint(rng, 1) - Origin2d).Normalized();
    // Four parameters at least 0.5 apart, so the cross ratio is well conditioned.
    std::uniform_real_distribution<Real> t(-4, 4);
    Real s[4];
    for (int i = 0; i < 4; ++i) {
      bool apart = false;
      while (!apart) {
        s[i] = t(rng);
        apart = true;
        for (int j = 0; j < i; ++j) apart = apart && std::fabs(s[i] - s[j]) >= 0.5;
      }
    }
    const P2d A = P + s[0] * dir, B = P + s[1] * dir, C = P + s[2] * dir, D = P + s[3] * dir;
    const Real before = CrossRatio(A, B, C, D);
    const Real after = CrossRatio(h.Map(A), h.Map(B), h.Map(C), h.Map(D));
    // The cross ratio's sensitivity grows with its size: compare relative to 1 + |value|.
    ASSERT_NEAR(after, before, 1e-12 * (1 + std::fabs(before)))
        << "trial " << trial << ": A=" << Show(A) << " B=" << Show(B) << " C=" << Show(C) << " D=" << Show(D);
    // Lines of a pencil map to lines of a pencil with the same cross ratio.
    const P2d V = test::RandomPoint(rng, 5);
    const StrL2d a(V, A), b(V, B), c(V, C), d(V, D);
    ASSERT_NEAR(CrossRatio(h.Map(a), h.Map(b), h.Map(c), h.Map(d)), CrossRatio(a, b, c, d),
                1e-12 * (1 + std::fabs(before)))
        << "trial " << trial << ": V=" << Show(V);
  }
}

TEST(HarmonicConjugate, GivesMinusOneAndIsSymmetric) {
  const P2d A(0, 0), B(4, 2), C(1, 0.5);
  const P2d D = HarmonicConjugate(A, B, C);
  EXPECT_NEAR(CrossRatio(A, B, C, D), -1, 1e-12);
  EXPECT_TRUE(HarmonicConjugate(A, B, D).IsNear(C, 1e-12));
  const P3d D3 = HarmonicConjugate(P3d(0, 0, 0), P3d(0, 0, 6), P3d(0, 0, 1));
  EXPECT_NEAR(D3.z, -1.5, 1e-12);  // (0, 6; 1, d) = −1 → d = −1.5
  const StrL2d a(Origin2d, V2d(1, 0)), b(Origin2d, V2d(0, 1)), c(Origin2d, V2d(1, 2));
  const StrL2d d = HarmonicConjugate(a, b, c);
  EXPECT_NEAR(CrossRatio(a, b, c, d), -1, 1e-12);
  EXPECT_NEAR(std::fabs(Cross(d.GetDir(), V2d(1, -2).Normalized())), 0, 1e-12);  // the mirror of c in a
}

TEST(CrossRatio, BadInputNamesTheRule) {
  try {
    CrossRatio(P2d(0, 0), P2d(1, 0), P2d(2, 0), P2d(3, 1));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "CrossRatio: the four points are not collinear");
  }
  EXPECT_THROW(CrossRatio(1, 1, 1, 2), Error);  // three coincide
  EXPECT_THROW(HarmonicConjugate(P2d(0, 0), P2d(2, 0), P2d(1, 0)), Error);  // the midpoint
  EXPECT_THROW(HarmonicConjugate(P2d(0, 0), P2d(0, 0), P2d(1, 0)), Error);
  EXPECT_THROW(CrossRatio(StrL2d(P2d(0, 0), V2d(1, 0)), StrL2d(P2d(0, 0), V2d(0, 1)), StrL2d(P2d(0, 0), V2d(1, 1)),
                          StrL2d(P2d(0, 1), V2d(1, 3))),
               Error);
}

}  // namespace
}  // namespace og
