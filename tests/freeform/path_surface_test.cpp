// Sweeps: the rotation-minimizing frame (no turn about the tangent, the analytic frame of a
// helix), closed sweeps that close, tubes at distance r, the Frenet sweep of a helix as a
// helical motion, extrusion and revolution, twist and scale, exact derivatives and the grid.
#include <gtest/gtest.h>

#include "og/core/error.h"
#include "og/freeform/path_surface.h"
#include "og/freeform/tube_surface.h"
#include "surface_test_helpers.h"

namespace og {
namespace {

// (a cos t, a sin t, b t) with exact derivatives.
class Helix : public ParamCurve3d {
 public:
  Helix(Real a, Real b, Real t1, Real t2) : a_(a), b_(b) { Def(Black, 100, t1, t2); }
  P3d CurvePoint(Real t) override { return P3d(a_ * std::cos(t), a_ * std::sin(t), b_ * t); }
  V3d FirstDerivative(Real t) override { return V3d(-a_ * std::sin(t), a_ * std::cos(t), b_); }
  V3d SecondDerivative(Real t) override { return V3d(-a_ * std::cos(t), -a_ * std::sin(t), 0); }
  V3d ThirdDerivative(Real t) override { return V3d(a_ * std::sin(t), -a_ * std::cos(t), 0); }
  Real a_, b_;
};

// The trefoil knot (sin t + 2 sin 2t, cos t − 2 cos 2t, −sin 3t), t in [0, 2π].
class Trefoil : public ParamCurve3d {
 public:
  Trefoil() { Def(Black, 300, 0, 2 * PI); }
  P3d CurvePoint(Real t) override {
    return P3d(std::sin(t) + 2 * std::sin(2 * t), std::cos(t) - 2 * std::cos(2 * t), -std::sin(3 * t));
  }
  V3d FirstDerivative(Real t) override {
    return V3d(std::cos(t) + 4 * std::cos(2 * t), -std::sin(t) + 4 * std::sin(2 * t), -3 * std::cos(3 * t));
  }
  V3d SecondDerivative(Real t) override {
    return V3d(-std::sin(t) - 8 * std::sin(2 * t), -std::cos(t) + 8 * std::cos(2 * t), 9 * std::sin(3 * t));
  }
  V3d ThirdDerivative(Real t) override {
    return V3d(-std::cos(t) - 16 * std::cos(2 * t), std::sin(t) - 16 * std::sin(2 * t), 27 * std::cos(3 * t));
  }
};

// The ellipse (a cos v, b sin v, 0), v in [0, 2π].
class Ellipse : public ParamCurve3d {
 public:
  Ellipse(Real a, Real b) : a_(a), b_(b) { Def(Black, 100, 0, 2 * PI); }
  P3d CurvePoint(Real v) override { return P3d(a_ * std::cos(v), b_ * std::sin(v), 0); }
  V3d FirstDerivative(Real v) override { return V3d(-a_ * std::sin(v), b_ * std::cos(v), 0); }
  V3d SecondDerivative(Real v) override { return V3d(-a_ * std::cos(v), -b_ * std::sin(v), 0); }
  Real a_, b_;
};

// Another curve's points placed by an affine map o + x ex + y ey + z ez.
class Placed : public ParamCurve3d {
 public:
  Placed(ParamCurve3d& c, P3d o, V3d ex, V3d ey, V3d ez) : c_(c), o_(o), ex_(ex), ey_(ey), ez_(ez) {
    Def(Black, 100, c.u1, c.u2);
  }
  P3d CurvePoint(Real v) override {
    const P3d p = c_.CurvePoint(v);
    return o_ + p.x * ex_ + p.y * ey_ + p.z * ez_;
  }
  V3d FirstDerivative(Real v) override {
    const V3d d = c_.FirstDerivative(v);
    return d.x * ex_ + d.y * ey_ + d.z * ez_;
  }
  ParamCurve3d& c_;
  P3d o_;
  V3d ex_, ey_, ez_;
};

Real AngleAbout(const V3d& axis, const V3d& from, const V3d& to) { return std::atan2((axis ^ from) * to, from * to); }

TEST(PathSurface, TheRotationMinimizingFrameDoesNotTurnAboutTheTangent) {
  // On a closed path (the knot) the frame turns about the tangent only by the holonomy's uniform
  // spread, a constant rate; on an open one (the helix) not at all.
  Helix helix(2, 0.5, 0, 4 * PI);
  Trefoil knot;
  Ellipse profile(0.6, 0.3);
  for (ParamCurve3d* path : {static_cast<ParamCurve3d*>(&helix), static_cast<ParamCurve3d*>(&knot)}) {
    PathSurface rmf, frenet;
    rmf.Def(Yellow, 50, 20, *path, profile);
    frenet.Def(Yellow, 50, 20, *path, profile, FRENET_FRAME);
    const Real spread = -rmf.Holonomy() / (path->u2 - path->u1);
    EXPECT_EQ(spread == 0, path == &helix);
    Real worst = 0, frenet_least = 1e300;
    for (int k = 1; k < 200; ++k) {
      const Real u = path->u1 + (path->u2 - path->u1) * (k + 0.37) / 200;
      // The turn about the tangent per unit of arc length, from differences of the frame itself.
      auto rate = [&](PathSurface& s, Real expected) {
        const MovingFrame f = s.FrameAt(u);
        const V3d de1 = RiddersLimit<V3d>(
            [&](Real h) { return (s.FrameAt(u + h).e1 - s.FrameAt(u - h).e1) / (2 * h); }, 1e-3);
        return std::fabs(de1 * f.e2 - expected) / path->FirstDerivative(u).Length();
      };
      worst = std::max(worst, rate(rmf, spread));
      frenet_least = std::min(frenet_least, rate(frenet, 0));
      // And the angular velocity it states has no other tangential component.
      const V3d omega = rmf.AngularVelocity(u);
      EXPECT_LE(std::fabs(omega * rmf.FrameAt(u).e3 - spread), 1e-12 * omega.Length());
    }
    EXPECT_LE(worst, 1e-6);
    if (path == &helix) {
      EXPECT_GT(frenet_least, 0.1);  // the Frenet frame does turn: τ = b / (a² + b²)
    }
  }
}

TEST(PathSurface, TheRotationMinimizingFrameOfAHelixMatchesTheAnalyticFrame) {
  // With r0 the principal normal, the frame is cos ψ N + sin ψ B with ψ = −τ s = −b t / √(a² + b²).
  const Real a = 2, b = 0.5;
  Helix helix(a, b, 0, 4 * PI);
  Ellipse profile(0.6, 0.3);
  PathSurface s;
  s.Def(Yellow, 50, 20, helix, profile, ROTATION_MINIMIZING_FRAME, 0, 1, 256);
  Real worst = 0;
  for (int k = 0; k <= 1000; ++k) {
    const Real t = 4 * PI * k / 1000;
    const V3d tangent = helix.FirstDerivative(t).Normalized();
    const V3d normal(-std::cos(t), -std::sin(t), 0), binormal = tangent ^ normal;
    const Real psi = -b * t / std::sqrt(a * a + b * b);
    const V3d expected = std::cos(psi) * normal + std::sin(psi) * binormal;
    const MovingFrame f = s.FrameAt(t);
    EXPECT_LE((f.e3 - tangent).Length(), 1e-14);
    worst = std::max(worst, std::fabs(AngleAbout(tangent, expected, f.e1)));
  }
  EXPECT_LE(worst, 1e-6);
}

TEST(PathSurface, AClosedSweepClosesWithItsHolonomySpreadOut) {
  Trefoil knot;
  Ellipse profile(0.5, 0.2);  // not round: a turned frame would show
  PathSurface s;
  s.Def(Yellow, 200, 30, knot, profile);
  EXPECT_TRUE(s.IsPathClosed());
  EXPECT_TRUE(s.IsClosedInU());
  EXPECT_GT(std::fabs(s.Holonomy()), 1e-2);  // the trefoil's frame comes back turned
  Real worst = 0;
  for (int k = 0; k <= 50; ++k) {
    const Real v = 2 * PI * k / 50;
    worst = std::max(worst, s.SurfacePoint(s.u1, v).Distance(s.SurfacePoint(s.u2, v)));
  }
  EXPECT_LE(worst, 1e-9);
  V3d a, b, c, d;
  s.FirstDerivatives(s.u1, 1.0, a, b);
  s.FirstDerivatives(s.u2, 1.0, c, d);
  EXPECT_LE((b - d).Length(), 1e-9);
  // The grid's seam is exact.
  std::vector<Real> us, vs;
  for (int i = 0; i < 100; ++i) us.push_back(s.u1 + (s.u2 - s.u1) * i / 99);
  for (int j = 0; j < 30; ++j) vs.push_back(2 * PI * j / 29);
  std::vector<P3d> p(us.size() * vs.size());
  std::vector<V3d> n(p.size());
  s.GridPoints(us, vs, p.data(), n.data());
  for (std::size_t j = 0; j < vs.size(); ++j) EXPECT_EQ(p[j], p[99 * vs.size() + j]);
  for (std::size_t i = 0; i < us.size(); ++i) EXPECT_EQ(p[i * vs.size()], p[i * vs.size() + 29]);
}

TEST(TubeSurface, TubePointsLieAtDistanceRFromTheCurveInItsNormalPlanes) {
  Trefoil knot;
  TubeSurface tube;
  const Real r = 0.35;
  tube.Def(Yellow, 300, 24, knot, r);
  EXPECT_FALSE(tube.Folds());
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<Real> unit(0, 1);
  for (int k = 0; k < 500; ++k) {
    const Real u = 2 * PI * unit(rng), v = 2 * PI * unit(rng);
    const V3d d = tube.SurfacePoint(u, v) - knot.CurvePoint(u);
    EXPECT_NEAR(d.Length(), r, 1e-12);
    EXPECT_NEAR(d * knot.FirstDerivative(u).Normalized(), 0, 1e-12);
    // The normal points away from the centre line.
    EXPECT_NEAR(tube.NormalVector(u, v) * d.Normalized(), 1, 1e-9);
  }
}

TEST(TubeSurface, ARadiusBeyondTheRadiusOfCurvatureWarnsThatThePipeFolds) {
  Helix helix(1, 0.2, 0, 2 * PI);  // radius of curvature (a² + b²) / a = 1.04
  TubeSurface tube;
  testing::internal::CaptureStderr();
  tube.Def(Yellow, 50, 20, helix, 1.5);
  const std::string warning = testing::internal::GetCapturedStderr();
  EXPECT_TRUE(tube.Folds());
  EXPECT_NEAR(tube.MinimalRadiusOfCurvature(), 1.04, 1e-9);
  EXPECT_NE(warning.find("TubeSurface::Def"), std::string::npos) << warning;
  EXPECT_NE(warning.find("folds"), std::string::npos) << warning;
  EXPECT_EQ(std::count(warning.begin(), warning.end(), '\n'), 1) << warning;
}

TEST(PathSurface, TheFrenetSweepOfAHelixIsAHelicalMotion) {
  const Real a = 2, b = 0.7, c = std::sqrt(a * a + b * b);
  Helix helix(a, b, 0, 3 * PI);
  Ellipse profile(0.8, 0.3);
  PathSurface frenet, helical;
  frenet.Def(Yellow, 50, 20, helix, profile, FRENET_FRAME);
  // The frame at t = 0: N = (−1, 0, 0), B = T × N, T = (0, a, b) / c.
  const V3d t0(0, a / c, b / c), n0(-1, 0, 0), b0 = t0 ^ n0;
  Placed placed(profile, helix.CurvePoint(0), n0, b0, t0);
  helical.DefHelical(Yellow, 50, 20, placed, Zaxis, b, Deg(3 * PI));
  for (Real t : {0.0, 1.0, 4.0, 3 * PI})
    for (Real v : {0.0, 1.5, 4.0}) {
      EXPECT_LE(frenet.SurfacePoint(t, v).Distance(helical.SurfacePoint(t, v)), 1e-12) << t << " " << v;
      V3d a1, b1, a2, b2;
      frenet.FirstDerivatives(t, v, a1, b1);
      helical.FirstDerivatives(t, v, a2, b2);
      EXPECT_LE((a1 - a2).Length(), 1e-9) << t << " " << v;
      EXPECT_LE((b1 - b2).Length(), 1e-12) << t << " " << v;
    }
}

TEST(PathSurface, ExtrusionAndRevolutionMoveThePlaneProfileRigidly) {
  Ellipse e(1.5, 0.5);
  Placed profile(e, P3d(3, 0, 0), Xdir, Zdir, Ydir);  // the ellipse in the xz-plane about (3, 0, 0)
  PathSurface extrusion, revolution;
  const V3d d(0.5, 4, 1);
  extrusion.DefExtrusion(Yellow, 10, 30, profile, d);
  revolution.DefRevolution(Yellow, 40, 30, profile, Zaxis, 270);
  EXPECT_FALSE(revolution.IsClosedInU());
  EXPECT_TRUE(revolution.IsClosedInV());
  for (Real u : {0.0, 0.4, 1.0})
    for (Real v : {0.0, 2.0, 5.0}) {
      EXPECT_LE(extrusion.SurfacePoint(u, v).Distance(profile.CurvePoint(v) + u * d), 1e-13);
      P3d turned = profile.CurvePoint(v);
      turned.Rotate(Zaxis, Deg(u * Arc(270)));
      EXPECT_LE(revolution.SurfacePoint(u * Arc(270), v).Distance(turned), 1e-12);
    }
  PathSurface full;
  full.DefRevolution(Yellow, 40, 30, profile, Zaxis);
  EXPECT_TRUE(full.IsClosedInU());
}

TEST(PathSurface, TwistAndScaleTurnAndGrowTheProfileUniformly) {
  Helix helix(3, 1, 0, 2 * PI);
  Ellipse profile(0.6, 0.3);
  PathSurface plain, twisted;
  plain.Def(Yellow, 50, 20, helix, profile);
  twisted.Def(Yellow, 50, 20, helix, profile, ROTATION_MINIMIZING_FRAME, 90, 2);
  for (Real f : {0.0, 0.5, 1.0}) {
    const Real u = 2 * PI * f;
    const MovingFrame a = plain.FrameAt(u), b = twisted.FrameAt(u);
    EXPECT_NEAR(AngleAbout(a.e3, a.e1, b.e1), Arc(90) * f, 1e-12);
    EXPECT_NEAR(b.scale, 1 + f, 1e-15);
    EXPECT_NEAR(twisted.SurfacePoint(u, 0).Distance(helix.CurvePoint(u)), 0.6 * (1 + f), 1e-12);
  }
  EXPECT_FALSE(twisted.IsClosedInU());
}

TEST(PathSurface, ExactDerivativesAndTheGridAgreeWithSinglePoints) {
  Helix helix(2, 0.5, 0, 2 * PI);
  Trefoil knot;
  Ellipse e(0.7, 0.3);
  Placed world(e, P3d(3, 0, 0), Xdir, Zdir, Ydir);
  L3d square;
  square.Def(Black, {{-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0.5, 0.5, 0}, {-0.5, 0.5, 0}, {-0.5, -0.5, 0}});
  std::vector<PathSurface> s(7);
  s[0].Def(Yellow, 10, 10, helix, e);
  s[1].Def(Yellow, 10, 10, helix, e, FRENET_FRAME, 45, 1.5);
  s[2].Def(Yellow, 10, 10, knot, e, ROTATION_MINIMIZING_FRAME, 30, 0.5);
  s[3].Def(Yellow, 10, 13, knot, square);
  s[4].DefExtrusion(Yellow, 10, 10, world, V3d(1, 2, 3));
  s[5].DefRevolution(Yellow, 10, 10, world, StrL3d(P3d(1, 1, 0), V3d(0, 0.2, 1)), 200);
  s[6].DefHelical(Yellow, 10, 10, world, Zaxis, 0.4, 500);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<Real> unit(0.05, 0.95);
  for (std::size_t k = 0; k < s.size(); ++k) {
    PathSurface& p = s[k];
    for (int trial = 0; trial < 10; ++trial) {
      const Real u = p.u1 + (p.u2 - p.u1) * unit(rng), v = p.v1 + (p.v2 - p.v1) * unit(rng);
      if (k == 3 && std::fabs(v - std::round(v)) < 1e-3) continue;  // the square's corners
      V3d su, sv, nu, nv, suu, suv, svv, muu, muv, mvv;
      p.FirstDerivatives(u, v, su, sv);
      test::NumericalFirst(p, u, v, nu, nv, 1e-3);
      EXPECT_LE((su - nu).Length(), 1e-8 * (1 + su.Length())) << "surface " << k << " u " << u;
      EXPECT_LE((sv - nv).Length(), 1e-8 * (1 + sv.Length())) << "surface " << k;
      p.SecondDerivatives(u, v, suu, suv, svv);
      test::NumericalSecond(p, u, v, muu, muv, mvv, 1e-3);
      EXPECT_LE((suu - muu).Length(), 1e-6 * (1 + suu.Length())) << "surface " << k;
      EXPECT_LE((suv - muv).Length(), 1e-6 * (1 + suv.Length())) << "surface " << k;
      EXPECT_LE((svv - mvv).Length(), 1e-6 * (1 + svv.Length())) << "surface " << k;
    }
    std::vector<Real> us, vs;
    for (int i = 0; i < 9; ++i) us.push_back(p.u1 + (p.u2 - p.u1) * unit(rng));
    for (int j = 0; j < 11; ++j) vs.push_back(p.v1 + (p.v2 - p.v1) * unit(rng));
    std::vector<P3d> points(us.size() * vs.size());
    std::vector<V3d> normals(points.size());
    p.GridPoints(us, vs, points.data(), normals.data());
    for (std::size_t i = 0; i < us.size(); ++i)
      for (std::size_t j = 0; j < vs.size(); ++j) {
        EXPECT_LE(points[i * vs.size() + j].Distance(p.SurfacePoint(us[i], vs[j])), 1e-13) << "surface " << k;
        EXPECT_LE((normals[i * vs.size() + j] - p.NormalVector(us[i], vs[j])).Length(), 1e-12) << "surface " << k;
      }
  }
}

TEST(PathSurface, ARevolutionWhoseProfileMeetsTheAxisHasNormalsAlongTheAxisThere) {
  // A half circle from pole to pole: a sphere of radius 2.
  class HalfCircle : public ParamCurve3d {
   public:
    HalfCircle() { Def(Black, 50, -PI / 2, PI / 2); }
    P3d CurvePoint(Real t) override { return P3d(2 * std::cos(t), 0, 2 * std::sin(t)); }
    V3d FirstDerivative(Real t) override { return V3d(-2 * std::sin(t), 0, 2 * std::cos(t)); }
    V3d SecondDerivative(Real t) override { return V3d(-2 * std::cos(t), 0, -2 * std::sin(t)); }
  } meridian;
  PathSurface sphere;
  sphere.DefRevolution(Yellow, 30, 15, meridian, Zaxis);
  std::vector<Real> us, vs;
  for (int i = 0; i < 30; ++i) us.push_back(2 * PI * i / 29);
  for (int j = 0; j < 15; ++j) vs.push_back(-PI / 2 + PI * j / 14);
  std::vector<P3d> p(us.size() * vs.size());
  std::vector<V3d> n(p.size());
  sphere.GridPoints(us, vs, p.data(), n.data());
  // u turns about +z and v runs upward: S_u × S_v points outward, at the poles too.
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_NEAR(n[k] * p[k].ToVector().Normalized(), 1, 1e-9) << k;
}

}  // namespace
}  // namespace og
