// MalteseGear: the cross stands still for three quarters of the crank's turn and turns through 90°
// in the last quarter, with the pin in a slot all that time.
#include <gtest/gtest.h>

#include <cmath>

#include "og/core/error.h"
#include "og/kinematics/maltese_gear.h"

namespace og {
namespace {

TEST(MalteseGear, StandsStillThreeQuartersAndTurnsNinetyDegreesInTheLast) {
  MalteseGear g;
  g.Def(4, 0.35);
  const int steps = 1440;  // a quarter degree a step
  int still = 0;
  Real turned = 0, previous = g.CrossAngle();
  EXPECT_NEAR(previous, 45, 1e-12) << "starts locked: a corner toward the crank centre";
  for (int i = 0; i < steps; ++i) {
    g.Rotate(360.0 / steps);
    const Real now = g.CrossAngle();
    if (std::fabs(now - previous) < 1e-12) {
      ++still;
      EXPECT_NEAR(std::remainder(now - 45, 90), 0, 1e-9) << "standing still only when locked";
      EXPECT_FALSE(g.IsDriving() && std::fabs(std::fabs(g.CrankAngle()) - 45) > 1e-9);
    } else {
      EXPECT_LT(now, previous) << "the cross turns one way only (clockwise)";
    }
    turned += now - previous;
    previous = now;
  }
  EXPECT_NEAR(std::remainder(g.CrankAngle() - 180, 360), 0, 1e-9);
  EXPECT_NEAR(static_cast<Real>(still) / steps, 0.75, 2.0 / steps);
  EXPECT_NEAR(turned, -90, 1e-9);
}

TEST(MalteseGear, ThePinRidesInASlotWhileDriving) {
  MalteseGear g;
  g.Def(3, 0.3);
  int driving = 0;
  for (int i = 0; i < 720; ++i, g.Rotate(0.5)) {
    if (!g.IsDriving()) continue;
    ++driving;
    // the pin in the cross's own frame lies on a slot axis, between the slot's end r2 and the rim A
    const P2d p = g.PinCenter();
    P2d q = p;
    q.Rotate(Origin2d, -g.CrossAngle());
    const Real along = std::max(std::fabs(q.x), std::fabs(q.y)), across = std::min(std::fabs(q.x), std::fabs(q.y));
    EXPECT_NEAR(across, 0, 1e-9) << "crank angle " << g.CrankAngle();
    EXPECT_GE(along, g.R2() - 1e-9);
    EXPECT_LE(along, g.GetA() + 1e-9);
    EXPECT_NEAR(p.Distance(g.CrankCenter()), g.GetA(), 1e-12);
  }
  EXPECT_NEAR(driving, 180, 1);  // a quarter of 720 half-degree steps (the ends ±45° are standstill)
  // deepest in the slot: the pin touches the slot's end, r2 = A(√2 − 1) from the centre
  MalteseGear h;
  h.Def(3, 0.3);
  h.Rotate(180);
  EXPECT_NEAR(h.PinCenter().Distance(Origin2d), 3 * (std::sqrt(2.0) - 1), 1e-12);
  EXPECT_NEAR(h.CrossAngle(), 0, 1e-12);
}

TEST(MalteseGear, BadDimensionsAreRefused) {
  MalteseGear g;
  EXPECT_THROW(g.Def(0, 0.1), Error);
  EXPECT_THROW(g.Def(4, 1.5), Error);
  EXPECT_THROW(g.Def(4, 0.5).Rotate(NAN), Error);
}

}  // namespace
}  // namespace og
