#include "og/render/gl_renderer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>
#include <string>
#include <type_traits>

#include "og/core/error.h"
#include "og/render/cpu_renderer.h"
#include "og/render/headless_gl.h"
#include "og/render/image.h"
#include "renderer_targets.h"

namespace og {
namespace {

constexpr int kWidth = 320, kHeight = 240;
constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

Frame WhiteFrame2d() {
  Frame frame;
  frame.view.kind = View::TwoD;  // window [-12, 12] × [-10, 10]: 12 px a unit at 320 × 240
  frame.background = PureWhite;
  return frame;
}

Style Colored(const Color& c, float weight = 1) {
  Style s;
  s.color = c;
  s.weight = weight;
  return s;
}

CircleArc Disc(P2d center, Real radius, const Color& c) {
  CircleArc disc;
  disc.center = center;
  disc.radius = radius;
  disc.filled = true;
  disc.style = Colored(c);
  return disc;
}

Polyline Line(std::vector<P3d> points, const Color& c, float weight) { return {std::move(points), false, Colored(c, weight)}; }

int Luminance(const std::array<std::uint8_t, 4>& p) { return (p[0] + p[1] + p[2]) / 3; }
bool IsWhite(const std::array<std::uint8_t, 4>& p) { return p[0] > 245 && p[1] > 245 && p[2] > 245; }
bool IsDark(const std::array<std::uint8_t, 4>& p) { return Luminance(p) < 100; }
bool IsRed(const std::array<std::uint8_t, 4>& p) { return p[0] > 200 && p[1] < 60 && p[2] < 60; }
bool IsBlue(const std::array<std::uint8_t, 4>& p) { return p[2] > 200 && p[0] < 60 && p[1] < 60; }

P3d PixelOf(const Frame& frame, const P3d& world, int w = kWidth, int h = kHeight) {
  return frame.view.ToPixel(world, w, h);
}
std::array<std::uint8_t, 4> At(const Image& image, const P3d& pixel) {
  return image.Pixel(static_cast<int>(std::floor(pixel.x)), static_cast<int>(std::floor(pixel.y)));
}

// Whether a pixel within one pixel of `pixel` satisfies the predicate (for probes on thin lines,
// whose exact pixel depends on the tessellation).
bool AnyNear(const Image& image, const P3d& pixel, bool (*predicate)(const std::array<std::uint8_t, 4>&)) {
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (predicate(At(image, {pixel.x + dx, pixel.y + dy, 0}))) return true;
  return false;
}

int CountIf(const Image& image, bool (*predicate)(const std::array<std::uint8_t, 4>&)) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += predicate(image.Pixel(x, y));
  return n;
}

// Set OG_RENDER_PNG_DIR to look at what the tests draw.
void Dump(const Image& image, const char* name) {
  if (const char* dir = std::getenv("OG_RENDER_PNG_DIR")) WritePng(image, std::string(dir) + "/" + name + ".png");
}

class GlRendererTest : public ::testing::Test {
 protected:
  HeadlessGl gl_{kWidth, kHeight};
};

// The facts below hold for both renderers: OpenGL, and the CPU rasteriser that follows its rules.
template <class Target>
class RendererTest : public ::testing::Test {
 protected:
  Target target_;
};
using Targets = RendererTargets<kWidth, kHeight>;
TYPED_TEST_SUITE(RendererTest, Targets, TargetNames);

// Darkness summed down one column is the line's thickness in pixels; its centroid is where it is.
struct ColumnInk {
  double thickness = 0, centre = 0;
};
ColumnInk MeasureColumn(const Image& image, int x) {
  ColumnInk ink;
  for (int y = 0; y < image.height; ++y) {
    const double darkness = 1 - Luminance(image.Pixel(x, y)) / 255.0;
    ink.thickness += darkness;
    ink.centre += darkness * (y + 0.5);
  }
  if (ink.thickness > 0) ink.centre /= ink.thickness;
  return ink;
}

TYPED_TEST(RendererTest, ThickLineHasItsWeightInReferencePixels) {
  for (const int height : {240, 720}) {
    const int width = height * 4 / 3;
    this->target_.Resize(width, height);
    Frame frame = WhiteFrame2d();
    frame.view.window = {-12, 12, -9.3, 10.7};  // the line's row is not a pixel boundary
    frame.Add(Line({{-10, 0, 0}, {10, 0, 0}}, Black, THICK));
    const Image image = this->target_.Render(frame);
    Dump(image, height == 240 ? "thick_line_240" : "thick_line_720");

    const P3d centre = PixelOf(frame, {0, 0, 0}, width, height);
    const int x = width / 2, row = static_cast<int>(centre.y);
    EXPECT_TRUE(IsDark(image.Pixel(x, row))) << "height " << height;
    EXPECT_TRUE(IsWhite(image.Pixel(x, row - 10)));
    EXPECT_TRUE(IsWhite(image.Pixel(x, row + 10)));
    const ColumnInk ink = MeasureColumn(image, x);
    EXPECT_NEAR(ink.thickness, THICK * height / 720, 1.0) << "height " << height;
    EXPECT_NEAR(ink.centre, centre.y, 0.5) << "height " << height;
  }
}

TYPED_TEST(RendererTest, LineEndsAreRoundCaps) {
  Frame frame = WhiteFrame2d();
  frame.Add(Line({{-5, 0, 0}, {5, 0, 0}}, Black, 60));  // 20 px wide at 240 px
  const Image image = this->target_.Render(frame);
  const P3d end = PixelOf(frame, {5, 0, 0});
  EXPECT_TRUE(IsDark(At(image, {end.x + 7, end.y, 0})));       // the cap reaches 10 px beyond the end
  EXPECT_TRUE(IsWhite(At(image, {end.x + 8, end.y - 8, 0})));  // but is round: its corner stays white
  EXPECT_TRUE(IsDark(At(image, {end.x - 2, end.y - 8, 0})));   // while the body is square
}

TEST(GlRendererEdgeTest, LineEdgesAreSmoothEvenWithoutMultisampling) {
  for (const int samples : {1, 4}) {
    HeadlessGl gl(kWidth, kHeight, samples);
    Frame frame = WhiteFrame2d();
    frame.Add(Line({{-10, -3, 0}, {10, 3.37, 0}}, Black, THICK));  // a slope without a short period
    const Image image = gl.Render(frame);
    std::set<int> levels;  // grey levels along the edges: 4 samples alone give only 5
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) levels.insert(Luminance(image.Pixel(x, y)));
    EXPECT_GT(levels.size(), 20u) << samples << " samples";
  }
}

TYPED_TEST(RendererTest, FilledDiscCoversItsArea) {
  Frame frame = WhiteFrame2d();
  frame.Add(Disc({0, 0}, 5, PureRed));
  const Image image = this->target_.Render(frame);
  Dump(image, "disc");
  const Real r = 5 * frame.view.PixelsPerUnit(kWidth, kHeight);
  EXPECT_NEAR(CountIf(image, [](const auto& p) { return p[0] > 200 && p[1] < 128; }), PI * r * r, 0.05 * PI * r * r);
  EXPECT_TRUE(IsRed(At(image, PixelOf(frame, {0, 0, 0}))));
  EXPECT_TRUE(IsWhite(At(image, PixelOf(frame, {5.5, 0, 0}))));
}

TYPED_TEST(RendererTest, SectorAndArcOutline) {
  Frame frame = WhiteFrame2d();
  CircleArc sector = Disc({0, 0}, 8, PureRed);
  sector.start = 0;
  sector.sweep = PI / 2;  // the first quadrant only
  frame.Add(sector);
  CircleArc outline;
  outline.center = {0, 0};
  outline.radius = 6;
  outline.style = Colored(PureBlue, 6);
  frame.Add(outline);
  const Image image = this->target_.Render(frame);
  EXPECT_TRUE(IsRed(At(image, PixelOf(frame, {3, 3, 0}))));
  EXPECT_TRUE(IsWhite(At(image, PixelOf(frame, {-3, -3, 0}))));
  EXPECT_TRUE(AnyNear(image, PixelOf(frame, {-6, 0, 0}), IsBlue));  // full circle outline, also outside the sector
  EXPECT_TRUE(AnyNear(image, PixelOf(frame, {0, -6, 0}), IsBlue));
  EXPECT_FALSE(AnyNear(image, PixelOf(frame, {0, -6.5, 0}), IsBlue));  // 2 px wide, not more
}

TYPED_TEST(RendererTest, NonConvexPolygonWithHoleLeavesTheHoleWhite) {
  Frame frame = WhiteFrame2d();
  FilledPolygon polygon;
  // A "U" with a square hole in its base; the notch between the arms is concave.
  polygon.loops.push_back({{-8, -8, 0}, {8, -8, 0}, {8, 8, 0}, {4, 8, 0}, {4, -2, 0}, {-4, -2, 0}, {-4, 8, 0}, {-8, 8, 0}});
  polygon.loops.push_back({{-2, -6, 0}, {2, -6, 0}, {2, -4, 0}, {-2, -4, 0}});
  polygon.style = Colored(PureRed);
  frame.Add(polygon);
  const Image image = this->target_.Render(frame);
  Dump(image, "polygon");
  EXPECT_TRUE(IsWhite(At(image, PixelOf(frame, {0, -5, 0}))));  // the hole
  EXPECT_TRUE(IsWhite(At(image, PixelOf(frame, {0, 4, 0}))));   // the notch
  EXPECT_TRUE(IsRed(At(image, PixelOf(frame, {-6, 5, 0}))));    // left arm
  EXPECT_TRUE(IsRed(At(image, PixelOf(frame, {6, 5, 0}))));     // right arm
  EXPECT_TRUE(IsRed(At(image, PixelOf(frame, {-5, -5, 0}))));   // base beside the hole
}

TYPED_TEST(RendererTest, LaterItemsCoverEarlierOnesAcrossBatches) {
  const P3d overlap{0, 0, 0};
  {
    Frame frame = WhiteFrame2d();
    frame.Add(Disc({-2, 0}, 4, PureRed));
    frame.Add(Disc({2, 0}, 4, PureBlue));
    const Image image = this->target_.Render(frame);
    Dump(image, "discs");
    EXPECT_TRUE(IsBlue(At(image, PixelOf(frame, overlap))));
  }
  {  // a line (segment batch) after a disc (triangle batch), and the other way round
    Frame frame = WhiteFrame2d();
    frame.Add(Disc({0, 0}, 4, PureRed));
    frame.Add(Line({{-6, 0, 0}, {6, 0, 0}}, PureBlue, 30));
    EXPECT_TRUE(IsBlue(At(this->target_.Render(frame), PixelOf(frame, overlap))));
    std::swap(frame.items[0], frame.items[1]);
    EXPECT_TRUE(IsRed(At(this->target_.Render(frame), PixelOf(frame, overlap))));
  }
}

TYPED_TEST(RendererTest, TranslucentColoursBlendInFrameOrder) {
  Frame frame = WhiteFrame2d();
  frame.Add(Disc({0, 0}, 4, PureRed));
  Color half_blue = PureBlue;
  half_blue.a = 0.5f;
  frame.Add(Disc({0, 0}, 2, half_blue));
  frame.Add(Line({{-6, -3, 0}, {6, -3, 0}}, half_blue, 30));
  frame.Add(Disc({0, -3}, 1, PureRed));  // opaque, after the translucent line: stays pure red
  const Image image = this->target_.Render(frame);
  Dump(image, "translucent");
  const auto mixed = At(image, PixelOf(frame, {0, 0.5, 0}));
  EXPECT_NEAR(mixed[0], 128, 12);
  EXPECT_NEAR(mixed[2], 128, 12);
  const auto on_white = At(image, PixelOf(frame, {5, -3, 0}));
  EXPECT_NEAR(on_white[0], 128, 12);
  EXPECT_NEAR(on_white[2], 255, 4);
  EXPECT_TRUE(IsRed(At(image, PixelOf(frame, {0, -3, 0}))));
  // Joins of a translucent polyline are blended once, not twice.
  Frame zigzag = WhiteFrame2d();
  zigzag.Add(Line({{-6, 0, 0}, {0, 0, 0}, {0, 6, 0}}, half_blue, 30));
  const Image z = this->target_.Render(zigzag);
  EXPECT_EQ(int{At(z, PixelOf(zigzag, {0, 0, 0}))[0]}, int{At(z, PixelOf(zigzag, {-3, 0, 0}))[0]});
}

// An opaque line drawn over a translucent area (a picture with see-through parts, say) blends its
// antialiased edges over the area, not over what lies beneath it: opaque items are drawn first,
// and the area then failed the depth test under the line, whose edges showed as light seams.
TYPED_TEST(RendererTest, OpaqueLineOverATranslucentAreaBlendsOverTheArea) {
  Frame frame = WhiteFrame2d();
  Color half_red = PureRed;
  half_red.a = 0.5f;
  frame.Add(FilledPolygon{{{{-6, -6, 0}, {6, -6, 0}, {6, 6, 0}, {-6, 6, 0}}}, Colored(half_red)});
  frame.Add(Line({{0, -4, 0}, {0, 4, 0}}, Black, 3));  // at x = 160.0, one pixel wide: two half columns
  const Image image = this->target_.Render(frame);
  Dump(image, "line_over_translucent");
  const int y = static_cast<int>(PixelOf(frame, {0, 1, 0}).y);
  const auto area = image.Pixel(150, y);
  EXPECT_NEAR(area[0], 255, 4);
  EXPECT_NEAR(area[1], 128, 12);
  for (const int x : {159, 160}) {
    const auto p = image.Pixel(x, y);
    EXPECT_NEAR(p[0], 128, 16) << "column " << x;  // half black over the half red
    EXPECT_NEAR(p[1], 64, 16) << "column " << x;
  }
}

TYPED_TEST(RendererTest, GreekTextDrawsInkAtItsAnchor) {
  Frame frame = WhiteFrame2d();
  Text text;
  text.position = {0, 0, 0};
  text.text = "γ";
  text.size = 90;  // 30 px at 240 px
  frame.Add(text);
  const Image image = this->target_.Render(frame);
  Dump(image, "gamma");
  const P3d anchor = PixelOf(frame, {0, 0, 0});
  int near = 0, far = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (!IsDark(image.Pixel(x, y))) continue;
      const bool is_near = x >= anchor.x - 2 && x <= anchor.x + 30 && y >= anchor.y - 30 && y <= anchor.y + 15;
      (is_near ? near : far) += 1;
    }
  EXPECT_GT(near, 20);
  EXPECT_EQ(far, 0);
}

TYPED_TEST(RendererTest, AlignedTextAndSymbols) {
  Frame frame = WhiteFrame2d();
  Text text;
  text.position = {0, 0, 0};
  text.text = "αβ 30°";
  text.size = 60;
  text.align = TextAlign::Right;
  frame.Add(text);
  const Image image = this->target_.Render(frame);
  Dump(image, "text_right");
  const P3d anchor = PixelOf(frame, {0, 0, 0});
  int left = 0, right = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      if (IsDark(image.Pixel(x, y))) (x < anchor.x ? left : right) += 1;
  EXPECT_GT(left, 50);
  EXPECT_EQ(right, 0);
}

Frame Frame3d() {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = {0, -30, 0};
  frame.view.camera.target = {0, 0, 0};
  frame.view.camera.up = {0, 0, 1};
  frame.light = {1, -0.3, 0};
  return frame;
}

Mesh Triangle(P3d a, P3d b, P3d c, const Color& color) {
  Mesh mesh;
  mesh.vertices = {a, b, c};
  mesh.indices = {0, 1, 2};
  mesh.style = Colored(color);
  return mesh;
}

TYPED_TEST(RendererTest, MeshFacingTheLightIsBrighter) {
  Frame frame = Frame3d();
  const Color grey{0.8f, 0.8f, 0.8f};
  // Both face the camera; the left one is turned toward the light (+x), the right one away.
  frame.Add(Triangle({-7, -2, -3}, {-3, 2, -3}, {-5, 0, 3}, grey));
  frame.Add(Triangle({3, 2, -3}, {7, -2, -3}, {5, 0, 3}, grey));
  const Image image = this->target_.Render(frame);
  Dump(image, "mesh");
  const int lit = Luminance(At(image, PixelOf(frame, {-5, 0, -1})));
  const int unlit = Luminance(At(image, PixelOf(frame, {5, 0, -1})));
  EXPECT_GT(lit, unlit + 80);
  EXPECT_NEAR(unlit, 0.8 * 0.3 * 255, 10);  // ambient only
}

// A thick line lying in a plane that recedes steeply from the eye shows at its whole width: the
// plane's depth changes by more across the line than the line's offset, so without the
// slope-scaled offset of the triangles its lower half (where the plane comes nearer) was hidden.
// A line a clear distance behind the plane stays hidden.
TYPED_TEST(RendererTest, ThickLineInASteepPlaneShowsItsWholeWidth) {
  Frame frame = Frame3d();
  Mesh plane;  // y = 3 z: seen from (0, -30, 0), its depth grows 3 units a unit up the picture
  plane.vertices = {{-8, -6, -2}, {8, -6, -2}, {8, 6, 2}, {-8, 6, 2}};
  plane.indices = {0, 1, 2, 0, 2, 3};
  plane.style = Colored(Color{0.9f, 0.9f, 0.9f});
  frame.Add(plane);
  Polyline on = Line({{-5, 0, 0}, {5, 0, 0}}, Black, 12);  // 4 pixels wide at 240 rows
  on.style.offset = 0.001f;
  frame.Add(on);
  frame.Add(Line({{-5, 3.6, 0.2}, {5, 3.6, 0.2}}, PureRed, 12));  // 3 units behind the plane
  const Image image = this->target_.Render(frame);
  Dump(image, "line_in_steep_plane");
  const P3d centre = PixelOf(frame, {2, 0, 0});
  int dark = 0, red = 0;
  for (int y = 0; y < kHeight; ++y) {
    const auto p = image.Pixel(static_cast<int>(centre.x), y);
    dark += Luminance(p) < 40;  // the line; the plane, lit from aside, is brighter
    red += p[0] > 120 && p[1] < 100;
  }
  EXPECT_GE(dark, 4);
  EXPECT_LE(dark, 5);
  EXPECT_EQ(red, 0);
}

TYPED_TEST(RendererTest, DepthHidesFartherSurfacesButNotItemsOnTop) {
  Frame frame = Frame3d();
  frame.Add(Triangle({-4, -5, -4}, {4, -5, -4}, {0, -5, 4}, PureRed));  // near
  frame.Add(Triangle({-6, 5, -6}, {6, 5, -6}, {0, 5, 6}, PureBlue));    // far, drawn later
  Polyline on_top = Line({{-8, 10, 0}, {8, 10, 0}}, PureGreen, 20);      // behind both, but on top
  on_top.style.zbuffer = false;
  frame.Add(on_top);
  const Image image = this->target_.Render(frame);
  Dump(image, "depth");
  const auto centre = At(image, PixelOf(frame, {0, -5, -1}));
  EXPECT_GT(centre[0], 50);  // the red triangle, shaded
  EXPECT_LT(centre[2], 30);
  const auto line = At(image, PixelOf(frame, {0, 10, 0}));
  EXPECT_GT(line[1], 200);
  EXPECT_LT(line[0], 30);
}

TYPED_TEST(RendererTest, ADenseThickChainInSpaceHasNoLightSpecksAtItsJoints) {
  Frame frame = Frame3d();
  // An ellipse turned out of the image plane, so neighbouring segments lie at different depths.
  std::vector<P3d> points;
  const int n = 3000;
  for (int i = 0; i <= n; ++i) {
    const Real t = 2 * PI * i / n;
    points.emplace_back(8 * std::cos(t), 6 * std::sin(t), 5 * std::sin(t));
  }
  frame.Add(Line(points, PureRed, 10));  // 3.3 pixels wide at 240 pixels height
  const Image image = this->target_.Render(frame);
  Dump(image, "dense_chain");
  int probes = 0, light = 0;
  for (int i = 0; i < n; i += 7, ++probes) {
    const auto pixel = At(image, PixelOf(frame, points[static_cast<std::size_t>(i)]));
    if (!IsRed(pixel)) ++light;
  }
  EXPECT_EQ(light, 0) << "of " << probes << " pixels on the centre line";
}

// Darkness summed along one row: a line's width in pixels where it crosses the row.
double RowInk(const Image& image, int y) {
  double ink = 0;
  for (int x = 0; x < image.width; ++x) ink += 1 - Luminance(image.Pixel(x, y)) / 255.0;
  return ink;
}

// A line in space one pixel wide on the boundary of two pixel columns covers each by half: both
// are half grey, as an exact antialiasing (the vector files' stroke) paints them. The cores that
// write depth are the pixels a line covers wholly; those covered by half or more were painted
// solid, the line a pixel wider than it is.
TYPED_TEST(RendererTest, LineInSpaceOnAPixelBoundaryIsAntialiasedExactly) {
  Frame frame = Frame3d();
  frame.Add(Line({{0, 0, -8}, {0, 0, 8}}, Black, 3));  // through the target: at x = 160.0, 1 px wide
  const Image image = this->target_.Render(frame);
  Dump(image, "line_on_pixel_boundary");
  const int y = kHeight / 2 + 20;
  EXPECT_NEAR(RowInk(image, y), 1.0, 0.1);
  EXPECT_NEAR(1 - Luminance(image.Pixel(159, y)) / 255.0, 0.5, 0.1);
  EXPECT_NEAR(1 - Luminance(image.Pixel(160, y)) / 255.0, 0.5, 0.1);
}

// A line traced with a fine step (dozens of points a pixel, as a curvature line to 1e-8 is) is as
// wide as the same line of two points: each segment blended its rim once more over the others,
// at depths a float cannot tell apart, until the line was solid.
TYPED_TEST(RendererTest, FinelyTracedLineInSpaceIsAsWideAsTheLineItTraces) {
  const P3d a(-8, 0, -6), b(8, 4, 5);
  Frame coarse = Frame3d(), fine = Frame3d();
  coarse.Add(Line({a, b}, Black, 3));
  std::vector<P3d> points;
  for (int i = 0; i <= 20000; ++i) points.push_back(a + (b - a) * (i / 20000.0));
  fine.Add(Line(points, Black, 3));
  const Image coarse_image = this->target_.Render(coarse), fine_image = this->target_.Render(fine);
  Dump(fine_image, "finely_traced_line");
  const int top = static_cast<int>(PixelOf(coarse, b).y), bottom = static_cast<int>(PixelOf(coarse, a).y);
  ASSERT_GT(bottom - top, 100);
  for (int y = top + 10; y < bottom - 10; y += 15) {
    const double expected = RowInk(coarse_image, y);
    EXPECT_GT(expected, 0.5) << "row " << y;
    EXPECT_NEAR(RowInk(fine_image, y), expected, 0.15 * expected) << "row " << y;
  }
}

// A surface seen at a grazing angle whose smooth normals lean away from the eye on the side that
// is seen (near a wave's crest, or an outline) is lit on that side: the side is the face's, not
// the interpolated normal's, which turned round lit the top of the floor from beneath.
TYPED_TEST(RendererTest, SmoothNormalsLeaningAwayFromTheEyeLightTheSideSeen) {
  Frame frame = Frame3d();
  frame.light = {0, -0.3, 1};
  Mesh floor;  // z = -2, seen from above
  floor.vertices = {{-8, -10, -2}, {8, -10, -2}, {8, 20, -2}, {-8, 20, -2}};
  const V3d leaning = V3d(0, 0.5, 1).Normalized();  // on the side seen, but away from the eye
  floor.normals = {leaning, leaning, leaning, leaning};
  floor.indices = {0, 1, 2, 0, 2, 3};
  const float grey = 0.8f;
  floor.style = Colored(Color{grey, grey, grey});
  frame.Add(floor);
  const Image image = this->target_.Render(frame);
  Dump(image, "leaning_normals");
  const V3d l = V3d(0, -0.3, 1).Normalized();
  const double lit = grey * (0.3 + 0.7 * (leaning * l)) * 255;
  for (const Real y : {0.0, 5.0, 10.0}) {
    const P3d pixel = PixelOf(frame, {1, y, -2});
    EXPECT_NEAR(Luminance(At(image, pixel)), lit, 6) << "at y = " << y;
  }
}

// Darkness against `reference` summed down column x over rows [y0, y1]: a dark line's width in
// pixels times its strength there.
double ColumnInkAgainst(const Image& image, int x, int y0, int y1, double reference) {
  double ink = 0;
  for (int y = y0; y <= y1; ++y) ink += 1 - Luminance(image.Pixel(x, y)) / reference;
  return ink;
}

// A line thinner than a pixel lying on a translucent surface (in front of it by its offset) is
// painted over the surface at full strength, the surface's tint around it, as the vector files
// paint it; a line behind the surface stays dimmed by it. Such a line has no pixel it covers
// wholly or by half, so nothing of it wrote depth and the surface was blended over it.
TYPED_TEST(RendererTest, ThinLineOnATranslucentSurfaceIsPaintedOverIt) {
  Frame frame = Frame3d();
  frame.light = {0, -1, 0};  // toward the eye: the surface shows its own colour
  const float opacity = 0.7f;
  Mesh plane;  // y = 0, facing the eye
  plane.vertices = {{-8, 0, -6}, {8, 0, -6}, {8, 0, 6}, {-8, 0, 6}};
  plane.indices = {0, 1, 2, 0, 2, 3};
  plane.style = Colored(Color{0.9f, 0.9f, 0.9f, opacity});
  frame.Add(plane);
  Polyline on = Line({{-5, 0, 2}, {5, 0, 2}}, Black, 1);  // a third of a pixel wide
  on.style.offset = 0.001f;
  frame.Add(on);
  frame.Add(Line({{-5, 1, -2}, {5, 1, -2}}, Black, 1));  // a unit behind the surface
  const Image image = this->target_.Render(frame);
  Dump(image, "thin_line_on_translucent");
  const int x = static_cast<int>(PixelOf(frame, {1, 0, 0}).x);
  const double surface = (opacity * 0.9 + (1 - opacity)) * 255;  // over the white background
  const int on_y = static_cast<int>(PixelOf(frame, {1, 0, 2}).y), behind_y = static_cast<int>(PixelOf(frame, {1, 1, -2}).y);
  EXPECT_NEAR(ColumnInkAgainst(image, x, on_y - 3, on_y + 3, surface), 1.0 / 3, 0.06);
  EXPECT_NEAR(ColumnInkAgainst(image, x, behind_y - 3, behind_y + 3, surface), (1 - opacity) * 255 / surface / 3, 0.04);
  for (const int y : {on_y - 3, on_y + 3}) EXPECT_NEAR(Luminance(image.Pixel(x, y)), surface, 3) << "row " << y;
}

TYPED_TEST(RendererTest, NonFinitePointsAreSkipped) {
  Frame frame = WhiteFrame2d();
  frame.Add(Line({{-5, 0, 0}, {kNaN, 0, 0}, {5, 0, 0}}, Black, 10));  // both segments touch NaN
  frame.Add(Line({{1e300, 0, 0}, {0, 5, 0}}, Black, 10));              // beyond float range
  frame.Add(Disc({kNaN, 0}, 3, Black));
  FilledPolygon polygon;
  polygon.loops.push_back({{0, 0, 0}, {kNaN, 1, 0}, {1, 1, 0}});
  polygon.style = Colored(Black);
  frame.Add(polygon);
  Mesh mesh = Triangle({0, 0, 0}, {1, 0, 0}, {0, kNaN, 0}, Black);
  mesh.indices.push_back(7);  // out of range too
  frame.Add(mesh);
  Text text;
  text.position = {kNaN, 0, 0};
  text.text = "x";
  frame.Add(text);
  const Image image = this->target_.Render(frame);
  EXPECT_EQ(CountIf(image, IsWhite), kWidth * kHeight);

  frame.Add(Line({{-5, 5, 0}, {5, 5, 0}, {kNaN, kNaN, 0}}, Black, 10));  // the finite segment shows
  EXPECT_TRUE(IsDark(At(this->target_.Render(frame), PixelOf(frame, {0, 5, 0}))));
}

TYPED_TEST(RendererTest, BrokenCameraShowsOnlyTheBackground) {
  Frame frame = Frame3d();
  frame.background = PureWhite;
  frame.Add(Triangle({-4, 0, -4}, {4, 0, -4}, {0, 0, 4}, Black));
  frame.view.camera.ortho = true;
  frame.view.camera.ortho_height = 0;  // an infinite scale
  EXPECT_EQ(CountIf(this->target_.Render(frame), IsWhite), kWidth * kHeight);
  frame.view.camera.ortho = false;
  frame.view.camera.eye = frame.view.camera.target;  // the view itself refuses this one
  EXPECT_THROW(this->target_.Draw(frame), Error);
  frame.view.camera.eye = {0, -30, 0};
  EXPECT_LT(CountIf(this->target_.Render(frame), IsWhite), kWidth * kHeight);  // and the renderer carries on
}

TEST(HeadlessGlTest, InvalidSizesThrow) {
  try {
    HeadlessGl gl(0, 0);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "HeadlessGl: image size 0x0 is invalid");
  }
  EXPECT_THROW(HeadlessGl(-5, 10), Error);
  EXPECT_THROW(HeadlessGl(16385, 10), Error);
  HeadlessGl gl(8, 8);
  EXPECT_THROW(gl.Resize(8, 0), Error);
  EXPECT_EQ(gl.Width(), 8);
  const Image image = gl.Render(WhiteFrame2d());
  EXPECT_EQ(image.width, 8);
  EXPECT_EQ(CountIf(image, IsWhite), 64);
}

TEST(HeadlessGlTest, ReadBackPutsTheTopRowFirst) {
  HeadlessGl gl(64, 48);
  Frame frame = WhiteFrame2d();
  frame.Add(Disc({0, 9}, 2, PureRed));  // near the top of the window
  const Image image = gl.Render(frame);
  EXPECT_TRUE(IsRed(At(image, PixelOf(frame, {0, 9, 0}, 64, 48))));
  EXPECT_LT(PixelOf(frame, {0, 9, 0}, 64, 48).y, 10);
}

TEST(GlRendererContextTest, NeedsACurrentContext) { EXPECT_THROW(GlRenderer(), Error); }

Frame ManyPolylines(int count) {
  Frame frame = WhiteFrame2d();
  for (int i = 0; i < count; ++i) {
    std::vector<P3d> points;
    for (int k = 0; k <= 20; ++k) points.emplace_back(-11 + k * 1.1, -9 + 18.0 * i / count + 0.3 * std::sin(k + i), 0);
    frame.Add(Line(std::move(points), Black, 1));
  }
  return frame;
}

TEST_F(GlRendererTest, ThousandPolylinesOfOneStyleTakeOneDrawCall) {
  gl_.Draw(ManyPolylines(1000));
  EXPECT_LE(gl_.LastStats().draw_calls, 2);
  EXPECT_EQ(gl_.LastStats().vertices, 1000 * 20 * 4);
}

TEST_F(GlRendererTest, MixedItemsStillTakeFewDrawCalls) {
  Frame frame = ManyPolylines(300);
  for (int i = 0; i < 300; ++i) {
    frame.items.emplace_back(Disc({-10 + i * 0.06, 0}, 0.3, PureRed));  // in place: moving the variant in, GCC 12 warns falsely (-Wmaybe-uninitialized)
    Text label;
    label.position = {-10 + i * 0.06, 1, 0};
    label.text = "P";
    label.text += std::to_string(i);
    frame.Add(label);
  }
  gl_.Draw(frame);
  EXPECT_LE(gl_.LastStats().draw_calls, 3);  // segments, triangles, glyphs
}

TEST(GlRendererTimingTest, ThousandPolylinesAt720p) {
  HeadlessGl gl(1280, 720);
  const Frame frame = ManyPolylines(1000);
  gl.Render(frame);  // warm up: shaders, buffers, atlas
  constexpr int kFrames = 10;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kFrames; ++i) gl.Render(frame);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / kFrames;
  RecordProperty("ms_per_frame", std::to_string(ms));
  std::printf("Draw + ReadBack of 1000 polylines (20 segments each) at 1280x720: %.1f ms, %d draw calls\n", ms,
              gl.LastStats().draw_calls);
  EXPECT_LT(ms, 1000);
}

}  // namespace
}  // namespace og
