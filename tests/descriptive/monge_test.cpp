// Monge's method: the three views and their ordinate lines, auxiliary views, true length and
// true shape.
#include "og/descriptive/monge_sheet.h"

#include <gtest/gtest.h>

#include <random>

#include "og/core/error.h"
#include "og/geo3d/plane.h"

namespace og {
namespace {

TEST(MongeSheet, TheThreeViewsAndTheirOrdinates) {
  MongeSheet sheet;
  sheet.Def(2, 6);
  std::mt19937 rng(2);
  std::uniform_real_distribution<Real> u(-5, 5);
  for (int trial = 0; trial < 100; ++trial) {
    const P3d P(u(rng), u(rng) - 5, std::fabs(u(rng)));
    const P2d t = sheet.Top().Image(P), f = sheet.Front().Image(P), s = sheet.Side().Image(P);
    // Top and front view on one vertical ordinate at x; the front view shows the height.
    EXPECT_NEAR(t.x, P.x, 1e-12);
    EXPECT_NEAR(f.x, P.x, 1e-12);
    EXPECT_NEAR(f.y, P.z, 1e-12);
    // The top view lies below x12 by the distance from the frontal plane y = 2.
    EXPECT_NEAR(t.y, -(2 - P.y), 1e-12);
    // The side view: the same height, right of x23 (x = 6) by that distance too.
    EXPECT_NEAR(s.y, P.z, 1e-12);
    EXPECT_NEAR(s.x, 6 + (2 - P.y), 1e-12);
  }
  // The rays are normal to the views' axes and the views come in right-handed pairs.
  for (const MongeView* v : {&sheet.Top(), &sheet.Front(), &sheet.Side()}) {
    EXPECT_NEAR(v->ViewDirection() * v->Right(), 0, 1e-15);
    EXPECT_NEAR(v->ViewDirection() * v->Up(), 0, 1e-15);
    EXPECT_NEAR(((v->Right() ^ v->Up()) + v->ViewDirection()).Length(), 0, 1e-15);
  }
  EXPECT_NEAR(sheet.Top().ViewDirection().z, -1, 1e-15);
  EXPECT_NEAR(sheet.Side().ViewDirection().x, 1, 1e-15);
}

TEST(MongeView, AnAuxiliaryViewParallelToASegmentShowsItsTrueLength) {
  MongeSheet sheet;
  sheet.Def();
  std::mt19937 rng(8);
  std::uniform_real_distribution<Real> u(-5, 5);
  for (int trial = 0; trial < 200; ++trial) {
    const P3d A(u(rng), u(rng) - 6, u(rng) + 5), B(u(rng), u(rng) - 6, u(rng) + 5);
    const P2d a = sheet.Top().Image(A), b = sheet.Top().Image(B);
    if (a.Distance(b) < 0.1) continue;
    // The ground line x14 parallel to A'B', a little aside.
    const StrL2d x14(a + 2 * (b - a).Normalized().Normal(), b - a);
    const MongeView view4 = sheet.Top().Auxiliary(x14);
    EXPECT_NEAR(view4.Image(A).Distance(view4.Image(B)), A.Distance(B), 1e-12) << "trial " << trial;
    // New images lie on the ordinates through the old ones, normal to the ground line.
    EXPECT_NEAR(x14.GetParameter(view4.Image(A)), x14.GetParameter(a), 1e-12);
    // Their distance from x14 is the height above π1 (the distance from x12 in the front view).
    EXPECT_NEAR(x14.OrientedDistance(view4.Image(A)), A.z, 1e-12);
  }
}

TEST(MongeView, TwoAuxiliaryViewsShowATriangleInTrueShape) {
  MongeSheet sheet;
  sheet.Def();
  const P3d A(-3, -8, 1), B(4, -5, 3), C(0, -2, 7);
  // A horizontal line of the triangle's plane: its top view gives the direction of x14's normal.
  const Plane plane(A, B, C);
  const V3d h = plane.GetNormal() ^ V3d(0, 0, 1);  // horizontal, in the plane
  const P2d dir = sheet.Top().Image(P3d(h));
  const V2d hv = dir - sheet.Top().Image(P3d(0, 0, 0));
  // View 4 looks along the horizontal line: the plane appears as a line.
  const MongeView v4 = sheet.Top().Auxiliary(StrL2d(P2d(8, -2), hv.Normal()));
  const P2d a4 = v4.Image(A), b4 = v4.Image(B), c4 = v4.Image(C);
  EXPECT_NEAR(Cross(b4 - a4, c4 - a4), 0, 1e-9);
  // View 5 with its ground line parallel to that line: the true shape.
  const MongeView v5 = v4.Auxiliary(StrL2d(a4 + 3 * (c4 - a4).Normalized().Normal(), c4 - a4));
  const P2d a5 = v5.Image(A), b5 = v5.Image(B), c5 = v5.Image(C);
  EXPECT_NEAR(a5.Distance(b5), A.Distance(B), 1e-9);
  EXPECT_NEAR(b5.Distance(c5), B.Distance(C), 1e-9);
  EXPECT_NEAR(c5.Distance(a5), C.Distance(A), 1e-9);
}

TEST(MongeSheet, BadInputNamesTheRule) {
  MongeSheet sheet;
  EXPECT_THROW(sheet.Def(std::nan(""), 3), Error);
}

}  // namespace
}  // namespace og
