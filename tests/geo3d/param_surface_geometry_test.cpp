// ParamSurface's differential geometry: extrapolated derivatives against exact ones, curvatures of
// spheres, tori, cylinders and cones, area, volume, Gauss–Bonnet, sections with planes and lines.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <initializer_list>
#include <string>
#include <utility>
#include <random>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/surf_of_revol.h"

namespace og {
namespace {

// Surfaces as a user writes them: only SurfacePoint.
class UserSphere : public ParamSurface {
 public:
  Real r = 2;
  P3d c{1, -2, 0.5};
  P3d SurfacePoint(Real u, Real v) override {
    return c + r * V3d(std::cos(u) * std::cos(v), std::cos(u) * std::sin(v), std::sin(u));
  }
};

class UserTorus : public ParamSurface {
 public:
  Real R = 3, r = 1;
  P3d SurfacePoint(Real u, Real v) override {
    const Real d = R + r * std::cos(v);
    return P3d(d * std::cos(u), d * std::sin(u), r * std::sin(v));
  }
};

class Cylinder : public ParamSurface {
 public:
  P3d SurfacePoint(Real u, Real v) override { return P3d(1.5 * std::cos(u), 1.5 * std::sin(u), v); }
};

class Cone : public ParamSurface {
 public:
  P3d SurfacePoint(Real u, Real v) override { return P3d(v * std::cos(u), v * std::sin(u), 2 * v); }
};

class Ellipsoid : public ParamSurface {
 public:
  Real a = 3, b = 2, c = 1;
  P3d SurfacePoint(Real u, Real v) override {
    return P3d(a * std::cos(u) * std::cos(v), b * std::cos(u) * std::sin(v), c * std::sin(u));
  }
};

class Hemisphere : public ParamSurface {
 public:
  P3d SurfacePoint(Real u, Real v) override { return P3d(std::cos(u) * std::cos(v), std::cos(u) * std::sin(v), std::sin(u)); }
};

class Broken : public ParamSurface {
 public:
  P3d SurfacePoint(Real u, Real v) override { return P3d(u, v, std::sqrt(u - 0.5)); }  // NaN for u < 0.5
};

struct Sample {
  Real u, v;
};

std::vector<Sample> Samples(Real u1, Real u2, Real v1, Real v2, int n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<Real> a(u1, u2), b(v1, v2);
  std::vector<Sample> s;
  for (int i = 0; i < n; ++i) s.push_back({a(random), b(random)});
  return s;
}

TEST(SurfaceDerivatives, ExtrapolatedDifferencesMatchTheExactOnesToNearMachinePrecision) {
  UserTorus user;
  user.Def(Yellow, 40, 20, 0, 2 * PI, 0, 2 * PI);
  Torus exact;
  exact.Def(Yellow, Origin, 3, 1, 40, 20);
  Real worst1 = 0, worst2 = 0;
  for (const Sample& s : Samples(0, 2 * PI, 0, 2 * PI, 300, 7)) {
    const SurfaceDerivatives a = user.Derivatives(s.u, s.v), b = exact.Derivatives(s.u, s.v);
    worst1 = std::max({worst1, (a.su - b.su).Length(), (a.sv - b.sv).Length()});
    worst2 = std::max({worst2, (a.suu - b.suu).Length(), (a.suv - b.suv).Length(), (a.svv - b.svv).Length()});
    ASSERT_LT(worst1, 1e-11) << "u = " << s.u << ", v = " << s.v;
    ASSERT_LT(worst2, 1e-9) << "u = " << s.u << ", v = " << s.v;
  }
  // far better than one difference with a fixed eps (about 1e-7 and 1e-4)
  EXPECT_LT(worst1, 1e-11);
  EXPECT_LT(worst2, 1e-9);
}

TEST(SurfaceCurvature, SphereHasConstantGaussianAndMeanCurvature) {
  UserSphere user;
  user.Def(Yellow, 20, 40, -PI_2, PI_2, 0, 2 * PI);
  Sphere exact;
  exact.Def(Yellow, P3d(1, -2, 0.5), 2, 20);
  for (const Sample& s : Samples(-1.4, 1.4, 0, 2 * PI, 300, 11)) {
    EXPECT_NEAR(user.GaussianCurvature(s.u, s.v), 0.25, 1e-9) << s.u << " " << s.v;
    EXPECT_NEAR(std::fabs(user.MeanCurvature(s.u, s.v)), 0.5, 1e-9) << s.u << " " << s.v;
    EXPECT_NEAR(exact.GaussianCurvature(s.u, s.v), 0.25, 1e-13) << s.u << " " << s.v;
    EXPECT_NEAR(std::fabs(exact.MeanCurvature(s.u, s.v)), 0.5, 1e-13) << s.u << " " << s.v;
    const PrincipalCurvature k = user.Principal(s.u, s.v);
    EXPECT_NEAR(std::fabs(k.k1), 0.5, 1e-9);
    EXPECT_NEAR(std::fabs(k.k2), 0.5, 1e-9);
  }
}

TEST(SurfaceCurvature, TorusGaussianCurvatureAndPrincipalDirections) {
  UserTorus torus;
  torus.Def(Yellow, 40, 20, 0, 2 * PI, 0, 2 * PI);
  torus.Rotate(StrL3d(P3d(1, 2, 3), V3d(1, -1, 2)), 37);  // curvature does not care where it is
  torus.Translate(4, -1, 2);
  const Real R = 3, r = 1;
  for (const Sample& s : Samples(0, 2 * PI, 0, 2 * PI, 300, 13)) {
    const Real expected = std::cos(s.v) / (r * (R + r * std::cos(s.v)));
    ASSERT_NEAR(torus.GaussianCurvature(s.u, s.v), expected, 1e-9) << "u = " << s.u << ", v = " << s.v;
    const PrincipalCurvature k = torus.Principal(s.u, s.v);
    // with the outward normal su × sv both curvatures are negative where the torus is convex
    const Real meridian = -1 / r, parallel = -std::cos(s.v) / (R + r * std::cos(s.v));
    EXPECT_NEAR(k.k1, std::max(meridian, parallel), 1e-9);
    EXPECT_NEAR(k.k2, std::min(meridian, parallel), 1e-9);
    const SurfaceDerivatives d = torus.Derivatives(s.u, s.v, false);
    const V3d along_meridian = (meridian > parallel ? k.d1 : k.d2);
    EXPECT_NEAR(std::fabs(along_meridian * d.sv.Normalized()), 1, 1e-8);
    EXPECT_NEAR(k.d1 * k.d2, 0, 1e-12);
    EXPECT_NEAR(((k.d1 ^ k.d2) - torus.Normal(s.u, s.v)).Length(), 0, 1e-9);
    // the parameter directions map to the space directions
    EXPECT_NEAR((k.p1.x * d.su + k.p1.y * d.sv - k.d1).Length(), 0, 1e-12);
  }
}

TEST(SurfaceCurvature, CylindersAndConesAreDevelopable) {
  Cylinder cylinder;
  cylinder.Def(Yellow, 30, 10, 0, 2 * PI, -2, 2);
  Cone cone;
  cone.Def(Yellow, 30, 10, 0, 2 * PI, 0.2, 2);
  for (const Sample& s : Samples(0, 2 * PI, 0.3, 1.9, 200, 17)) {
    EXPECT_NEAR(cylinder.GaussianCurvature(s.u, s.v), 0, 1e-9);
    EXPECT_NEAR(std::fabs(cylinder.MeanCurvature(s.u, s.v)), 1 / 3.0, 1e-9);
    EXPECT_NEAR(cone.GaussianCurvature(s.u, s.v), 0, 1e-8);
  }
}

TEST(SurfaceMeasure, AreaAndVolumeOfSphereAndTorus) {
  UserSphere user;
  user.Def(Yellow, 20, 40, -PI_2, PI_2, 0, 2 * PI);
  EXPECT_NEAR(user.Area(), 16 * PI, 1e-9);
  EXPECT_NEAR(user.Volume(), 32 * PI / 3, 1e-9);
  Torus torus;
  torus.Def(Yellow, P3d(1, 1, 1), 3, 1, 40, 20);
  EXPECT_NEAR(torus.Area(), 4 * PI * PI * 3, 1e-9);
  EXPECT_NEAR(torus.Volume(), 2 * PI * PI * 3, 1e-9);
  torus.Rotate(Xaxis, 40);
  torus.Translate(5, 0, 0);
  EXPECT_NEAR(torus.Volume(), 2 * PI * PI * 3, 1e-9);
  EXPECT_TRUE(torus.IsClosedInU());
  EXPECT_TRUE(torus.IsClosedInV());
}

TEST(SurfaceMeasure, GaussBonnet) {
  Sphere sphere;
  sphere.Def(Yellow, Origin, 2, 20);
  auto K = [&](ParamSurface& s) { return [&s](Real u, Real v) { return s.GaussianCurvature(u, v); }; };
  EXPECT_NEAR(sphere.IntegrateOverArea(K(sphere)), 4 * PI, 1e-6);
  UserTorus torus;
  torus.Def(Yellow, 40, 20, 0, 2 * PI, 0, 2 * PI);
  EXPECT_NEAR(torus.IntegrateOverArea(K(torus), 1e-10, 1e-9), 0, 1e-6);
  Ellipsoid ellipsoid;
  ellipsoid.Def(Yellow, 20, 40, -PI_2, PI_2, 0, 2 * PI);
  EXPECT_NEAR(ellipsoid.IntegrateOverArea(K(ellipsoid)), 4 * PI, 1e-6);
}

TEST(SurfaceMeasure, OpenSurfacesBoundNoVolume) {
  Hemisphere half;
  half.Def(Yellow, 10, 40, 0, PI_2, 0, 2 * PI);
  EXPECT_FALSE(half.IsClosed());
  Cylinder tube;  // open at both ends: its vector area vanishes, yet it is not closed
  tube.Def(Yellow, 30, 10, 0, 2 * PI, -2, 2);
  EXPECT_FALSE(tube.IsClosed());
  try {
    tube.Volume();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find("Cylinder::Volume: the surface is not closed"), 0u) << e.what();
  }
  Ellipsoid closed;
  closed.Def(Yellow, 20, 40, -PI_2, PI_2, 0, 2 * PI);
  EXPECT_TRUE(closed.IsClosed());
  EXPECT_NEAR(closed.Volume(), 4 * PI * 3 * 2 * 1 / 3, 1e-9);
}

TEST(SurfaceSection, PlaneCutsASphereInOneCircleJoinedAcrossTheSeam) {
  Sphere sphere;
  sphere.Def(Yellow, P3d(0, 0, 1), 2, 20);
  const Plane plane(P3d(0, 0, 1.5), V3d(0.3, 0.1, 1));
  const auto curves = sphere.SectionWithPlane(plane, 1e-4);
  ASSERT_EQ(curves.size(), 1u);
  const auto& points = curves[0].Points();
  EXPECT_GT(points.size(), 50u);
  EXPECT_LT(points.front().Distance(points.back()), 1e-9);  // closed
  const Real d = plane.Distance(P3d(0, 0, 1));
  for (const P3d& p : points) {
    EXPECT_NEAR(plane.OrientedDistance(p), 0, 1e-11);
    EXPECT_NEAR(p.Distance(P3d(0, 0, 1)), 2, 1e-12);
    EXPECT_NEAR(p.Distance(plane.NormalProjectionOfPoint(P3d(0, 0, 1))), std::sqrt(4 - d * d), 1e-11);
  }
  // the chords stay within the tolerance: consecutive points are close on a circle of radius ~2
  for (std::size_t k = 1; k < points.size(); ++k) EXPECT_LT(points[k].Distance(points[k - 1]), 0.1);
}

TEST(SurfaceSection, PlaneThroughTheAxisCutsATorusInTwoCircles) {
  Torus torus;
  torus.Def(Yellow, Origin, 3, 1, 40, 20);
  const V3d normal(-std::sin(Arc(17)), std::cos(Arc(17)), 0);
  const auto curves = torus.SectionWithPlane(Plane(Origin, normal));
  ASSERT_EQ(curves.size(), 2u);
  for (const L3d& c : curves) {
    EXPECT_GT(c.Size(), 30);
    for (const P3d& p : c.Points()) {
      EXPECT_NEAR(p.ToVector() * normal, 0, 1e-11);
      EXPECT_NEAR(std::hypot(std::hypot(p.x, p.y) - 3, p.z), 1, 1e-11);
    }
  }
}

TEST(SurfaceSection, LineThroughATorus) {
  Torus torus;
  torus.Def(Yellow, Origin, 3, 1, 40, 20);
  const auto points = torus.SectionWithStraightLine(StrL3d(P3d(-10, 0, 0), V3d(1, 0, 0)));
  ASSERT_EQ(points.size(), 4u);
  const Real expected[4] = {-4, -2, 2, 4};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(points[static_cast<std::size_t>(k)].x, expected[k], 1e-12);
    EXPECT_NEAR(points[static_cast<std::size_t>(k)].y, 0, 1e-12);
  }
  UserSphere sphere;
  sphere.Def(Yellow, 20, 40, -PI_2, PI_2, 0, 2 * PI);
  const StrL3d line(P3d(1, -2, 0.5), V3d(1, 2, 2));
  const auto hits = sphere.LineHits(line);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_NEAR(hits[0].t, -2, 1e-12);
  EXPECT_NEAR(hits[1].t, 2, 1e-12);
  EXPECT_TRUE(torus.SectionWithStraightLine(StrL3d(P3d(0, 0, 5), V3d(1, 0, 0))).empty());
}

TEST(SurfaceBadInput, SingularAndNonFinitePointsAreNamedErrors) {
  Broken broken;
  broken.Def(Yellow, 10, 10, 0, 1, 0, 1);
  try {
    broken.GaussianCurvature(0.2, 0.5);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("Broken::Forms"), std::string::npos) << e.what();
  }
  EXPECT_THROW(broken.TangentPlane(0.2, 0.5), Error);
  EXPECT_THROW(broken.IntegrateOverArea([](Real, Real) { return 1.0; }), Error);
  Cone cone;  // the apex is singular
  cone.Def(Yellow, 30, 10, 0, 2 * PI, 0, 2);
  EXPECT_THROW(cone.Principal(1, 0), Error);
  EXPECT_THROW(cone.Def(Yellow, 30, 10, 1, 1, 0, 2), Error);  // empty range
  EXPECT_THROW(cone.Def(Yellow, 30, 10, 0, 1, 2, 0), Error);  // reversed range
}

TEST(SurfaceBadInput, WhereASurfaceIsNotFiniteItsShadingHasAGap) {
  // z = √(u − 0.5) on [0, 1]²: a grid of 11 × 11 points, of which the rows u ≥ 0.5 are finite.
  Broken broken;
  broken.Def(Yellow, 11, 11, 0, 1, 0, 1);
  for (const ShadeMode mode : {FLAT, SMOOTH}) {
    Frame frame;
    {
      ScopedFrame scope(frame);
      broken.Shade(mode);
    }
    ASSERT_EQ(frame.items.size(), 1u);
    const Mesh& mesh = std::get<Mesh>(frame.items[0]);
    EXPECT_EQ(mesh.vertices.size(), 6u * 11u);   // the six rows u = 0.5, 0.6, …, 1
    EXPECT_EQ(mesh.indices.size(), 5u * 10u * 6u);  // the quads between them, two triangles each
    for (const P3d& p : mesh.vertices) {
      EXPECT_GE(p.x, 0.5 - 1e-12);
      EXPECT_TRUE(std::isfinite(p.z));
    }
    for (const std::uint32_t i : mesh.indices) EXPECT_LT(i, mesh.vertices.size());
    EXPECT_EQ(mesh.normals.size(), mode == SMOOTH ? mesh.vertices.size() : 0u);
    for (const V3d& n : mesh.normals) EXPECT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
  }
}

TEST(SurfaceBadInput, ASphereOrTorusAboutAPointThatIsNotFiniteIsANamedError) {
  const P3d nowhere(1, std::nan(""), 0);
  Sphere sphere;
  Torus torus;
  for (const auto& [define, name] : std::initializer_list<std::pair<std::function<void()>, std::string>>{
           {[&] { sphere.Def(Gray, nowhere, 1, 10); }, "Sphere::Def: the centre must be a finite point"},
           {[&] { torus.Def(Gray, nowhere, 3, 1, 10, 10); }, "Torus::Def: the centre must be a finite point"},
           {[&] { torus.Def(Gray, P3d(0, 0, 0), INFINITY, 1, 10, 10); }, "Torus::Def: both radii must be positive and finite"}}) {
    try {
      define();
      ADD_FAILURE() << "no error for " << name;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), name);
    }
  }
}

}  // namespace
}  // namespace og
