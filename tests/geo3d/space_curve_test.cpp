// The differential geometry of space curves: moving frame, osculating circle and sphere, the
// frame's developables, spherical indicatrices, evolutes and Bertrand mates.
#include <gtest/gtest.h>

#include <random>

#include "og/core/error.h"
#include "og/curves/bezier_curve.h"
#include "og/geo3d/associated_curve3d.h"
#include "og/geo3d/polar_developable.h"
#include "og/geo3d/poly3d.h"

namespace og {
namespace {

// A helix written as a user writes it (numerical derivatives) and with exact derivatives.
class Helix : public ParamCurve3d {
 public:
  Helix(Real r_, Real c_) : r(r_), c(c_) {}
  P3d CurvePoint(Real t) override { return P3d(r * std::cos(t), r * std::sin(t), c * t); }
  Real r, c;
};

class ExactHelix : public Helix {
 public:
  using Helix::Helix;
  V3d FirstDerivative(Real t) override { return V3d(-r * std::sin(t), r * std::cos(t), c); }
  V3d SecondDerivative(Real t) override { return V3d(-r * std::cos(t), -r * std::sin(t), 0); }
  V3d ThirdDerivative(Real t) override { return V3d(r * std::sin(t), -r * std::cos(t), 0); }
};

// A curve on the sphere of radius R about the origin, wavy in latitude: its osculating spheres
// are all that sphere.
class SphericalCurve : public ParamCurve3d {
 public:
  P3d CurvePoint(Real t) override {
    const Real lat = 0.6 * std::sin(3 * t);
    return P3d(R * std::cos(lat) * std::cos(t), R * std::cos(lat) * std::sin(t), R * std::sin(lat));
  }
  Real R = 4;
};

// The twisted cubic, no helix and no Bertrand curve.
class TwistedCubic : public ParamCurve3d {
 public:
  P3d CurvePoint(Real t) override { return P3d(t, t * t, t * t * t); }
};

TEST(SpaceCurve, HelixCurvatureAndTorsionAreConstantAndTheClosedForm) {
  for (const auto& [r, c] : {std::pair{3.0, 0.5}, std::pair{1.0, 2.0}, std::pair{2.5, -1.0}}) {
    Helix numeric(r, c);
    ExactHelix exact(r, c);
    numeric.Def(Black, 100, 0, 4 * PI);
    exact.Def(Black, 100, 0, 4 * PI);
    const Real kappa = r / (r * r + c * c), tau = c / (r * r + c * c);
    for (Real t = 0.1; t < 12; t += 0.37) {
      EXPECT_NEAR(exact.Curvature(t), kappa, 1e-14) << "r=" << r << " c=" << c << " t=" << t;
      EXPECT_NEAR(exact.Torsion(t), tau, 1e-14) << "r=" << r << " c=" << c << " t=" << t;
      EXPECT_NEAR(numeric.Curvature(t), kappa, 1e-9) << "r=" << r << " c=" << c << " t=" << t;
      EXPECT_NEAR(numeric.Torsion(t), tau, 1e-6) << "r=" << r << " c=" << c << " t=" << t;
      // Constant curvature: the radius of curvature does not change, the osculating sphere is
      // the osculating circle's great sphere.
      EXPECT_NEAR(exact.RadiusOfCurvatureChange(t), 0, 1e-13);
      EXPECT_NEAR(exact.OsculatingSphereRadius(t), 1 / kappa, 1e-12);
      // The Darboux vector of a helix is its axis direction, of length sqrt(κ² + τ²).
      const V3d d = exact.DarbouxVector(t);
      EXPECT_NEAR(d.x, 0, 1e-14);
      EXPECT_NEAR(d.y, 0, 1e-14);
      EXPECT_NEAR(std::fabs(d.z), std::hypot(kappa, tau), 1e-14);
    }
  }
}

TEST(SpaceCurve, FrenetFrameIsOrthonormalAndRightHanded) {
  TwistedCubic cubic;
  cubic.Def(Black, 100, -1.5, 1.5);
  for (Real t = -1.4; t < 1.5; t += 0.23) {
    V3d T, N, B;
    cubic.FrenetFrame(t, T, N, B);
    EXPECT_NEAR(T * N, 0, 1e-12);
    EXPECT_NEAR(T * B, 0, 1e-12);
    EXPECT_NEAR(((T ^ N) - B).Length(), 0, 1e-12);
    // N points to the centre of curvature, which the osculating circle has for centre.
    const Circ3d circle = cubic.OsculatingCircle(Black, t);
    EXPECT_NEAR(circle.GetRadius(), 1 / cubic.Curvature(t), 1e-9);
    EXPECT_NEAR((circle.GetCenter() - cubic.CurvePoint(t)) * N, 1 / cubic.Curvature(t), 1e-9);
  }
}

TEST(SpaceCurve, OsculatingSphereRadiusIsSqrtOfRhoSquaredPlusRhoPrimeOverTauSquared) {
  SphericalCurve s;
  s.Def(Black, 200, 0, 2 * PI);
  for (Real t = 0.05; t < 6.2; t += 0.31) {
    // ρ' by differentiating the radius of curvature along the arc, independently of the formula.
    const Real h = 1e-4;
    const Real drho = (s.RadiusOfCurvature(t + h) - s.RadiusOfCurvature(t - h)) / (2 * h) / s.FirstDerivative(t).Length();
    const Real rho = s.RadiusOfCurvature(t), tau = s.Torsion(t);
    const Real expected = std::sqrt(rho * rho + Sqr(drho / tau));
    EXPECT_NEAR(s.OsculatingSphereRadius(t), expected, 1e-5 * expected) << "t=" << t;
    // For a curve on a sphere the osculating sphere is that sphere.
    EXPECT_NEAR(s.OsculatingSphereRadius(t), s.R, 1e-5) << "t=" << t;
    EXPECT_LT(s.OsculatingSphereCenter(t).Distance(Origin), 1e-5) << "t=" << t;
  }
}

TEST(SpaceCurve, OsculatingSphereIsTheLimitOfSpheresThroughFourPoints) {
  TwistedCubic cubic;
  cubic.Def(Black, 100, -1.5, 1.5);
  for (Real t : {-1.0, -0.3, 0.4, 1.2}) {
    // The sphere through four neighbouring points: |X − M|² equal for all four is linear in M.
    const Real h = 2e-3;
    P3d p[4];
    for (int i = 0; i < 4; ++i) p[i] = cubic.CurvePoint(t + (i - 1.5) * h);
    V3d rows[3];
    Real rhs[3];
    for (int i = 0; i < 3; ++i) {
      rows[i] = 2 * (p[i + 1] - p[0]);
      rhs[i] = p[i + 1].ToVector().SquaredLength() - p[0].ToVector().SquaredLength();
    }
    const Real det = rows[0] * (rows[1] ^ rows[2]);
    const V3d m = (rhs[0] * (rows[1] ^ rows[2]) + rhs[1] * (rows[2] ^ rows[0]) + rhs[2] * (rows[0] ^ rows[1])) / det;
    const P3d center = cubic.OsculatingSphereCenter(t);
    EXPECT_LT(center.Distance(P3d(m)), 1e-3 * (1 + center.Distance(Origin))) << "t=" << t;
    EXPECT_NEAR(cubic.OsculatingSphereRadius(t), center.Distance(cubic.CurvePoint(t)), 1e-9);
  }
}

TEST(SpaceCurve, SplinesHaveTheMovingFrameToo) {
  BezierCurve3d b;
  const P3d pts[4] = {{0, 0, 0}, {2, 0, 1}, {3, 2, -1}, {1, 4, 2}};
  b.Def(Black, 100, 4, pts);
  for (Real t = 0.1; t < 1; t += 0.2) {
    const V3d d1 = b.Derivative(t, 1), d2 = b.Derivative(t, 2), d3 = b.Derivative(t, 3);
    const Real tau = (d1 ^ d2) * d3 / (d1 ^ d2).SquaredLength();
    EXPECT_NEAR(b.Torsion(t), tau, 1e-9 * (1 + std::fabs(tau))) << "t=" << t;
    EXPECT_GT(b.OsculatingSphereRadius(t), 0);
  }
}

TEST(SpaceCurve, SphericalIndicatricesRunAtTheSpeedOfCurvatureAndTorsion) {
  TwistedCubic cubic;
  cubic.Def(Black, 100, -1.5, 1.5);
  AssociatedCurve3d tangents, binormals;
  tangents.DefSphericalIndicatrix(Red, cubic, TANGENT_VECTOR);
  binormals.DefSphericalIndicatrix(Blue, cubic, BINORMAL_VECTOR, P3d(1, 2, 3), 2);
  for (Real t = -1.3; t < 1.4; t += 0.3) {
    const Real speed = cubic.FirstDerivative(t).Length();
    EXPECT_NEAR(tangents.CurvePoint(t).Distance(Origin), 1, 1e-12);
    EXPECT_NEAR(binormals.CurvePoint(t).Distance(P3d(1, 2, 3)), 2, 1e-12);
    EXPECT_NEAR(tangents.FirstDerivative(t).Length(), cubic.Curvature(t) * speed, 1e-6) << "t=" << t;
    EXPECT_NEAR(binormals.FirstDerivative(t).Length(), 2 * std::fabs(cubic.Torsion(t)) * speed, 1e-5) << "t=" << t;
  }
  // The tangent indicatrix of a helix is a circle of latitude.
  ExactHelix helix(3, 1);
  helix.Def(Black, 100, 0, 2 * PI);
  AssociatedCurve3d ht;
  ht.DefSphericalIndicatrix(Red, helix, TANGENT_VECTOR);
  for (Real t = 0; t < 6; t += 0.5) EXPECT_NEAR(ht.CurvePoint(t).z, 1 / std::sqrt(10.0), 1e-14);
}

TEST(SpaceCurve, EvolutesMeetTheCurveAtRightAnglesAndLieOnThePolarDevelopable) {
  // (Not a spherical curve: there one evolute shrinks to the sphere's centre.)
  TwistedCubic s;
  s.Def(Black, 200, -1, 1);
  for (Real c : {0.0, 30.0, -50.0}) {
    AssociatedCurve3d e;
    e.DefEvolute(Green, s, c);
    for (Real t = -0.9; t < 0.95; t += 0.2) {
      const P3d E = e.CurvePoint(t), P = s.CurvePoint(t);
      if (!std::isfinite(E.x)) continue;
      const V3d toCurve = (P - E).Normalized();
      const V3d tangent = e.FirstDerivative(t).Normalized();
      // The evolute's tangent passes through the curve point, normal to the curve.
      EXPECT_LT((toCurve ^ tangent).Length(), 1e-5) << "c=" << c << " t=" << t;
      EXPECT_NEAR(toCurve * s.FirstDerivative(t).Normalized(), 0, 1e-9) << "c=" << c << " t=" << t;
      // On the polar axis.
      EXPECT_LT(s.PolarAxis(t).Distance(E), 1e-8 * (1 + E.Distance(Origin))) << "c=" << c << " t=" << t;
    }
  }
}

TEST(SpaceCurve, BertrandMatesShareThePrincipalNormals) {
  ExactHelix helix(3, 1.5);
  helix.Def(Black, 100, 0, 4 * PI);
  for (Real a : {-2.0, 1.0, 5.0}) {
    AssociatedCurve3d mate;
    mate.DefBertrandMate(Blue, helix, a);
    for (Real t = 0.2; t < 12; t += 0.9) {
      EXPECT_LT((mate.PrincipalNormal(t) ^ helix.PrincipalNormal(t)).Length(), 1e-6) << "a=" << a << " t=" << t;
      EXPECT_NEAR(mate.CurvePoint(t).Distance(helix.CurvePoint(t)), std::fabs(a), 1e-12);
    }
  }
  // The twisted cubic has no Bertrand mate: P + a N has other principal normals.
  TwistedCubic cubic;
  cubic.Def(Black, 100, -1.5, 1.5);
  AssociatedCurve3d mate;
  mate.DefBertrandMate(Blue, cubic, 0.3);
  Real largest = 0;
  for (Real t = -1.2; t < 1.3; t += 0.2) largest = std::max(largest, (mate.PrincipalNormal(t) ^ cubic.PrincipalNormal(t)).Length());
  EXPECT_GT(largest, 0.05);
}

TEST(SpaceCurve, FrameDevelopablesAreTangentToTheFramePlanes) {
  TwistedCubic cubic;
  cubic.Def(Black, 100, -1.2, 1.2);
  PolarDevelopable polar;
  polar.Def(Yellow, cubic, 20, 10, -3, 3);
  RectifyingDevelopable rect;
  rect.Def(Yellow, cubic, 20, 10, -1, 1);
  for (Real t = -1.1; t < 1.2; t += 0.3)
    for (Real v : {-0.5, 0.3}) {
      // The numerical normal of the surface agrees with the one it states.
      const Real h = 1e-5;
      const V3d su = (polar.SurfacePoint(t + h, v) - polar.SurfacePoint(t - h, v)) / (2 * h);
      const V3d sv = (polar.SurfacePoint(t, v + h) - polar.SurfacePoint(t, v - h)) / (2 * h);
      EXPECT_LT(((su ^ sv).Normalized() ^ polar.NormalVector(t, v)).Length(), 1e-4) << "t=" << t << " v=" << v;
      const V3d ru = (rect.SurfacePoint(t + h, v) - rect.SurfacePoint(t - h, v)) / (2 * h);
      const V3d rv = (rect.SurfacePoint(t, v + h) - rect.SurfacePoint(t, v - h)) / (2 * h);
      EXPECT_LT(((ru ^ rv).Normalized() ^ rect.NormalVector(t, v)).Length(), 1e-4) << "t=" << t << " v=" << v;
    }
  // The edge of regression of the polar developable is the locus of the osculating spheres' centres.
  for (Real t = -1.0; t < 1.1; t += 0.4) {
    const P3d m = cubic.OsculatingSphereCenter(t);
    EXPECT_LT(cubic.PolarAxis(t).Distance(m), 1e-8 * (1 + m.Distance(Origin)));
  }
}

TEST(SpaceCurve, BadInputNamesTheRule) {
  class Line : public ParamCurve3d {
   public:
    P3d CurvePoint(Real t) override { return P3d(t, 2 * t, 3); }
  } line;
  line.Def(Black, 10, 0, 1);
  try {
    line.OsculatingSphereRadius(0.5);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ParamCurve3d::"), std::string::npos) << e.what();
  }
  class Plane2d : public ParamCurve3d {
   public:
    P3d CurvePoint(Real t) override { return P3d(std::cos(t), std::sin(t), 0); }
  } circle;
  circle.Def(Black, 10, 0, 6);
  EXPECT_THROW(circle.OsculatingSphereCenter(1), Error);  // torsion zero: the sphere is a plane
  AssociatedCurve3d a;
  EXPECT_THROW(a.DefSphericalIndicatrix(Red, circle, TANGENT_VECTOR, Origin, -1), Error);
  EXPECT_THROW(a.CurvePoint(0), Error);
}

}  // namespace
}  // namespace og
