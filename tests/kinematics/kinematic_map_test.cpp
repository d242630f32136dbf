// KinematicMap: counter image and motion are inverse to each other, and the counter image of the
// coupler motion of a four-bar linkage lies on two quadrics (a space curve of order four).
#include <gtest/gtest.h>

#include <cmath>

#include "og/core/error.h"
#include "og/core/null_space.h"
#include "og/geo2d/circ2d.h"
#include "og/kinematics/four_bar_linkage.h"
#include "og/kinematics/kinematic_map.h"

namespace og {
namespace {

TEST(KinematicMap, TheMotionOfTheCounterImageIsTheMotion) {
  const KinematicMap kappa(3);
  const P2d A0(1, 2), B0(-2, 5);
  for (Real angle : {-170.0, -90.0, -20.0, 5.0, 60.0, 135.0}) {
    const Motion2d m = Motion2d::Rotation(P2d(0.5, -1.5), angle);
    const auto K = kappa.CounterImage(A0, m.Apply(A0), B0, m.Apply(B0));
    ASSERT_TRUE(K.has_value()) << angle;
    EXPECT_NEAR(K->x, 0.5, 1e-9) << "above the centre of rotation";
    EXPECT_NEAR(K->y, -1.5, 1e-9);
    EXPECT_TRUE(kappa.TransformPoint(*K, A0).IsNear(m.Apply(A0), 1e-9)) << angle;
    EXPECT_TRUE(kappa.TransformPoint(*K, P2d(7, 7)).IsNear(m.Apply(P2d(7, 7)), 1e-9)) << angle;
  }
  // a translation has its counter image at infinity
  const Motion2d t = Motion2d::Translation(V2d(2, 1));
  EXPECT_FALSE(kappa.CounterImage(A0, t.Apply(A0), B0, t.Apply(B0)).has_value());
  EXPECT_THROW(KinematicMap(0), Error);
}

TEST(KinematicMap, SetPointsAndInvSetPointsAreInverse) {
  const KinematicMap kappa(2.5);
  const P2d Pl(1, -3), Pr(4, 2);
  P3d plus, minus;
  kappa.SetPoints(Pl, Pr, plus, minus);
  EXPECT_DOUBLE_EQ(plus.z, 2.5);
  EXPECT_DOUBLE_EQ(minus.z, -2.5);
  P2d l, r;
  kappa.InvSetPoints(StrL3d(plus, minus), l, r);
  EXPECT_TRUE(l.IsNear(Pl, 1e-12));
  EXPECT_TRUE(r.IsNear(Pr, 1e-12));
  EXPECT_THROW(kappa.InvSetPoints(StrL3d(P3d(0, 0, 1), V3d(1, 0, 0)), l, r), Error);
}

// The ten quadratic monomials of a point.
std::vector<Real> Monomials(const P3d& p) {
  return {p.x * p.x, p.y * p.y, p.z * p.z, p.x * p.y, p.x * p.z, p.y * p.z, p.x, p.y, p.z, 1};
}

TEST(KinematicMap, TheCouplerMotionOfAFourBarLinkageMapsToACurveOnTwoQuadrics) {
  // the crank-rocker of the kinematic_map1 scene
  const P2d L(-2.5, -1), M(2.5, -1), A(-2.5, 1.5);
  Circ2d a, m;
  a.Def(NoColor, A, 3);
  m.Def(NoColor, M, 4.6);
  P2d b1, b2;
  ASSERT_EQ(a.SectionWithCircle(m, b1, b2), 2);
  FourBarLinkage f;
  f.Def(L, M, A, b1.y > b2.y ? b1 : b2);
  ASSERT_TRUE(f.CrankRevolves());
  const KinematicMap kappa(4);
  std::vector<std::vector<Real>> rows;
  for (int i = 0; i < 720; ++i) {
    f.Rotate(0.5);
    const auto K = kappa.CounterImage(f.GetA0(), f.GetA(), f.GetB0(), f.GetB());
    if (!K || std::fabs(K->z) > 60) continue;  // near the start the motion is close to the identity (K far up)
    rows.push_back(Monomials(*K));
  }
  ASSERT_GT(rows.size(), 100u);
  // scale the columns alike, so that the singular values compare
  std::vector<Real> scale(10, 0);
  for (const auto& r : rows)
    for (int j = 0; j < 10; ++j) scale[j] = std::max(scale[j], std::fabs(r[j]));
  for (auto& r : rows)
    for (int j = 0; j < 10; ++j) r[j] /= scale[j];
  // a first quadric through all the points ...
  const NullVectorResult q1 = NullVector(rows);
  EXPECT_LT(q1.smallest, 1e-12);
  // ... and a second one independent of it (q1 itself forbidden by a heavy row) ...
  std::vector<std::vector<Real>> more = rows;
  std::vector<Real> heavy = q1.x;
  for (Real& v : heavy) v *= 1e3;
  more.push_back(heavy);
  const NullVectorResult q2 = NullVector(more);
  EXPECT_LT(q2.smallest, 1e-12) << "a second quadric";
  // ... but no third: the curve is the intersection of the two, of order four
  EXPECT_GT(q2.next, 1e-6) << "not on a third quadric";
}

}  // namespace
}  // namespace og

namespace og {
namespace {

TEST(KinematicMap, TheTangentsOfTheCounterImageGiveThePolodes) {
  // the helix of the kinematic_map2 scene
  auto k = [](Real u) { return P3d(2 * std::cos(u), 2 * std::sin(u), 2 + u); };
  const KinematicMap kappa(2);
  const Real h = 1e-6;
  for (Real u = -1.8; u <= 1.8; u += 0.3) {
    // with the motion taking left image points to right ones (as MotionOf does), the right image
    // of a tangent is the pole in the fixed plane and the left image the pole in the moving one
    P2d M, F;
    kappa.InvSetPoints(StrL3d(k(u), k(u + 1e-5) - k(u - 1e-5)), M, F);
    // the velocity pole of the motion at u: the fixed point of the step from u to u + h
    const Motion2d now = kappa.MotionOf(k(u));
    const Motion2d step = kappa.MotionOf(k(u + h)).After(now.Inverse());
    ASSERT_TRUE(step.Pole().has_value());
    EXPECT_LT(step.Pole()->Distance(F), 1e-4) << "the right image of the tangent is the pole, u = " << u;
    // in the moving plane the pole is where the motion takes it from
    EXPECT_LT(now.Inverse().Apply(F).Distance(M), 1e-6) << "the left image is the pole of the moving plane";
  }
}

}  // namespace
}  // namespace og
