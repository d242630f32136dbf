// The classic surfaces: the oloid's area, volume and flatness, the isometric helicoid and
// catenoid, confocal quadrics meeting at right angles, the monkey saddle's curvature, the
// helical surface's symmetry, Dupin's cyclide's circles of curvature, the Klein bottle.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "og/core/error.h"
#include "og/surfaces/function_graph.h"
#include "og/surfaces/helical_surface.h"
#include "og/surfaces/helicoid_catenoid.h"
#include "og/surfaces/oloid.h"
#include "og/surfaces/quadric.h"
#include "og/surfaces/showpieces.h"

namespace og {
namespace {

TEST(Oloid, AreaOfTheSphereAndItsVolume) {
  const Real r = 1.5;
  Oloid o;
  o.Def(Yellow, r);
  EXPECT_TRUE(o.IsClosed());
  EXPECT_NEAR(o.Area() / (r * r), 4 * PI, 1e-9);
  EXPECT_NEAR(o.Volume() / (r * r * r), 3.0524184684, 1e-9);
}

TEST(Oloid, DevelopableInsideWithGeneratorsJoiningTheCircles) {
  Oloid o;
  o.Def(Yellow, 2);
  std::mt19937_64 random(21);
  std::uniform_real_distribution<Real> any_u(0, 2 * PI), any_v(0.05, 0.95);
  for (int trial = 0; trial < 200; ++trial) {
    const Real u = any_u(random), v = any_v(random);
    ASSERT_NEAR(o.GaussianCurvature(u, v), 0, 1e-7) << "u = " << u << ", v = " << v;
    P3d p, q;
    o.GeneratorEnds(u, p, q);
    EXPECT_NEAR(p.Distance(o.Center1()), 2, 1e-12);
    EXPECT_NEAR(p.z, 0, 1e-15);
    EXPECT_NEAR(q.Distance(o.Center2()), 2, 1e-12);
    EXPECT_NEAR(q.y, 0, 1e-15);
    Real t, s;
    o.CircleParameters(u, t, s);
    EXPECT_NEAR((1 - std::cos(t)) * (1 + std::cos(s)), 1, 1e-12);
    // one tangent plane along the whole generator
    EXPECT_NEAR(std::fabs(o.Normal(u, 0.1) * o.Normal(u, 0.9)), 1, 1e-9);
  }
}

TEST(HelicoidCatenoid, IsometricAndMinimalThroughoutTheBending) {
  HelicoidCatenoid s;
  s.Def(Yellow, 1.5, 1.2, 0);
  std::mt19937_64 random(4);
  std::uniform_real_distribution<Real> any_u(-3, 3), any_v(-1.1, 1.1);
  for (int trial = 0; trial < 100; ++trial) {
    const Real u = any_u(random), v = any_v(random);
    s.SetAngle(0);
    const FundamentalForms helicoid = s.Forms(u, v);
    EXPECT_NEAR(s.MeanCurvature(u, v), 0, 1e-8);
    for (const Real theta : {30.0, 60.0, 90.0}) {
      s.SetAngle(theta);
      const FundamentalForms f = s.Forms(u, v);
      ASSERT_NEAR(f.E, helicoid.E, 1e-10) << theta;
      ASSERT_NEAR(f.F, helicoid.F, 1e-10) << theta;
      ASSERT_NEAR(f.G, helicoid.G, 1e-10) << theta;
      EXPECT_NEAR(f.E, 1.5 * 1.5 * std::cosh(v) * std::cosh(v), 1e-10);
      EXPECT_NEAR(s.MeanCurvature(u, v), 0, 1e-8) << theta;
    }
  }
  s.SetAngle(90);  // the catenoid: a surface of revolution about z
  const P3d p = s.SurfacePoint(0.7, 0.4);
  EXPECT_NEAR(std::hypot(p.x, p.y), 1.5 * std::cosh(0.4), 1e-12);
}

TEST(ConfocalQuadrics, ThreeThroughAPointMeetAtRightAngles) {
  ConfocalQuadrics family;
  family.Def(5, 4, 2);
  std::mt19937_64 random(8);
  std::uniform_real_distribution<Real> coordinate(0.3, 2.5);
  for (int trial = 0; trial < 50; ++trial) {
    const P3d p(coordinate(random), -coordinate(random), coordinate(random));
    const auto l = family.Through(p);
    ASSERT_LT(l[0], family.C2());
    ASSERT_GT(l[1], family.C2());
    ASSERT_LT(l[1], family.B2());
    ASSERT_GT(l[2], family.B2());
    Ellipsoid e = family.EllipsoidMember(Yellow, l[0]);
    HyperboloidOfOneSheet h1 = family.OneSheetMember(Green, l[1], 2);
    HyperboloidOfTwoSheets h2 = family.TwoSheetsMember(Blue, l[2], 2, p.x > 0 ? 1 : -1);
    const P2d pe = e.ParametersOf(p), p1 = h1.ParametersOf(p), p2 = h2.ParametersOf(p);
    ASSERT_LT(e.Point(pe.x, pe.y).Distance(p), 1e-10) << trial;
    ASSERT_LT(h1.Point(p1.x, p1.y).Distance(p), 1e-10) << trial;
    ASSERT_LT(h2.Point(p2.x, p2.y).Distance(p), 1e-10) << trial;
    const V3d ne = e.Normal(pe.x, pe.y), n1 = h1.Normal(p1.x, p1.y), n2 = h2.Normal(p2.x, p2.y);
    EXPECT_NEAR(ne * n1, 0, 1e-9) << trial;
    EXPECT_NEAR(ne * n2, 0, 1e-9) << trial;
    EXPECT_NEAR(n1 * n2, 0, 1e-9) << trial;
  }
  EXPECT_THROW(family.Through(P3d(1, 0, 1)), Error);
  EXPECT_THROW(family.EllipsoidMember(Yellow, 5), Error);
  EXPECT_THROW(family.Def(2, 4, 5), Error);
}

TEST(Quadrics, PointsSatisfyTheirEquations) {
  Ellipsoid e;
  e.Def(Yellow, 3, 2, 1);
  HyperboloidOfOneSheet h1;
  h1.Def(Yellow, 2, 3, 1.5, 1.5);
  HyperboloidOfTwoSheets h2;
  h2.Def(Yellow, 1, 2, 3, 1.5, -1);
  EllipticParaboloid ep;
  ep.Def(Yellow, 2, 3, 2);
  HyperbolicParaboloid hp;
  hp.Def(Yellow, 2, 3, 1);
  QuadricCone cone;
  cone.Def(Yellow, 2, 1, 3, 2);
  EllipticCylinder cyl;
  cyl.Def(Yellow, 2, 1, -1, 1);
  for (const Real u : {0.1, 0.5, 0.9})
    for (const Real v : {0.3, 2.0, 5.0}) {
      P3d p = e.Point(u, v);
      EXPECT_NEAR(p.x * p.x / 9 + p.y * p.y / 4 + p.z * p.z, 1, 1e-14);
      p = h1.Point(u, v);
      EXPECT_NEAR(p.x * p.x / 4 + p.y * p.y / 9 - p.z * p.z / 2.25, 1, 1e-13);
      p = h2.Point(u, v);
      EXPECT_NEAR(p.x * p.x - p.y * p.y / 4 - p.z * p.z / 9, 1, 1e-13);
      EXPECT_LT(p.x, 0);
      p = ep.Point(u, v);
      EXPECT_NEAR(p.x * p.x / 4 + p.y * p.y / 9, p.z, 1e-14);
      p = hp.Point(u, v - 2.5);
      EXPECT_NEAR(p.x * p.x / 4 - p.y * p.y / 9, p.z, 1e-13);
      p = cone.Point(v, u);
      EXPECT_NEAR(p.x * p.x / 4 + p.y * p.y, p.z * p.z / 9, 1e-14);
      EXPECT_NEAR(cone.GaussianCurvature(v, u + 0.2), 0, 1e-8);
      p = cyl.Point(v, u);
      EXPECT_NEAR(p.x * p.x / 4 + p.y * p.y, 1, 1e-14);
    }
  EXPECT_THROW(e.Def(Yellow, 0, 1, 1), Error);
  EXPECT_THROW(h2.Def(Yellow, 1, 1, 1, 1, 0), Error);
}

TEST(FunctionGraph, MonkeySaddleCurvature) {
  FunctionGraph monkey;
  monkey.Def(Yellow, [](Real x, Real y) { return x * x * x - 3 * x * y * y; }, 40, 40, -1, 1, -1, 1);
  for (const Real x : {-0.7, 0.1, 0.5})
    for (const Real y : {-0.4, 0.3, 0.8}) {
      const Real fx = 3 * x * x - 3 * y * y, fy = -6 * x * y;
      const Real w = 1 + fx * fx + fy * fy;
      EXPECT_NEAR(monkey.GaussianCurvature(x, y), -36 * (x * x + y * y) / (w * w), 1e-8) << x << " " << y;
    }
  // the flat point of the monkey saddle
  EXPECT_NEAR(monkey.GaussianCurvature(0, 0), 0, 1e-9);
  FunctionGraph empty;
  EXPECT_THROW(empty.Def(Yellow, std::function<Real(Real, Real)>(), 10, 10, 0, 1, 0, 1), Error);
}

TEST(HelicalSurface, InvariantUnderItsHelicalMotion) {
  HelicalSurface screw;
  screw.Def(Yellow, [](Real u) { return P3d(2 + 0.5 * std::cos(u), 0, 0.5 * std::sin(u)); }, 3, 30, 60, 0, 2 * PI, 0,
            4 * PI);
  for (const Real u : {0.2, 1.0, 3.0})
    for (const Real v : {0.5, 2.0}) {
      const P3d a = screw.Point(u, v), b = screw.Point(u, v + PI / 3);
      EXPECT_NEAR(b.z - a.z, 3.0 / 6, 1e-12);
      EXPECT_NEAR(std::hypot(a.x, a.y), std::hypot(b.x, b.y), 1e-12);
      EXPECT_NEAR(std::atan2(b.y, b.x) - std::atan2(a.y, a.x), PI / 3, 1e-12);
    }
}

TEST(DupinCyclide, ItsParameterLinesAreLinesOfCurvature) {
  DupinCyclide d;
  d.Def(Yellow, 6, 2, 4);
  for (const Real u : {0.3, 1.5, 4.0})
    for (const Real v : {0.2, 2.5, 5.5}) {
      const FundamentalForms f = d.Forms(u, v);
      // F and M vanish exactly; against E ~ 30 and L ~ 5 the differences leave ~1e-9
      EXPECT_NEAR(f.F, 0, 1e-9 * f.E);
      EXPECT_NEAR(f.M, 0, 1e-8 * std::fabs(f.L));
    }
  EXPECT_THROW(d.Def(Yellow, 2, 3, 1), Error);
}

TEST(KleinBottle, OneSidedSoNotClosed) {
  KleinBottle k;
  k.Def(Yellow, 2);
  EXPECT_TRUE(k.IsClosedInV());
  EXPECT_FALSE(k.IsClosed());
  EXPECT_THROW(k.Volume(), Error);
}

}  // namespace
}  // namespace og
