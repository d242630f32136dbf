// RuledSurface: Gaussian curvature along a generator from the distribution parameter, the
// striction curve of a hyperboloid (its waist circle), torsal generators, developables, the
// normal surface, and the Möbius strip's one-sidedness.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "og/core/error.h"
#include "og/surfaces/classic_ruled.h"
#include "og/surfaces/ruled_surface.h"

namespace og {
namespace {

// The hyperboloid of revolution x² + y² − z²/c² = a² as the path surface of a line: the circle
// of radius a as directrix, generators turned by 45° against it.
class Hyperboloid : public RuledSurface {
 public:
  Real a = 2, c = 3;
  P3d DirectrixPoint(Real u) override { return P3d(a * std::cos(u), a * std::sin(u), 5); }  // shifted up
  V3d DirectionVector(Real u) override { return V3d(-a * std::sin(u), a * std::cos(u), c); }
};

// A general ruled surface: a wobbling directrix, a turning direction.
class Wobbly : public RuledSurface {
 public:
  P3d DirectrixPoint(Real u) override { return P3d(3 * std::cos(u), 2 * std::sin(u), 0.5 * std::sin(3 * u)); }
  V3d DirectionVector(Real u) override { return V3d(std::sin(2 * u), 1.0, 0.7 * std::cos(u) + 0.2); }
};

class Vanishing : public RuledSurface {
 public:
  P3d DirectrixPoint(Real u) override { return P3d(u, 0, 0); }
  V3d DirectionVector(Real u) override { return V3d(0, u - 0.5, 0); }
};

class Helix : public ParamCurve3d {
 public:
  P3d CurvePoint(Real u) override { return P3d(3 * std::cos(u), 3 * std::sin(u), 0.8 * u); }
};

TEST(RuledSurface, GaussianCurvatureAlongAGeneratorFollowsTheDistributionParameter) {
  Wobbly s;
  s.Def(Yellow, 60, 10, 0, 2 * PI, -2, 2);
  std::mt19937_64 random(3);
  std::uniform_real_distribution<Real> any_u(0, 2 * PI), any_v(-2, 2);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Real u = any_u(random), v = any_v(random);
    const Real p = s.DistributionParameter(u);
    const P3d central = s.CentralPoint(u);
    const Real distance = s.Point(u, v).Distance(central);
    const Real expected = -p * p / ((p * p + distance * distance) * (p * p + distance * distance));
    ASSERT_NEAR(s.GaussianCurvature(u, v), expected, 1e-8 * (1 + std::fabs(expected))) << "u = " << u << ", v = " << v;
    // the central point is where the generator is closest to its neighbour
    ++checked;
  }
  EXPECT_EQ(checked, 200);
}

TEST(RuledSurface, StrictionCurveOfAHyperboloidOfRevolutionIsItsWaist) {
  Hyperboloid h;
  h.Def(Yellow, 60, 10, 0, 2 * PI, -1, 1);
  for (int i = 0; i < 24; ++i) {
    const Real u = 2 * PI * i / 24;
    const P3d c = h.CentralPoint(u);
    EXPECT_NEAR(c.z, 5, 1e-10) << u;
    EXPECT_NEAR(std::hypot(c.x, c.y), 2, 1e-10) << u;
    // the distribution parameter of a hyperboloid of revolution is constant: p = a c / sqrt( … ) up to sign
    EXPECT_NEAR(std::fabs(h.DistributionParameter(u)), std::fabs(h.DistributionParameter(0)), 1e-10);
  }
  StrictionCurve waist;
  waist.Def(Red, h);
  EXPECT_NEAR(waist.ArcLength(0, 2 * PI), 2 * PI * 2, 1e-8);
  EXPECT_TRUE(h.TorsalGenerators().empty());
  EXPECT_FALSE(h.IsDevelopable());
}

TEST(RuledSurface, TangentDevelopableOfAHelix) {
  Helix helix;
  helix.Def(Black, 200, 0, 4 * PI);
  TangentDevelopable t;
  t.Def(Yellow, helix, 0.2, 4);
  EXPECT_TRUE(t.IsDevelopable());
  std::mt19937_64 random(9);
  std::uniform_real_distribution<Real> any_u(0.5, 4 * PI - 0.5), any_v(0.3, 3.9);
  for (int trial = 0; trial < 100; ++trial) {
    const Real u = any_u(random), v = any_v(random);
    ASSERT_NEAR(t.GaussianCurvature(u, v), 0, 1e-8) << u << " " << v;
    // the striction curve of a tangent surface is its edge of regression: the curve itself
    ASSERT_LT(t.CentralPoint(u).Distance(helix.CurvePoint(u)), 1e-8) << u;
  }
  // every generator is torsal: the determinant vanishes everywhere, no sign changes to report
  EXPECT_NEAR(t.DistributionParameter(1.0), 0, 1e-9);
}

TEST(RuledSurface, PlueckerConoidHasTwoTorsalGeneratorsPerHalfTurn) {
  PlueckerConoid c;
  c.Def(Yellow, 2, 4);
  // p = c n cos( n u ) for the conoid through the z-axis: zero at u = π/4 and 3π/4 for n = 2
  const auto torsal = c.TorsalGenerators();
  ASSERT_EQ(torsal.size(), 2u);
  EXPECT_NEAR(torsal[0], PI / 4, 1e-10);
  EXPECT_NEAR(torsal[1], 3 * PI / 4, 1e-10);
  EXPECT_NEAR(std::fabs(c.DistributionParameter(0)), 4, 1e-9);
}

TEST(RuledSurface, MoebiusStripNormalComesBackReversed) {
  MoebiusStrip m;
  m.Def(Yellow, 4, 2);
  // transported continuously along the centre line, the normal at u = 2π is minus the one at 0
  V3d n = m.Normal(0, 0);
  const V3d start = n;
  for (int k = 1; k <= 400; ++k) {
    V3d next = m.Normal(2 * PI * k / 400, 0);
    if (next * n < 0) next = -1.0 * next;  // continuity, not the parametrisation's sign
    n = next;
  }
  EXPECT_NEAR((n + start).Length(), 0, 1e-9);
  // and the same point: the strip closes with the generator reversed
  EXPECT_LT(m.Point(0, 0.7).Distance(m.Point(2 * PI, -0.7)), 1e-12);
}

TEST(RuledSurface, NormalSurfaceAlongTheStrictionCurve) {
  Hyperboloid h;
  h.Def(Yellow, 60, 10, 0, 2 * PI, -1, 1);
  NormalSurface normals;
  normals.Def(Green, h, [&](Real t) { return P2d(t, h.CentralParameter(t)); }, 60, 4, 0, 2 * PI, -1, 1);
  for (const Real t : {0.3, 1.7, 4.0}) {
    const StrL3d g = normals.Generator(t);
    const Real v = h.CentralParameter(t);
    EXPECT_LT(g.GetPoint().Distance(h.Point(t, v)), 1e-12);
    EXPECT_NEAR(std::fabs(g.GetDir() * h.Normal(t, v)), 1, 1e-12);
  }
}

TEST(RuledSurface, BadInput) {
  Vanishing v;
  try {
    v.Def(Yellow, 11, 5, 0, 1, -1, 1);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("Vanishing::Def: the direction vector vanishes", 0), 0u) << e.what();
  }
  Hyperboloid h;
  EXPECT_THROW(h.Def(Yellow, 10, 10, 1, 0, -1, 1), Error);  // reversed range
  class Cylinder : public RuledSurface {
   public:
    P3d DirectrixPoint(Real u) override { return P3d(std::cos(u), std::sin(u), 0); }
    V3d DirectionVector(Real) override { return V3d(0, 0, 1); }
  } cylinder;
  cylinder.Def(Yellow, 30, 5, 0, 2 * PI, 0, 1);
  EXPECT_TRUE(cylinder.IsDevelopable());
  EXPECT_THROW(cylinder.CentralPoint(1), Error);  // parallel generators have no central point
}

}  // namespace
}  // namespace og
