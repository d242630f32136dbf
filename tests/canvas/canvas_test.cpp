#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "og/canvas/canvas.h"
#include "og/canvas/clip_segment.h"
#include "og/canvas/l_system.h"
#include "og/core/error.h"
#include "og/core/rand_num.h"
#include "og/draw/frame.h"
#include "og/geo2d/koch_fractal.h"

namespace og {
namespace {

// Liang–Barsky: the exact parametric clip, as the reference for Cohen–Sutherland.
bool ReferenceClip(P2d& a, P2d& b, const RealRect& w) {
  Real t0 = 0, t1 = 1;
  const Real dx = b.x - a.x, dy = b.y - a.y;
  const Real p[4] = {-dx, dx, -dy, dy}, q[4] = {a.x - w.l, w.r - a.x, a.y - w.b, w.t - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const Real t = q[i] / p[i];
    if (p[i] < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
  }
  if (t0 > t1) return false;
  const P2d a0 = a;
  a = a0 + t0 * V2d(dx, dy);
  b = a0 + t1 * V2d(dx, dy);
  return true;
}

TEST(ClipSegment, AgreesWithExactClippingOnAMillionRandomSegments) {
  const RealRect w{-2, 3, -1, 2};
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> u(-6, 6);
  const P2d corners[4] = {{-2, -1}, {3, -1}, {3, 2}, {-2, 2}};
  int accepted = 0, rejected = 0, through_corner = 0;
  for (int i = 0; i < 1000000; ++i) {
    P2d a(u(rng), u(rng)), b(u(rng), u(rng));
    if (i % 10 == 0) {  // a tenth of them exactly through a corner
      const P2d c = corners[(i / 10) % 4];
      b = c + 1.7 * (c - a);
      ++through_corner;
    }
    P2d ca = a, cb = b, ra = a, rb = b;
    const int got = clipSegment(ca, cb, w);
    const bool expected = ReferenceClip(ra, rb, w);
    const Real length = std::max(ra.Distance(rb), 1e-9);
    if (expected && length > 1e-7) {
      ASSERT_EQ(got, 1) << "seed 1234, segment " << i;
      ASSERT_LT(ca.Distance(ra), 1e-9 * (1 + a.Distance(b))) << "seed 1234, segment " << i;
      ASSERT_LT(cb.Distance(rb), 1e-9 * (1 + a.Distance(b))) << "seed 1234, segment " << i;
      ++accepted;
    } else if (!expected) {
      // outside, or touching the window in a single point (a corner) up to rounding
      ASSERT_TRUE(got == 0 || ca.Distance(cb) < 1e-7) << "seed 1234, segment " << i;
      ++rejected;
    }
  }
  EXPECT_GT(accepted, 100000);
  EXPECT_GT(rejected, 100000);
  EXPECT_EQ(through_corner, 100000);
}

TEST(ClipSegment, CodeWordsAndTrivialCases) {
  const RealRect w{0, 1, 0, 1};
  EXPECT_EQ(OutCode(P2d(0.5, 0.5), w), 0);
  EXPECT_EQ(OutCode(P2d(-1, 2), w), 1 | 2);
  EXPECT_EQ(OutCode(P2d(2, -1), w), 4 | 8);
  P2d a(0.2, 0.2), b(0.8, 0.9);
  EXPECT_EQ(clipSegment(a, b, w), 1);  // trivial accept: unchanged
  EXPECT_EQ(a, P2d(0.2, 0.2));
  P2d c(-1, 2), d(-0.5, 5);
  EXPECT_EQ(clipSegment(c, d, w), 0);  // trivial reject
  P2d e(-1, 0.5), f(2, 0.5);           // needs two clips
  EXPECT_EQ(clipSegment(e, f, w), 1);
  EXPECT_EQ(e, P2d(0, 0.5));
  EXPECT_EQ(f, P2d(1, 0.5));
}

TEST(WindowToViewport, MapsCornersToCornersAndMatchedViewportsKeepTheAspect) {
  const RealRect window{-3, 5, -1, 3}, viewport{100, 500, 50, 250};
  const WindowToViewport m(window, viewport);
  EXPECT_TRUE(m.Map(P2d(-3, -1)).IsNear(P2d(100, 50), 1e-12));
  EXPECT_TRUE(m.Map(P2d(5, 3)).IsNear(P2d(500, 250), 1e-12));
  EXPECT_TRUE(m.Unmap(m.Map(P2d(1.5, 2))).IsNear(P2d(1.5, 2), 1e-12));
  for (int w : {640, 300, 1000})
    for (int h : {480, 900, 100}) {
      const RealRect v = MatchedViewport(window.Aspect(), w, h);
      EXPECT_NEAR(v.Aspect(), window.Aspect(), 1e-12);
      EXPECT_LE(v.Width(), w + 1e-9);
      EXPECT_LE(v.Height(), h + 1e-9);
      EXPECT_TRUE(std::fabs(v.Width() - w) < 1e-9 || std::fabs(v.Height() - h) < 1e-9);  // the largest
    }
  const RealRect e = Extent({P2d(1, 2), P2d(-3, 5), P2d(4, -1)});
  EXPECT_EQ(e.l, -3);
  EXPECT_EQ(e.r, 4);
  EXPECT_EQ(e.b, -1);
  EXPECT_EQ(e.t, 5);
  const RealRect z = ZoomPan(window, 2, 1, 0);
  EXPECT_DOUBLE_EQ(z.Width(), 4);
  EXPECT_DOUBLE_EQ(0.5 * (z.l + z.r), 2);
  EXPECT_THROW(Extent({}), Error);
}

// The window [-10, 10]² on the viewport [0, 200]² (10 pixels a unit) of a 640 × 480 canvas.
Canvas SquareCanvas() {
  Canvas canvas(640, 480);
  canvas.setWindow(-10, 10, -10, 10);
  canvas.setViewport(0, 200, 0, 200);
  return canvas;
}

TEST(Canvas, TurtleAndClippedLinesLandInTheViewport) {
  Frame frame;
  ScopedFrame scope(frame);
  Canvas canvas = SquareCanvas();
  canvas.moveTo(0, 0);
  canvas.turnTo(0);
  canvas.forward(5, true);   // to (5, 0)
  canvas.turn(90);
  canvas.forward(20, true);  // to (5, 20), clipped at y = 10
  EXPECT_TRUE(canvas.getCP().IsNear(P2d(5, 20), 1e-12));
  ASSERT_EQ(frame.Size(), 1u);  // one continued polyline
  const auto& line = std::get<Polyline>(frame.items[0]);
  ASSERT_EQ(line.points.size(), 3u);
  EXPECT_TRUE(line.points[0].XY().IsNear(P2d(100, 100), 1e-9));
  EXPECT_TRUE(line.points[2].XY().IsNear(P2d(150, 200), 1e-9));  // (5, 10) in the viewport
  canvas.moveRel(-5, -40);  // (0, -20): outside
  canvas.lineRel(0, -5);    // entirely outside: nothing drawn
  EXPECT_EQ(frame.Size(), 1u);
}

// A turtle turned to an infinite heading has nowhere to go: its step is a gap, and the line it was
// drawing is not continued with a point that is not finite (found by the L-system fuzzer: a turn
// angle of 1e308 twice).
TEST(Canvas, AStepToAPointThatIsNotFiniteIsAGap) {
  Frame frame;
  ScopedFrame scope(frame);
  Canvas canvas = SquareCanvas();
  canvas.moveTo(0, 0);
  canvas.forward(5, true);
  canvas.turn(1e308);
  canvas.turn(1e308);  // the heading is infinite
  canvas.forward(5, true);
  canvas.lineTo(std::numeric_limits<Real>::quiet_NaN(), 1);
  ASSERT_EQ(frame.Size(), 1u);
  const auto& line = std::get<Polyline>(frame.items[0]);
  ASSERT_EQ(line.points.size(), 2u);
  for (const P3d& p : line.points) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << p.x << " " << p.y;
  canvas.turnTo(0);
  canvas.moveTo(0, 0);
  canvas.forward(5, true);  // a new line after the gap
  EXPECT_EQ(frame.Size(), 2u);
}

// The Koch generator of the handbook, to compare with the L-system.
class Koch : public KochFractal {
 public:
  void Generator() override {
    const std::vector<P2d> q = Points();
    O2d::Def(NoColor, static_cast<int>((q.size() - 1) * 4 + 1));
    for (std::size_t i = 0, j = 0; i + 1 < q.size(); ++i, j += 4) {
      V2d v(q[i], q[i + 1]);
      v /= 3;
      pPoints[j] = q[i];
      pPoints[j + 1] = q[i] + v;
      pPoints[j + 3] = pPoints[j + 1] + v;
      v.Rotate(60);
      pPoints[j + 2] = pPoints[j + 1] + v;
    }
    pPoints[Size() - 1] = q.back();
    IncreaseStep();
  }
};

TEST(LSystem, KochRulesGiveTheKochFractalsPoints) {
  for (int generations = 0; generations <= 5; ++generations) {
    Frame frame;
    ScopedFrame scope(frame);
    Canvas canvas(640, 480);
    canvas.setWindow(-10, 630, -10, 470);  // nothing near the border: no clipping
    canvas.setViewport(-10, 630, -10, 470);
    canvas.moveTo(0, 0);
    canvas.turnTo(0);
    LSystem koch("F", 60);
    koch.AddRule('F', "F-F++F-F");
    TurtleOptions options;
    options.step = 300 / std::pow(3.0, generations);
    koch.Draw(canvas, generations, options);
    Koch fractal;
    const P2d ends[2] = {P2d(0, 0), P2d(300, 0)};
    fractal.Def(2, ends);
    for (int g = 0; g < generations; ++g) fractal.Generator();
    ASSERT_EQ(frame.Size(), 1u);
    const auto& points = std::get<Polyline>(frame.items[0]).points;
    ASSERT_EQ(static_cast<int>(points.size()), fractal.Size()) << generations;
    for (int i = 0; i < fractal.Size(); ++i) ASSERT_TRUE(points[i].XY().IsNear(fractal.GetPoint(i), 1e-9)) << i;
  }
}

// Points gives the very lines Draw draws (here unclipped, window = viewport), also for a random
// plant when the random numbers restart from the same seed: the lecture's automatic window.
TEST(LSystem, PointsAreTheEndsOfTheLinesDrawDraws) {
  LSystem bush("F", 22);
  bush.AddRule('F', "FF-[-F+F+F]+[+F-F-F]");
  TurtleOptions options;
  options.step = 2;
  options.angle_jitter = 10;
  options.length_jitter = 0.3;
  RandNum random(-1, 1);
  random.Seed(11);
  const std::vector<P2d> points = bush.Points(P2d(300, 5), 90, 3, options, &random);
  Frame frame;
  ScopedFrame scope(frame);
  Canvas canvas(640, 480);
  canvas.setWindow(-1000, 1000, -1000, 1000);
  canvas.setViewport(-1000, 1000, -1000, 1000);
  canvas.moveTo(300, 5);
  canvas.turnTo(90);
  random.Seed(11);
  bush.Draw(canvas, 3, options, &random);
  std::vector<P2d> drawn;
  for (const auto& item : frame.items)
    if (const auto* l = std::get_if<Polyline>(&item))
      for (std::size_t i = 0; i + 1 < l->points.size(); ++i) {
        drawn.push_back(l->points[i].XY());
        drawn.push_back(l->points[i + 1].XY());
      }
  ASSERT_EQ(drawn.size(), points.size());
  EXPECT_EQ(points.size(), 2 * 8u * 8u * 8u);  // F → 8 F, three times
  for (std::size_t i = 0; i < points.size(); ++i) ASSERT_TRUE(drawn[i].IsNear(points[i], 1e-9)) << i;
  const RealRect e = Extent(points);
  EXPECT_NEAR(e.b, 5, 1e-12);  // the bush grows up from its root
}

TEST(LSystem, BadInputIsAnError) {
  LSystem unbalanced("F", 22);
  unbalanced.AddRule('F', "FF-[-F+F+F]+[+F-F-F");
  EXPECT_THROW(unbalanced.Produce(2), Error);
  LSystem unknown("F", 22);
  unknown.AddRule('F', "F+Q");
  try {
    unknown.Produce(1);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown symbol 'Q'"), std::string::npos);
  }
  LSystem huge("F", 90);
  huge.AddRule('F', "FFFFFFFFFF");
  EXPECT_THROW(huge.Produce(9), Error);
  EXPECT_THROW(huge.AddRule('[', "F"), Error);
  LSystem bush("F", 22);
  bush.AddRule('F', "FF-[-F+F+F]+[+F-F-F]");
  EXPECT_EQ(bush.Produce(1), "FF-[-F+F+F]+[+F-F-F]");
  EXPECT_EQ(bush.Produce(2).size(), 8 * 20 + 12u);  // the 8 F of the rule become 20 symbols each
}

}  // namespace
}  // namespace og

namespace og {
namespace {

TEST(Canvas, AFlippedWindowDrawsUpsideDown) {
  Frame frame;
  ScopedFrame scope(frame);
  Canvas canvas(100, 100);
  canvas.setWindow(0, 10, 10, 0);  // y downwards
  canvas.setViewport(0, 100, 0, 100);
  canvas.moveTo(1, 1);
  canvas.lineTo(2, 2);
  ASSERT_EQ(frame.Size(), 1u);
  const auto& p = std::get<Polyline>(frame.items[0]).points;
  EXPECT_TRUE(p[0].XY().IsNear(P2d(10, 90), 1e-12));
  EXPECT_TRUE(p[1].XY().IsNear(P2d(20, 80), 1e-12));
}

}  // namespace
}  // namespace og
