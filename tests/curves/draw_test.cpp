// Drawing splines: the batch-sampled chains lie on the curve, their chords within a tenth of a
// pixel, with gaps instead of NaN at points at infinity; the inherited samples follow changes.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "og/curves/b_spline_curve.h"
#include "og/curves/bezier_curve.h"
#include "og/curves/curve_space.h"
#include "og/draw/frame.h"
#include "test_helpers.h"

namespace og {
namespace {

std::vector<P3d> AllPoints(const Frame& frame) {
  std::vector<P3d> points;
  for (const auto& item : frame.items)
    for (const P3d& p : std::get<Polyline>(item).points) points.push_back(p);
  return points;
}

// Coarse samples 1e29 apart (the constructions fuzzer's control points) or a NaN tolerance once
// made a count beyond int, converted before it was limited.
TEST(SplineDraw, AHugeSecondDifferenceOrANaNToleranceGivesTheLargestCount) {
  const std::vector<Real> coarse = {0, 0, 2.7e29, 0, 0, 0, 1, 1};
  EXPECT_EQ(curves::IntervalsFor(coarse, 2, 1e-3), 20000);
  EXPECT_EQ(curves::IntervalsFor(coarse, 2, std::numeric_limits<Real>::quiet_NaN()), 20000);
  const std::vector<Real> straight = {0, 0, 1, 1, 2, 2, 3, 3};
  EXPECT_EQ(curves::IntervalsFor(straight, 2, 1e-3), 3);  // a line: one interval a span
}

TEST(SplineDraw, TheNurbsCircleIsDrawnWithinATenthOfAPixel) {
  Frame frame;
  frame.view.window = {-3, 3, -3, 3};
  ScopedFrame scope(frame);
  const Real r = 2;
  NURBS2d c;
  test::DefNurbsCircle(c, r, 20);
  c.Draw(THIN);
  ASSERT_EQ(frame.Size(), 1u);
  const auto points = AllPoints(frame);
  const Real tolerance = 0.1 * 6.0 / 720;
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(points[i].XY().Distance(P2d(0, 0)), r, 1e-13);
    if (i > 0) {  // the sagitta of each chord
      const Real chord = points[i].Distance(points[i - 1]);
      EXPECT_LT(r - std::sqrt(r * r - chord * chord / 4), tolerance) << i;
    }
  }
  EXPECT_LT(points.size(), 2000u);  // not absurdly many either
}

TEST(SplineDraw, BezierChordsStayWithinATenthOfAPixel) {
  Frame frame;
  frame.view.window = {-12, 12, -9, 9};
  ScopedFrame scope(frame);
  BezierCurve2d c;
  c.Def(Black, 10, {{-10, -7}, {-8, 8}, {5, 7}, {10, -7}, {2, -8}});
  c.Draw(THIN);
  const auto points = AllPoints(frame);
  ASSERT_GT(points.size(), 50u);
  const Real tolerance = 0.1 * 18.0 / 720;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    // The chord's middle against the curve point halfway in parameter (points are evenly spaced in u).
    const Real u = (i + 0.5) / (points.size() - 1);
    const P2d m = (0.5 * (points[i] + points[i + 1])).XY();
    EXPECT_LT(m.Distance(c.CurvePoint(u)), 1.5 * tolerance) << i;
  }
}

TEST(SplineDraw, APointAtInfinityLeavesAGapAndNoNaN) {
  Frame frame;
  frame.view.window = {-5, 5, -5, 5};
  ScopedFrame scope(frame);
  RatBezierCurve2d c;
  const P2d p[3] = {{1, 0}, {0, 1}, {-1, 0}};
  const Real w[3] = {0, 1, 1};  // starts at infinity in the direction (1, 0)
  c.Def(Black, 50, 3, p, w);
  c.Draw(THIN);
  ASSERT_GE(frame.Size(), 1u);
  for (const P3d& q : AllPoints(frame)) ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y));
}

TEST(SplineDraw, TheInheritedSamplesFollowTheControlPoints) {
  NUBS2d c;
  const P2d p[5] = {{0, 0}, {1, 2}, {2, 0}, {3, 2}, {4, 0}};
  c.Def(Black, 11, 5, p, 2);
  c.SetControlPoint(2, P2d(2, 5));
  ASSERT_EQ(c.Size(), 11);
  for (int i = 1; i <= 11; ++i) EXPECT_TRUE(c[i].IsNear(c.CurvePoint(c.u1 + (c.u2 - c.u1) * (i - 1) / 10), 1e-12));
  BezierCurve2d b;
  b.Def(Black, 5, 5, p);
  b.ElevateDegree(2);
  for (int i = 1; i <= 5; ++i) EXPECT_TRUE(b[i].IsNear(b.CurvePoint((i - 1) / 4.0), 1e-12));
}

TEST(BezierCurve2d, DefinedFromACoordinateArray) {
  const Real xy[3][2] = {{0, 0}, {1, 2}, {2, 0}};
  BezierCurve2d c;
  c.Def(Black, 20, 3, xy);
  EXPECT_TRUE(c.CurvePoint(0.5).IsNear(P2d(1, 1), 1e-15));
  const Real xyz[2][3] = {{0, 0, 0}, {2, 4, 6}};
  BezierCurve3d d;
  d.Def(Black, 20, 2, xyz);
  EXPECT_LT(d.CurvePoint(0.5).Distance(P3d(1, 2, 3)), 1e-15);
}

}  // namespace
}  // namespace og

namespace og {
namespace {

// The splines are ParamCurve2d / ParamCurve3d successors: the associated curves work on them,
// here with their exact derivatives.
TEST(SplineAssociatedCurves, TheEvoluteOfTheNurbsCircleIsItsCentreAndItsOffsetsAreCircles) {
  const Real r = 2;
  NURBS2d c;
  test::DefNurbsCircle(c, r, 20);
  L2d evolute, offset;
  evolute.Def(Black, 50);
  offset.Def(Black, 50);
  c.GetEvolute(0.01, 0.99, evolute);
  c.GetOffset(0.5, 0.01, 0.99, offset);
  for (int i = 1; i <= 50; ++i) {
    EXPECT_LT(evolute[i].Distance(P2d(0, 0)), 1e-10) << i;
    EXPECT_NEAR(offset[i].Distance(P2d(0, 0)), r - 0.5, 1e-12) << i;  // counter-clockwise: the normal points in
  }
}

TEST(SplineAssociatedCurves, APlanarSpaceCurveHasNoTorsion) {
  BezierCurve3d c;
  c.Def(Black, 50, {{0, 0, 1}, {2, 3, 1}, {5, -1, 1}, {7, 2, 1}});
  for (Real u : {0.1, 0.3, 0.7, 0.9}) {  // the S has its inflection at 1/2
    EXPECT_NEAR(c.Torsion(u), 0, 1e-9);
    EXPECT_NEAR(std::fabs(c.Binormal(u).z), 1, 1e-12);
  }
}

}  // namespace
}  // namespace og
