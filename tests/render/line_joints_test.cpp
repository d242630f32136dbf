// The joints of polylines in the raster renderers (GL and CPU alike): neighbouring segments meet
// at the line halving the joint's angle and paint each pixel once, so that a polyline is drawn as
// the stroke of the whole path is, as the vector files draw it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <vector>

#include "og/render/cpu_renderer.h"
#include "og/render/headless_gl.h"
#include "og/render/image.h"
#include "renderer_targets.h"

namespace og {
namespace {

constexpr int kWidth = 320, kHeight = 240;

template <class Target>
class LineJointsTest : public ::testing::Test {
 protected:
  Target target_;
};
using Targets = RendererTargets<kWidth, kHeight>;
TYPED_TEST_SUITE(LineJointsTest, Targets, TargetNames);

Frame WhiteFrame2d() {
  Frame frame;
  frame.view.kind = View::TwoD;  // window [-12, 12] × [-10, 10] and a margin: 10.9 px a unit at 320 × 240
  frame.background = PureWhite;
  return frame;
}

Frame WhiteFrame3d() {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = {0, -30, 0};
  frame.view.camera.target = {0, 0, 0};
  frame.view.camera.up = {0, 0, 1};
  frame.background = PureWhite;
  return frame;
}

Polyline Line(std::vector<P3d> points, bool closed, float weight) {
  Style style;
  style.color = Black;
  style.weight = weight;
  return {std::move(points), closed, style};
}

// Black on white: how much of a pixel the ink covers, in levels (0 … 255).
int Darkness(const Image& image, int x, int y) {
  const auto p = image.Pixel(x, y);
  return 255 - (p[0] + p[1] + p[2]) / 3;
}

double Ink(const Image& image) {
  double ink = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) ink += Darkness(image, x, y) / 255.0;
  return ink;
}

// Set OG_RENDER_PNG_DIR to look at what the tests draw.
void Dump(const Image& image, const std::string& name) {
  if (const char* dir = std::getenv("OG_RENDER_PNG_DIR")) WritePng(image, std::string(dir) + "/" + name + ".png");
}

// The largest difference between two images, in levels, and where.
struct Difference {
  int levels = 0, x = 0, y = 0;
};
Difference MaxDifference(const Image& a, const Image& b) {
  Difference d;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const int levels = std::abs(Darkness(a, x, y) - Darkness(b, x, y));
      if (levels > d.levels) d = {levels, x, y};
    }
  return d;
}

std::vector<P3d> Subdivided(const P3d& a, const P3d& b, int pieces) {
  std::vector<P3d> points;
  for (int i = 0; i <= pieces; ++i) points.push_back(a + (b - a) * (static_cast<Real>(i) / pieces));
  return points;
}

TYPED_TEST(LineJointsTest, StraightLineOfManySegmentsIsTheLineOfOne) {
  for (const bool in_space : {false, true}) {
    Frame one = in_space ? WhiteFrame3d() : WhiteFrame2d(), many = one;
    // A slope without a short period, 4 px wide: every rim pixel partly covered somewhere.
    const P3d a = in_space ? P3d(-8, 0, -3) : P3d(-10, -3, 0), b = in_space ? P3d(8, 0, 3.37) : P3d(10, 3.37, 0);
    one.Add(Line({a, b}, false, 12));
    many.Add(Line(Subdivided(a, b, 100), false, 12));
    const Image one_image = this->target_.Render(one), many_image = this->target_.Render(many);
    Dump(many_image, in_space ? "joints_straight_3d" : "joints_straight_2d");
    const Difference d = MaxDifference(one_image, many_image);
    EXPECT_LE(d.levels, 1) << (in_space ? "in space" : "in the plane") << ", at pixel " << d.x << ", " << d.y;
    EXPECT_GT(Ink(one_image), 100);
  }
}

double DistanceToPolyline(const std::vector<P3d>& pixels, double x, double y) {
  double nearest = 1e300;
  for (std::size_t i = 0; i + 1 < pixels.size(); ++i) {
    const double ax = pixels[i].x, ay = pixels[i].y, dx = pixels[i + 1].x - ax, dy = pixels[i + 1].y - ay;
    const double t = std::clamp(((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    nearest = std::min(nearest, std::hypot(x - ax - t * dx, y - ay - t * dy));
  }
  return nearest;
}

// The darkest and the lightest a pixel is against what the renderers' coverage (an antialiased
// distance at the pixel centre, as for one segment) predicts for the stroke of the whole polyline
// (all points within `half_width` of it: round ends and joints), in levels, over the pixels of
// the box [x0, x1) × [y0, y1). Points are in pixels.
struct Excess {
  int darker = -255, lighter = -255, x = 0, y = 0;
};
Excess AgainstTheStroke(const Image& image, const std::vector<P3d>& pixels, double half_width, int x0, int x1, int y0, int y1) {
  Excess e;
  for (int y = std::max(y0, 0); y < std::min(y1, kHeight); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, kWidth); ++x) {
      const double d = DistanceToPolyline(pixels, x + 0.5, y + 0.5);
      const int predicted = static_cast<int>(std::lround(255 * std::clamp(half_width + 0.5 - d, 0.0, 1.0)));
      const int darker = Darkness(image, x, y) - predicted;
      if (darker > e.darker) e.darker = darker, e.x = x, e.y = y;
      e.lighter = std::max(e.lighter, -darker);
    }
  return e;
}

// A polygonal arc turning by 3° at each joint: its ink is the area of its stroke (its length
// times its width, and the two half discs of its ends; the mitered stroke's and the round-joined
// one's differ by 1e-5 px² a joint), and every pixel is as dark as the stroke's coverage.
TYPED_TEST(LineJointsTest, PolygonalArcHasTheInkOfItsStrokeAndNoDarkerRims) {
  for (const bool in_space : {false, true}) {
    SCOPED_TRACE(in_space ? "in space, facing the eye" : "in the plane");
    Frame frame = in_space ? WhiteFrame3d() : WhiteFrame2d();
    std::vector<P3d> points;
    const Real radius = 7;  // 76 px in the plane
    for (int degrees = 30; degrees <= 150; degrees += 3) {
      const Real c = radius * std::cos(degrees * PI / 180), s = radius * std::sin(degrees * PI / 180) - 4;
      points.push_back(in_space ? P3d(c, 0, s) : P3d(c, s, 0));
    }
    const float weight = 18;  // 6 px wide at 240 px height
    frame.Add(Line(points, false, weight));
    const Image image = this->target_.Render(frame);
    Dump(image, in_space ? "joints_arc_3d" : "joints_arc");

    std::vector<P3d> pixels;
    double length = 0;
    for (const P3d& p : points) {
      pixels.push_back(frame.view.ToPixel(p, kWidth, kHeight));
      if (pixels.size() > 1) length += (pixels.back() - pixels[pixels.size() - 2]).Length();
    }
    const double half_width = weight * kHeight / 720.0 / 2;
    const double area = length * 2 * half_width + PI * half_width * half_width;
    EXPECT_NEAR(Ink(image), area, 0.01 * area) << "stroke " << length << " px long, " << 2 * half_width << " px wide";

    // Where two segments blended their rims twice, a pixel was up to 64 levels darker.
    const Excess e = AgainstTheStroke(image, pixels, half_width, 0, kWidth, 0, kHeight);
    EXPECT_LE(e.darker, 2) << "levels darker than the stroke at pixel " << e.x << ", " << e.y;
    EXPECT_LE(e.lighter, 2);
  }
}

TYPED_TEST(LineJointsTest, CircleOfManyPointsIsCutAtEveryJointAndItsClosingOne) {
  Frame frame = WhiteFrame2d();
  std::vector<P3d> points;
  const Real radius = 8;  // 87 px
  const int n = 1000;
  for (int i = 0; i < n; ++i) points.emplace_back(radius * std::cos(2 * PI * i / n), radius * std::sin(2 * PI * i / n), 0);
  frame.Add(Line(points, true, 9));  // 3 px wide
  const Image image = this->target_.Render(frame);
  Dump(image, "joints_circle");
  const double pixels_a_unit = frame.view.ToPixel({1, 0, 0}, kWidth, kHeight).x - frame.view.ToPixel({0, 0, 0}, kWidth, kHeight).x;
  const double width = 9 * kHeight / 720.0, area = 2 * PI * radius * pixels_a_unit * width;
  EXPECT_NEAR(Ink(image), area, 0.01 * area);

  // Around the closing joint (at angle 0, the right of the circle).
  std::vector<P3d> pixels;
  for (int i = n - 40; i <= n + 40; ++i) pixels.push_back(frame.view.ToPixel(points[static_cast<std::size_t>(i % n)], kWidth, kHeight));
  const P3d closing = frame.view.ToPixel(points[0], kWidth, kHeight);
  const int cx = static_cast<int>(closing.x), cy = static_cast<int>(closing.y);
  const Excess e = AgainstTheStroke(image, pixels, width / 2, cx - 6, cx + 7, cy - 15, cy + 16);
  EXPECT_LE(e.darker, 2) << "levels darker than the stroke at pixel " << e.x << ", " << e.y;
  EXPECT_LE(e.lighter, 2);
}

// The ends of a chain and its sharp corners keep their round caps: a V turning by 120°.
TYPED_TEST(LineJointsTest, EndsAndSharpCornersKeepTheirRoundCaps) {
  Frame frame = WhiteFrame2d();
  // Down to the corner at -60°, and up again at 60°: a turn of 120°, the arms 60° apart.
  const Real s = std::sqrt(3.0);
  const P3d start(-3, 3 * s - 3, 0), corner(0, -3, 0), end(3, 3 * s - 3, 0);
  frame.Add(Line({start, corner, end}, false, 60));  // 20 px wide
  const Image image = this->target_.Render(frame);
  Dump(image, "joints_v");
  const auto dark = [&](const P3d& pixel) { return Darkness(image, static_cast<int>(pixel.x), static_cast<int>(pixel.y)) > 200; };
  const auto white = [&](const P3d& pixel) { return Darkness(image, static_cast<int>(pixel.x), static_cast<int>(pixel.y)) < 10; };
  const P3d c = frame.view.ToPixel(corner, kWidth, kHeight);
  // The corner points down (y grows downwards in pixels): the cap reaches 10 px below it, a
  // miter would reach 20 px.
  EXPECT_TRUE(dark({c.x, c.y + 8, 0}));
  EXPECT_TRUE(white({c.x, c.y + 12, 0}));
  for (const P3d& e : {start, end}) {
    const P3d p = frame.view.ToPixel(e, kWidth, kHeight), q = frame.view.ToPixel(corner, kWidth, kHeight);
    const V3d along = (p - q) / (p - q).Length(), across(-along.y, along.x, 0);
    EXPECT_TRUE(dark(p + 8 * along));                  // the cap reaches 10 px beyond the end
    EXPECT_TRUE(white(p + 8 * along + 8 * across));    // but is round: its corner stays white
    EXPECT_TRUE(white(p + 8 * along - 8 * across));
    EXPECT_TRUE(dark(p - 2 * along + 8 * across));     // while the body is square
  }
}

}  // namespace
}  // namespace og
