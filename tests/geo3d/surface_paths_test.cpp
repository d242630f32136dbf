// Curves on surfaces: geodesics (great circles, Clairaut's relation, straight lines on a plane
// ending at the border), lines of curvature, asymptotic lines, parameter curves.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "og/core/error.h"
#include "og/geo3d/surf_of_revol.h"
#include "og/geo3d/surface_curve.h"

namespace og {
namespace {

// A surface of revolution about z with the meridian ρ( z ) = 2 + 0.6 sin z; u the angle.
class Vase : public ParamSurface {
 public:
  static Real Rho(Real z) { return 2 + 0.6 * std::sin(z); }
  P3d SurfacePoint(Real u, Real v) override { return P3d(Rho(v) * std::cos(u), Rho(v) * std::sin(u), v); }
};

class Patch : public ParamSurface {
 public:
  P3d SurfacePoint(Real u, Real v) override { return P3d(u, v, 0); }
};

class Saddle : public ParamSurface {  // z = xy: its asymptotic lines are its rulings
 public:
  P3d SurfacePoint(Real u, Real v) override { return P3d(u, v, u * v); }
};

class Ellipsoid : public ParamSurface {
 public:
  P3d SurfacePoint(Real u, Real v) override {
    return P3d(3 * std::cos(u) * std::cos(v), 2 * std::cos(u) * std::sin(v), std::sin(u));
  }
};

// Clairaut's constant ρ cos ψ, ψ the angle between the geodesic and the parallel circle.
Real Clairaut(const P3d& p, const V3d& t) {
  const Real rho = std::hypot(p.x, p.y);
  const V3d parallel = V3d(-p.y, p.x, 0) / rho;
  return rho * (t * parallel);
}

TEST(Geodesic, OnASphereItIsAGreatCircle) {
  Sphere sphere;
  sphere.Def(Yellow, P3d(1, 2, 3), 2, 20);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<Real> lat(-0.6, 0.6), any(-PI, PI);
  for (int trial = 0; trial < 10; ++trial) {
    const P2d start(lat(random), PI + any(random) * 0.9);
    const Real angle = any(random);
    // directions that stay away from the poles (the border of the latitude range)
    const V2d dir(0.5 * std::sin(angle), std::cos(angle));
    const SurfacePath path = sphere.Geodesic(start, dir, 9);
    ASSERT_GT(path.Size(), 100) << trial;
    const P3d c(1, 2, 3), a = path.points.front();
    const V3d normal = ((a - c) ^ path.tangents.front()).Normalized();
    for (const P3d& p : path.points) ASSERT_NEAR(normal * (p - c), 0, 1e-8) << "trial " << trial;
    if (path.end == PathEnd::Length) {
      EXPECT_NEAR(path.Length(), 9, 1e-12);
    }
  }
}

TEST(Geodesic, ClairautOnSurfacesOfRevolution) {
  Vase vase;
  vase.Def(Yellow, 40, 40, 0, 2 * PI, -3, 3);
  Torus torus;
  torus.Def(Yellow, Origin, 3, 1, 40, 20);
  struct Case {
    ParamSurface* s;
    P2d start;
    V2d dir;
  };
  for (const Case& c : {Case{&vase, P2d(1, 0.5), V2d(0.4, 0.3)}, Case{&vase, P2d(4, 1.5), V2d(-0.5, 0.2)},
                        Case{&torus, P2d(0.5, 0.3), V2d(0.2, 1)}, Case{&torus, P2d(2, 2.5), V2d(1, 0.4)}}) {
    // (the vase's geodesics stay between the parallels where ρ equals Clairaut's constant)
    const SurfacePath path = c.s->Geodesic(c.start, c.dir, 40);
    ASSERT_GT(path.Size(), 200);
    EXPECT_EQ(path.end, PathEnd::Length);
    const Real constant = Clairaut(path.points.front(), path.tangents.front());
    Real worst = 0;
    for (int k = 0; k < path.Size(); ++k)
      worst = std::max(worst, std::fabs(Clairaut(path.points[k], path.tangents[k]) - constant));
    EXPECT_LT(worst, 1e-8) << c.s->Name() << " " << ToString(path.end);
  }
  // the torus is closed in both directions: the geodesic runs across the seams to its full length
  const SurfacePath around = torus.Geodesic(P2d(0.5, 0.3), V2d(0.2, 1), 40);
  EXPECT_EQ(around.end, PathEnd::Length);
  EXPECT_NEAR(around.Length(), 40, 1e-12);
}

TEST(Geodesic, OnAPlaneItIsStraightAndEndsAtTheBorder) {
  Patch patch;
  patch.Def(Yellow, 10, 10, 0, 1, 0, 1);
  const SurfacePath path = patch.Geodesic(P2d(0.5, 0.25), V2d(3, 4), 5);
  EXPECT_EQ(path.end, PathEnd::Border);
  // the border x = 1 comes first (after 0.5 · 5/3), before y = 1 (after 0.75 · 5/4)
  EXPECT_NEAR(path.points.back().x, 1, 1e-9);
  EXPECT_NEAR(path.Length(), 0.5 * 5 / 3, 1e-9);
  for (const P3d& p : path.points) EXPECT_NEAR(4 * (p.x - 0.5) - 3 * (p.y - 0.25), 0, 1e-12);
  // backwards for a negative length
  const SurfacePath back = patch.Geodesic(P2d(0.5, 0.25), V2d(3, 4), -5);
  EXPECT_NEAR(back.points.back().y, 0, 1e-9);
}

TEST(Geodesic, BadInput) {
  Patch patch;
  patch.Def(Yellow, 10, 10, 0, 1, 0, 1);
  try {
    patch.Geodesic(P2d(0.5, 0.5), V2d(0, 0), 1);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "Patch::Geodesic: the start direction (du, dv) must not be zero");
  }
  EXPECT_THROW(patch.Geodesic(P2d(1.5, 0.5), V2d(1, 0), 1), Error);
  EXPECT_THROW(patch.CurvatureLine(P2d(0.5, 0.5), 3, 1), Error);
}

TEST(CurvatureLine, FollowsAPrincipalDirection) {
  Ellipsoid e;
  e.Def(Yellow, 30, 60, -PI_2, PI_2, 0, 2 * PI);
  for (const int family : {1, 2}) {
    const SurfacePath line = e.CurvatureLine(P2d(0.4, 0.7), family, 3);
    ASSERT_GT(line.Size(), 50) << family;
    for (int k = 0; k < line.Size(); k += 7) {
      const P2d q = line.parameters[k];
      const PrincipalCurvature pc = e.Principal(q.x, q.y);
      const V3d other = family == 1 ? pc.d2 : pc.d1;
      EXPECT_NEAR(line.tangents[k] * other, 0, 1e-6) << family << " at " << k;
    }
  }
  // on a surface of revolution the lines of curvature are meridians and parallels
  Vase vase;
  vase.Def(Yellow, 40, 40, 0, 2 * PI, -3, 3);
  for (const int family : {1, 2}) {
    const SurfacePath line = vase.CurvatureLine(P2d(1, 0.3), family, 2);
    const P2d a = line.parameters.front(), b = line.parameters.back();
    EXPECT_TRUE(std::fabs(a.x - b.x) < 1e-7 || std::fabs(a.y - b.y) < 1e-7) << family;
  }
}

TEST(AsymptoticLine, OnTheSaddleTheyAreTheRulingsAndOnASphereThereAreNone) {
  Saddle saddle;
  saddle.Def(Yellow, 20, 20, -1, 1, -1, 1);
  for (const int family : {1, 2}) {
    const SurfacePath line = saddle.AsymptoticLine(P2d(0.3, 0.2), family, 1);
    ASSERT_GT(line.Size(), 20);
    const P2d end = line.parameters.back();
    const bool u_fixed = std::fabs(end.x - 0.3) < 1e-8, v_fixed = std::fabs(end.y - 0.2) < 1e-8;
    EXPECT_TRUE(u_fixed != v_fixed) << family << ": " << end.x << " " << end.y;
    for (const P2d& q : line.parameters) EXPECT_NEAR(u_fixed ? q.x - 0.3 : q.y - 0.2, 0, 1e-8);
  }
  Sphere sphere;
  sphere.Def(Yellow, Origin, 1, 20);
  const SurfacePath none = sphere.AsymptoticLine(P2d(0.2, 1), 1, 1);
  EXPECT_EQ(none.end, PathEnd::Elliptic);
  EXPECT_EQ(none.Size(), 1);
}

TEST(SurfaceCurve, ParallelOfASphereHasTheKnownCurvatures) {
  Sphere sphere;
  sphere.Def(Yellow, Origin, 2, 20);
  const Real latitude = 0.5;
  SurfaceCurve parallel;
  parallel.Def(Red, sphere, [&](Real t) { return P2d(latitude, t); }, 100, 0, 2 * PI);
  for (const Real t : {0.3, 2.0, 5.0}) {
    EXPECT_NEAR(parallel.CurvePoint(t).Distance(Origin), 2, 1e-14);
    EXPECT_NEAR(std::fabs(parallel.NormalCurvature(t)), 0.5, 1e-8);
    EXPECT_NEAR(std::fabs(parallel.GeodesicCurvature(t)), std::tan(latitude) / 2, 1e-8);
  }
  EXPECT_NEAR(parallel.ArcLength(0, 2 * PI), 2 * PI * 2 * std::cos(latitude), 1e-9);
}

}  // namespace
}  // namespace og
