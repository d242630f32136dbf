// ParamCurve3d: the moving frame, curvature and torsion of a helix from numerical derivatives,
// its arc length, and adaptive drawing in a 3D view.
#include <gtest/gtest.h>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/param_curve3d.h"

namespace og {
namespace {

class Helix : public ParamCurve3d {
 public:
  P3d CurvePoint(Real t) override { return P3d(r * std::cos(t), r * std::sin(t), b * t); }
  Real r = 3, b = 0.5;
};

TEST(ParamCurve3d, CurvatureAndTorsionOfAHelix) {
  Helix h;
  h.Def(Black, 100, 0, 4 * PI);
  const Real c2 = h.r * h.r + h.b * h.b;
  for (Real t = 0.3; t < 12; t += 1.1) {
    EXPECT_NEAR(h.Curvature(t), h.r / c2, 1e-9);
    EXPECT_NEAR(h.Torsion(t), h.b / c2, 1e-6);
    // The principal normal points to the axis, the binormal is tilted by atan(r / b) from it.
    const V3d n = h.PrincipalNormal(t);
    EXPECT_NEAR((n - V3d(-std::cos(t), -std::sin(t), 0)).Length(), 0, 1e-9);
    EXPECT_NEAR(h.Binormal(t).z, h.r / std::sqrt(c2), 1e-9);
    EXPECT_NEAR(h.OsculatingPlane(t).Distance(h.CurvePoint(t + 1e-4)), 0, 1e-10);
  }
  EXPECT_NEAR(h.ArcLength(0, 2 * PI), 2 * PI * std::sqrt(c2), 1e-9);
}

TEST(ParamCurve3d, DrawingRefinesTheChainToATenthOfAPixel) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  ScopedFrame scope(frame);
  Helix h;
  h.Def(Red, 4, 0, 4 * PI);  // far too few points on purpose
  h.Draw(THICK);
  ASSERT_EQ(frame.Size(), 1u);
  const auto& line = std::get<Polyline>(frame.items[0]);
  EXPECT_EQ(line.style.color, Red);
  EXPECT_GT(line.points.size(), 100u);
  for (const P3d& p : line.points) EXPECT_NEAR(std::hypot(p.x, p.y), h.r, 1e-12);
}

TEST(ParamCurve3d, BadIntervalsAreErrors) {
  Helix h;
  EXPECT_THROW(h.Def(Black, 10, 1, 1), Error);
  EXPECT_THROW(h.Def(Black, 1, 0, 1), Error);
}

}  // namespace
}  // namespace og
