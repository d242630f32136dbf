// EquiangularSpiral: its arc length and the rolling motion — the arc rolled equals the distance
// travelled, and the point of contact is the velocity pole (rolling without slipping).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "og/core/error.h"
#include "og/geo2d/str_l2d.h"
#include "og/kinematics/equiangular_spiral.h"

namespace og {
namespace {

EquiangularSpiral Snail() {
  EquiangularSpiral s;
  s.Def(Black, 100, 0.55, 0.2, 0, 2 * PI);
  return s;
}

TEST(EquiangularSpiral, RadiusVectorAndTangentMeetInAConstantAngle) {
  EquiangularSpiral s = Snail();
  for (Real t = 0; t <= 2 * PI; t += 0.3) {
    const V2d radial = s.CurvePoint(t) - Origin2d, tangent = s.TangentVector(t);
    EXPECT_NEAR(Angle(radial, tangent), s.TangentAngle(), 1e-9) << t;
  }
}

TEST(EquiangularSpiral, ParamValueInvertsTheArcLength) {
  EquiangularSpiral s = Snail();
  const Real full = s.ExactArcLength(0, 2 * PI);
  EXPECT_NEAR(full, s.ArcLength(0, 2 * PI), 1e-9 * full) << "closed form against Gauss–Legendre";
  for (Real d = 0; d <= full; d += full / 17) {
    const Real t = s.ParamValue(0, d);
    EXPECT_NEAR(s.ArcLength(0, t), d, 1e-9 * full) << d;
  }
  EXPECT_THROW(s.ParamValue(1, -100), Error);
}

TEST(EquiangularSpiral, RollsOnALineWithoutSlipping) {
  EquiangularSpiral s = Snail();
  const P2d V(-3, 1);
  const V2d v = V2d(2, 1).Normalized();
  const StrL2d line(V, v);
  const Real full = s.ExactArcLength(0, 2 * PI), eps = 1e-6;
  for (Real d = 0.01; d < full; d += full / 23) {
    const Motion2d m = s.RollingMotion(d, V, v);
    const Real t = s.ParamValue(0, d);
    // the point of contact has travelled the arc length rolled, and the curve touches the line there
    const P2d contact = m.Apply(s.CurvePoint(t));
    EXPECT_NEAR(line.GetParameter(contact), 0, 1e-12);
    EXPECT_NEAR(line.Distance(contact), 0, 1e-12);
    EXPECT_NEAR(Cross(m.Apply(s.TangentVector(t)), v), 0, 1e-9);
    // near the contact the spiral lies on the left of the line (the stair's corners take the rest)
    Real lowest = 1e9;
    for (Real u = std::max(0.0, t - 1); u <= std::min(2 * PI, t + 1); u += 0.01)
      lowest = std::min(lowest, line.OrientedDistance(m.Apply(s.CurvePoint(u))));
    EXPECT_GE(lowest, -1e-9) << d;
    // the next position, rolled the distance eps further along the line: the relative motion is
    // a rotation about the point of contact
    const Motion2d step = s.RollingMotion(d + eps, V + eps * v, v).After(m.Inverse());
    ASSERT_TRUE(step.Pole().has_value());
    EXPECT_LT(step.Pole()->Distance(contact), 1e-5) << d;
  }
}

TEST(EquiangularSpiral, BadDefinitionsAreRefused) {
  EquiangularSpiral s;
  EXPECT_THROW(s.Def(Black, 10, 0, 0.2, 0, 1), Error);
  EXPECT_THROW(s.Def(Black, 10, 1, -0.2, 0, 1), Error);
}

}  // namespace
}  // namespace og
