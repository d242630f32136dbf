// Closed free-form surfaces as solids: the exact NURBS torus and sphere, a B-spline surface closed
// in u and v, a pipe round a closed path — each triangulated by Solid::Def into a valid solid of
// the right genus whose volume approaches the surface's own; an open patch is refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "og/core/error.h"
#include "og/freeform/b_spline_surface.h"
#include "og/freeform/bezier_surface.h"
#include "og/freeform/tube_surface.h"
#include "solid_tools.h"

namespace og {
namespace {

using test::ErrorOf;
using test::ExpectValid;

// A mesh inscribed to the tolerance t in a convex or torical surface loses about area · t of
// volume: it lies within that of the exact volume, below it.
void ExpectVolumeNear(const Solid& s, Real exact, Real area, Real t, const char* what) {
  EXPECT_LT(s.Volume(), exact + 1e-9 * exact) << what;
  EXPECT_GT(s.Volume(), exact - area * t) << what;
}

TEST(FreeformSolid, TheNurbsTorusAndSphereBecomeSolidsOfTheirExactVolumes) {
  const Real R = 3, r = 1, t = 0.002;
  NURBS_Surf torus;
  torus.DefTorus(Orange, 40, 20, P3d(1, -2, 0.5), R, r);
  Solid s;
  s.Def(Orange, torus, MeshTolerance::Length(t));
  ExpectValid(s);
  EXPECT_EQ(s.Genus(), 1);
  ExpectVolumeNear(s, 2 * PI * PI * R * r * r, 4 * PI * PI * R * r, t, "torus");
  EXPECT_NEAR(s.Centroid().Distance(P3d(1, -2, 0.5)), 0, 1e-6);

  NURBS_Surf sphere;
  sphere.DefSphere(Blue, 30, 30, P3d(0, 0, 2), 1.5);
  s.Def(Blue, sphere, MeshTolerance::Length(t));
  ExpectValid(s);
  EXPECT_EQ(s.Genus(), 0);
  ExpectVolumeNear(s, 4 * PI * 1.5 * 1.5 * 1.5 / 3, 4 * PI * 1.5 * 1.5, t, "sphere");
}

TEST(FreeformSolid, ABSplineSurfaceClosedInBothDirectionsIsASolidRing) {
  // A wavy ring: 8 × 6 control points round a torus, C² and closed in u and v.
  freeform::Net net(8);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 6; ++j) {
      const Real a = 2 * PI * i / 8, b = -2 * PI * j / 6, rho = 1.2 + 0.3 * std::cos(3 * a);
      net[i].push_back(P3d((4 + rho * std::cos(b)) * std::cos(a), (4 + rho * std::cos(b)) * std::sin(a), rho * std::sin(b)));
    }
  NUBS_Surf ring;
  ring.Def(Green, 40, 20, net, 2, 2, true, true);
  ASSERT_TRUE(ring.IsClosed());
  Solid s;
  s.Def(Green, ring, MeshTolerance::Length(0.002));
  ExpectValid(s);
  EXPECT_EQ(s.Genus(), 1);
  const Real exact = ring.Volume(1e-9);  // the divergence theorem on the surface itself
  ExpectVolumeNear(s, exact, ring.Area(1e-8), 0.002, "ring");
}

// The circle of radius R about the z-axis in the plane z = 0.
class Circle : public ParamCurve3d {
 public:
  explicit Circle(Real R) : R_(R) { Def(Black, 64, 0, 2 * PI); }
  P3d CurvePoint(Real u) override { return P3d(R_ * std::cos(u), R_ * std::sin(u), 0); }

 private:
  Real R_;
};

TEST(FreeformSolid, APipeRoundAClosedPathIsASolidOfPappusVolume) {
  Circle path(2.5);
  TubeSurface pipe;
  pipe.Def(Yellow, 60, 20, path, 0.5);
  Solid s;
  s.Def(Yellow, pipe, MeshTolerance::Length(0.002));
  ExpectValid(s);
  EXPECT_EQ(s.Genus(), 1);
  ExpectVolumeNear(s, PI * 0.25 * 2 * PI * 2.5, 2 * PI * 0.5 * 2 * PI * 2.5, 0.002, "pipe");  // area of the disc × path
}

TEST(FreeformSolid, AnOpenPatchIsRefusedNamingTheSurface) {
  BezierSurface patch;
  patch.Def(Yellow, 10, 10, freeform::Net{{P3d(0, 0, 0), P3d(0, 1, 0)}, {P3d(1, 0, 0), P3d(1, 1, 1)}});
  Solid s;
  const std::string e = ErrorOf([&] { s.Def(Yellow, patch, MeshTolerance::Length(0.01)); });
  EXPECT_NE(e.find("Solid::Def: the BezierSurface"), std::string::npos) << e;
  EXPECT_NE(e.find("border edges"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

}  // namespace
}  // namespace og
