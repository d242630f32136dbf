// FourBarLinkage and Motion2d: the rods keep their lengths, the coupler motion is rigid, and a
// linkage that cannot close stays where it was and says so once.
#include <gtest/gtest.h>

#include <cmath>

#include "og/core/error.h"
#include "og/geo2d/circ2d.h"
#include "og/geo2d/l2d.h"
#include "og/kinematics/four_bar_linkage.h"
#include "og/kinematics/motion2d.h"

namespace og {
namespace {

// The crank-rocker of the fourbar scene: LA = 2, LM = 7, MB = 5, AB = 6.
FourBarLinkage CrankRocker() {
  const P2d L(-4, -3), M(3, -3), A(-4, -1);
  Circ2d a, m;
  a.Def(NoColor, A, 6);
  m.Def(NoColor, M, 5);
  P2d b1, b2;
  EXPECT_EQ(a.SectionWithCircle(m, b1, b2), 2);
  FourBarLinkage f;
  f.Def(L, M, A, b1.y > b2.y ? b1 : b2);
  return f;
}

TEST(FourBarLinkage, RodsKeepTheirLengthsOverAFullTurn) {
  FourBarLinkage f = CrankRocker();
  ASSERT_TRUE(f.CrankRevolves());
  const P2d C0 = f.GetA() + 0.4 * (f.GetB() - f.GetA()) + V2d(1, 2);
  const Real ac = f.GetA().Distance(C0), bc = f.GetB().Distance(C0);
  const Real start = f.CrankAngle();
  for (int i = 1; i <= 720; ++i) {
    ASSERT_TRUE(f.Rotate(0.5)) << "step " << i;
    EXPECT_NEAR(f.GetL().Distance(f.GetA()), 2, 1e-12);
    EXPECT_NEAR(f.GetM().Distance(f.GetB()), 5, 1e-12);
    EXPECT_NEAR(f.GetA().Distance(f.GetB()), 6, 1e-12);
    const P2d C = f.CouplerPoint(C0);
    EXPECT_NEAR(C.Distance(f.GetA()), ac, 1e-12) << "the coupler point rides rigidly on AB";
    EXPECT_NEAR(C.Distance(f.GetB()), bc, 1e-12);
    EXPECT_FALSE(f.IsBlocked());
  }
  // after 360° the linkage is back where it started (the same branch of B)
  EXPECT_NEAR(std::remainder(f.CrankAngle() - start, 360), 0, 1e-9);
  EXPECT_TRUE(f.GetB().IsNear(f.GetB0(), 1e-9));
}

TEST(FourBarLinkage, CouplerCurveIsClosedAndOnTheCouplerMotion) {
  FourBarLinkage f = CrankRocker();
  const P2d C0(0, 4);
  L2d curve;
  f.GetCouplerCurve(Red, C0, 181, curve);
  ASSERT_EQ(curve.Size(), 181);
  EXPECT_TRUE(curve[1].IsNear(curve[181], 1e-9));
  EXPECT_TRUE(f.GetA().IsNear(f.GetA0(), 0)) << "the linkage itself does not move";
  FourBarLinkage g = f;
  for (int i = 1; i <= 181; ++i) {
    EXPECT_TRUE(curve[i].IsNear(g.CouplerPoint(C0), 1e-12)) << i;
    g.Rotate(2);
  }
}

TEST(FourBarLinkage, ARockerThatCannotCloseKeepsItsLastPositionAndReportsOnce) {
  // LA = 3 > LM − ... : the crank cannot revolve: |MA| reaches 9 > MB + AB = 7
  FourBarLinkage f;
  const P2d L(0, 0), M(6, 0), A(3, 0);
  Circ2d a, m;
  a.Def(NoColor, A, 3);
  m.Def(NoColor, M, 4);
  P2d b1, b2;
  ASSERT_EQ(a.SectionWithCircle(m, b1, b2), 2);
  f.Def(L, M, A, b1);
  EXPECT_FALSE(f.CrankRevolves());
  testing::internal::CaptureStderr();
  P2d last_a, last_b;
  int blocked = 0;
  for (int i = 0; i < 180; ++i) {
    if (f.Rotate(2)) {
      last_a = f.GetA();
      last_b = f.GetB();
    } else {
      ++blocked;
      EXPECT_TRUE(f.IsBlocked());
      EXPECT_EQ(f.GetA(), last_a) << "stays in the last valid position";
      EXPECT_EQ(f.GetB(), last_b);
    }
    EXPECT_TRUE(std::isfinite(f.GetB().x) && std::isfinite(f.GetB().y));
  }
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_GT(blocked, 100);
  EXPECT_NE(err.find("won't move"), std::string::npos) << err;
  EXPECT_EQ(err.find("won't move"), err.rfind("won't move")) << "reported once: " << err;
  L2d curve;
  EXPECT_THROW(f.GetCouplerCurve(Red, P2d(1, 1), 10, curve), Error);
}

TEST(FourBarLinkage, DegenerateDefinitionsAreRefused) {
  FourBarLinkage f;
  EXPECT_THROW(f.Def(P2d(0, 0), P2d(0, 0), P2d(1, 0), P2d(1, 1)), Error);
  EXPECT_THROW(f.Def(P2d(0, 0), P2d(3, 0), P2d(0, 0), P2d(1, 1)), Error);
  EXPECT_THROW(f.Def(P2d(0, 0), P2d(3, 0), P2d(NAN, 0), P2d(1, 1)), Error);
}

TEST(Motion2d, FromTwoPointsIsRigidAndHasItsPole) {
  const P2d a0(1, 2), b0(4, 6), a1(-3, 1);
  const V2d d = (b0 - a0).Rotate(37);
  const Motion2d m = Motion2d::FromTwoPoints(a0, b0, a1, a1 + d);
  EXPECT_TRUE(m.Apply(a0).IsNear(a1, 1e-12));
  EXPECT_TRUE(m.Apply(b0).IsNear(a1 + d, 1e-12));
  EXPECT_NEAR(m.Angle(), 37, 1e-12);
  const P2d pole = *m.Pole();
  EXPECT_TRUE(m.Apply(pole).IsNear(pole, 1e-12));
  EXPECT_TRUE(m.Inverse().After(m).Apply(P2d(5, -7)).IsNear(P2d(5, -7), 1e-12));
  const Motion2d r = Motion2d::Rotation(P2d(2, 3), 90);
  EXPECT_TRUE(r.Apply(P2d(3, 3)).IsNear(P2d(2, 4), 1e-12));
  EXPECT_FALSE(Motion2d::Translation(V2d(1, 0)).Pole().has_value());
  EXPECT_THROW(Motion2d::FromTwoPoints(a0, a0, a1, b0), Error);
}

}  // namespace
}  // namespace og
