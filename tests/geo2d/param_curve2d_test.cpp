#include <gtest/gtest.h>

#include <limits>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo2d/param_curve2d.h"

namespace og {
namespace {

class Ellipse : public ParamCurve2d {
 public:
  Ellipse(Real a, Real b) : a_(a), b_(b) {}
  P2d CurvePoint(Real t) override { return P2d(a_ * std::cos(t), b_ * std::sin(t)); }

 private:
  Real a_, b_;
};

class Astroid : public ParamCurve2d {
 public:
  P2d CurvePoint(Real t) override { return P2d(5 * std::pow(std::cos(t), 3), 5 * std::pow(std::sin(t), 3)); }
};

TEST(ParamCurve2d, DerivativesAndCurvatureOfAnEllipseAreNearlyExact) {
  Ellipse e(6, 3);
  e.Def(Black, 100, 0, 2 * PI);
  for (Real t = 0.05; t < 6.2; t += 0.37) {
    const V2d d1 = e.FirstDerivative(t), d2 = e.SecondDerivative(t);
    EXPECT_NEAR(d1.x, -6 * std::sin(t), 1e-10);
    EXPECT_NEAR(d1.y, 3 * std::cos(t), 1e-10);
    EXPECT_NEAR(d2.x, -6 * std::cos(t), 1e-8);
    EXPECT_NEAR(d2.y, -3 * std::sin(t), 1e-8);
    const Real exact = 18 / std::pow(36 * std::sin(t) * std::sin(t) + 9 * std::cos(t) * std::cos(t), 1.5);
    EXPECT_NEAR(e.Curvature(t), exact, 1e-8 * exact);
  }
}

TEST(ParamCurve2d, EvoluteOfAnEllipseMatchesItsClosedForm) {
  const Real a = 6, b = 3;
  Ellipse e(a, b);
  e.Def(Black, 100, 0, 2 * PI);
  L2d evolute;
  evolute.Def(Red, 200);
  e.GetEvolute(0, 2 * PI, evolute);
  for (int i = 1; i <= 200; ++i) {
    const Real t = 2 * PI * (i - 1) / 199;
    const P2d exact((a * a - b * b) / a * std::pow(std::cos(t), 3), (b * b - a * a) / b * std::pow(std::sin(t), 3));
    ASSERT_LT(evolute[i].Distance(exact), 1e-7) << "t = " << t;
  }
}

TEST(ParamCurve2d, CatacausticOfACircleInParallelLightIsANephroid) {
  const Real r = 4;
  Ellipse circle(r, r);
  circle.Def(Black, 100, 0, 2 * PI);
  L2d caustic;
  caustic.Def(Red, 101);
  circle.GetCata(V2d(1, 0), 0.1, 3.0, caustic);
  for (int i = 1; i <= 101; ++i) {
    const Real t = 0.1 + 2.9 * (i - 1) / 100;
    const P2d nephroid(r / 4 * (3 * std::cos(t) - std::cos(3 * t)), r / 4 * (3 * std::sin(t) - std::sin(3 * t)));
    ASSERT_LT(caustic[i].Distance(nephroid), 1e-7) << "t = " << t;
  }
}

TEST(ParamCurve2d, PedalCurveOfACircleIsALimacon) {
  const Real a = 4;
  const P2d pole(2, 0);
  Ellipse circle(a, a);
  circle.Def(Black, 100, 0, 2 * PI);
  L2d pedal, ortho;
  pedal.Def(Red, 50);
  ortho.Def(Red, 50);
  circle.GetPedal(pole, 0, 2 * PI, pedal);
  circle.GetOrtho(pole, 0, 2 * PI, ortho);
  for (int i = 1; i <= 50; ++i) {
    const Real t = 2 * PI * (i - 1) / 49;
    // Limaçon about the pole: distance a − 2 cos t along the direction (cos t, sin t).
    const P2d limacon = pole + (a - 2 * std::cos(t)) * V2d(std::cos(t), std::sin(t));
    ASSERT_LT(pedal[i].Distance(limacon), 1e-9) << t;
    ASSERT_LT(ortho[i].Distance(pole + 2 * (limacon - pole)), 1e-9) << t;  // homothetic, factor 2
  }
}

TEST(ParamCurve2d, AntiPedalAndAntiOrthoUndoPedalAndOrtho) {
  Ellipse c(5, 3);
  c.Def(Black, 100, 0, 2 * PI);
  const P2d pole(1, 0.5);
  L2d anti;
  anti.Def(Red, 40);
  c.GetAntiPedal(pole, 0.1, 6, anti);
  // Each antipedal point's line to c(u) is perpendicular to c(u) − pole: c is its pedal curve.
  for (int i = 1; i <= 40; ++i) {
    const Real u = 0.1 + 5.9 * (i - 1) / 39;
    const P2d p = c.CurvePoint(u);
    EXPECT_NEAR((anti[i] - p) * (p - pole), 0, 1e-7 * (1 + anti[i].Distance(p)));
  }
  c.GetAntiOrtho(pole, 0.1, 6, anti);
  for (int i = 1; i <= 40; ++i) {  // the antiorthonomic point is as far from the pole as from c(u)
    const Real u = 0.1 + 5.9 * (i - 1) / 39;
    EXPECT_NEAR(anti[i].Distance(pole), anti[i].Distance(c.CurvePoint(u)), 1e-6 * (1 + anti[i].Distance(pole)));
  }
}

TEST(ParamCurve2d, OffsetsKeepTheirDistanceAndInvolutesMeetTangentsAtRightAngles) {
  Astroid c;
  c.Def(Black, 100, 0.1, PI / 2 - 0.1);
  L2d offset;
  offset.Def(Red, 30);
  c.GetOffset(0.7, 0.1, PI / 2 - 0.1, offset);
  for (int i = 1; i <= 30; ++i) {
    const Real u = 0.1 + (PI / 2 - 0.2) * (i - 1) / 29;
    EXPECT_NEAR(offset[i].Distance(c.CurvePoint(u)), 0.7, 1e-12);
    EXPECT_NEAR((offset[i] - c.CurvePoint(u)) * c.TangentVector(u), 0, 1e-9);
  }
  Ellipse e(5, 3);
  e.Def(Black, 100, 0, 2 * PI);
  L2d involute;
  const int n = 401;
  involute.Def(Red, n);
  e.GetInvolute(0.3, 0.5, 2.5, involute);
  for (int i = 2; i < n; i += 20) {
    const Real u = 0.5 + 2.0 * (i - 1) / (n - 1);
    const V2d chord = involute[i + 1] - involute[i - 1];
    EXPECT_LT(std::fabs(chord.Normalized() * e.TangentVector(u).Normalized()), 1e-4) << u;
  }
}

TEST(ParamCurve2d, ArcLengthOfACircle) {
  Ellipse circle(2, 2);
  circle.Def(Black, 10, 0, 2 * PI);
  EXPECT_NEAR(circle.ArcLength(0, 2 * PI), 4 * PI, 1e-10);
  EXPECT_NEAR(circle.ArcLength(1, 0), -2, 1e-12);
}

class Quadratrix : public ParamCurve2d {  // undefined at t = 1 (handbook 2.4), returned as NaN here
 public:
  P2d CurvePoint(Real t) override {
    if (std::fabs(1 - t) < 1e-3) return P2d(std::numeric_limits<Real>::quiet_NaN(), 0);
    return P2d((1 - t) * std::tan(0.5 * PI * t), 1 - t);
  }
};

TEST(ParamCurve2d, DrawingLeavesAGapWhereTheCurveIsUndefinedAndNoNaN) {
  Frame frame;
  frame.view.window = {-3, 3, -2, 2};
  ScopedFrame scope(frame);
  Quadratrix q;
  q.Def(Black, 50, 0.5, 1.5);
  q.Draw(THIN);
  ASSERT_EQ(frame.Size(), 2u);  // two pieces
  for (const auto& item : frame.items)
    for (const auto& p : std::get<Polyline>(item).points) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
}

TEST(ParamCurve2d, AdaptiveDrawingIsSmoothAtAQuarterPixel) {
  Frame frame;
  frame.view.window = {-12, 12, -10, 10};
  ScopedFrame scope(frame);
  Astroid a;
  a.Def(Black, 8, 0, 2 * PI);  // far too few points on purpose
  a.Draw(THIN);
  const auto& line = std::get<Polyline>(frame.items.at(0));
  EXPECT_GT(line.points.size(), 100u);
  std::vector<P2d> dense;
  for (int i = 0; i <= 200000; ++i) dense.push_back(a.CurvePoint(2 * PI * i / 200000));
  const Real tolerance = 0.1 * 20.0 / 720;  // a tenth of a reference pixel in this window
  for (std::size_t i = 0; i + 1 < line.points.size(); ++i) {  // chord midpoints lie on the curve
    const P2d m = (0.5 * (line.points[i] + line.points[i + 1])).XY();
    Real nearest = 1e9;
    for (const P2d& p : dense) nearest = std::min(nearest, p.Distance(m));
    ASSERT_LT(nearest, 1.5 * tolerance) << "chord " << i;
  }
}

TEST(ParamCurve2d, BadIntervalsAreErrors) {
  Astroid a;
  EXPECT_THROW(a.Def(Black, 10, 1, 1), Error);
  EXPECT_THROW(a.Def(Black, 10, 2, 1), Error);
  EXPECT_THROW(a.Def(Black, 1, 0, 1), Error);
}

}  // namespace
}  // namespace og

#include "og/geo2d/class_curve2d.h"
#include "og/geo2d/conic.h"

namespace og {
namespace {

// Lines joining corresponding points of two homothetic circles (handbook Example 2.41).
class HomotheticCircles : public ClassCurve2d {
 public:
  StrL2d Tangent(Real t) override {
    const P2d p(4 * std::cos(t), 4 * std::sin(t));
    P2d q = p;
    q *= 0.5;
    q.Rotate(Origin2d, 70);
    q.Translate(V2d(1, 2));
    return StrL2d(p, q);
  }
};

TEST(ClassCurve2d, TheClassCurveOfTwoHomotheticCirclesIsAConic) {
  HomotheticCircles c;
  c.Def(Blue, 100, -PI, PI);
  P2d five[5];
  for (int i = 0; i < 5; ++i) five[i] = c.CurvePoint(-2.5 + 1.1 * i);
  Conic conic;
  conic.Def(Black, 100, five);
  for (Real t = -3; t < 3; t += 0.25) {
    const P2d p = c.CurvePoint(t);
    EXPECT_TRUE(conic.ContainsPoint(p, 1e-7)) << t;
    EXPECT_LT(c.Tangent(t).Distance(p), 1e-9) << t;  // the point lies on its tangent
  }
}

}  // namespace
}  // namespace og

namespace og {
namespace {

// The tangents of a circle of radius 2, with a parameter that turns them through nearly a half
// turn on a stretch of about 1/1000 at u = 1 — as rays reflected again and again in a conic do
// (conic_caustic): difference quotients of the usual step span that stretch.
class FastTurningTangents : public ClassCurve2d {
 public:
  static Real Theta(Real u) { return u + 1.5 * std::atan((u - 1) / 5e-4); }
  StrL2d Tangent(Real u) override {
    const Real t = Theta(u);
    return StrL2d(P2d(2 * std::cos(t), 2 * std::sin(t)), V2d(-std::sin(t), std::cos(t)));
  }
};

TEST(ClassCurve2d, TangentsThatTurnFastOnAShortStretchStillGiveTheirEnvelope) {
  FastTurningTangents c;
  c.Def(Blue, 100, 0, 2 * PI);
  int checked = 0;
  for (Real u = 0.99; u < 1.01; u += 1.3e-4) {
    const P2d p = c.CurvePoint(u);
    const P2d contact(2 * std::cos(FastTurningTangents::Theta(u)), 2 * std::sin(FastTurningTangents::Theta(u)));
    EXPECT_LT(p.Distance(contact), 1e-6) << "u " << u;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace og
