// Facts of the CPU rasteriser that can be stated exactly: sample coverage, the fill rule,
// blending arithmetic, clipping at the eye; and that OpenGL agrees where it should. (The facts
// shared with OpenGL run on both renderers in gl_renderer_test.cpp; every gallery scene is
// compared in tests/app/gallery_test.cpp.)
#include "og/render/cpu_renderer.h"

#include <gtest/gtest.h>

#include "../../src/render/cpu/rasteriser.h"
#include "og/core/error.h"
#include "og/render/headless_gl.h"

namespace og {
namespace {

constexpr int kWidth = 320, kHeight = 240;

Style Colored(const Color& c) {
  Style s;
  s.color = c;
  return s;
}

Frame WhiteFrame2d() {
  Frame frame;
  frame.view.kind = View::TwoD;
  frame.background = PureWhite;
  return frame;
}

// World x or y of a pixel coordinate (x right, y down) of the 2D view: the map is affine.
struct PixelToWorld {
  const Frame& frame;
  Real X(Real px) const {
    const P3d a = frame.view.ToPixel({0, 0, 0}, kWidth, kHeight), b = frame.view.ToPixel({1, 0, 0}, kWidth, kHeight);
    return (px - a.x) / (b.x - a.x);
  }
  Real Y(Real py) const {
    const P3d a = frame.view.ToPixel({0, 0, 0}, kWidth, kHeight), b = frame.view.ToPixel({0, 1, 0}, kWidth, kHeight);
    return (py - a.y) / (b.y - a.y);
  }
};

// Fills an axis-parallel rectangle given in pixel coordinates.
void AddPixelRect(Frame& frame, Real x0, Real y0, Real x1, Real y1, const Color& c) {
  const PixelToWorld w{frame};
  frame.AddPolygon({{w.X(x0), w.Y(y0), 0}, {w.X(x1), w.Y(y0), 0}, {w.X(x1), w.Y(y1), 0}, {w.X(x0), w.Y(y1), 0}}, Colored(c));
}

std::array<std::uint8_t, 4> Rgba(int r, int g, int b) {
  return {static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(b), 255};
}

TEST(CpuRendererTest, InvalidSizesThrowOneLine) {
  CpuRenderer cpu;
  const Frame frame = WhiteFrame2d();
  try {
    cpu.Render(frame, 0, 10);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "CpuRenderer: image size 0x10 is invalid");
  }
  EXPECT_THROW(cpu.Render(frame, 16385, 10), Error);
  EXPECT_EQ(cpu.Render(frame, 1, 1).Pixel(0, 0), Rgba(255, 255, 255));  // and it carries on
}

TEST(CpuRendererTest, EmptyFrameIsExactlyTheBackground) {
  Frame frame = WhiteFrame2d();
  frame.background = Color{0.2f, 0.4f, 0.6f};
  const Image image = CpuRenderer().Render(frame, 33, 17);
  ASSERT_EQ(image.width, 33);
  ASSERT_EQ(image.height, 17);
  for (int y = 0; y < 17; ++y)
    for (int x = 0; x < 33; ++x) ASSERT_EQ(image.Pixel(x, y), Rgba(51, 102, 153)) << x << ", " << y;
}

// The standard 4-sample pattern has two samples left of a pixel's middle and two right of it (at
// 1/8, 3/8, 5/8, 7/8): an edge through the middle covers exactly half, both in OpenGL and here.
TEST(CpuRendererTest, AnEdgeThroughThePixelMiddleCoversTwoSamplesOfFour) {
  Frame frame = WhiteFrame2d();
  AddPixelRect(frame, 100.5, 50, 200, 150, Black);
  const Image cpu = CpuRenderer().Render(frame, kWidth, kHeight);
  EXPECT_EQ(cpu.Pixel(100, 100), Rgba(128, 128, 128));  // (0 + 0 + 255 + 255 + 2) / 4
  EXPECT_EQ(cpu.Pixel(101, 100), Rgba(0, 0, 0));
  EXPECT_EQ(cpu.Pixel(99, 100), Rgba(255, 255, 255));
  EXPECT_EQ(cpu.Pixel(150, 49), Rgba(255, 255, 255));  // edges on pixel borders are sharp
  EXPECT_EQ(cpu.Pixel(150, 50), Rgba(0, 0, 0));
  EXPECT_EQ(cpu.Pixel(150, 149), Rgba(0, 0, 0));
  EXPECT_EQ(cpu.Pixel(150, 150), Rgba(255, 255, 255));
  HeadlessGl gl(kWidth, kHeight);
  const Image reference = gl.Render(frame);
  for (const int x : {99, 100, 101}) EXPECT_EQ(reference.Pixel(x, 100), cpu.Pixel(x, 100)) << x;
}

TEST(CpuRendererTest, OneSampleAPixelHasNoIntermediateShades) {
  Frame frame = WhiteFrame2d();
  CircleArc disc;
  disc.radius = 5;
  disc.filled = true;
  disc.style = Colored(Black);
  frame.Add(disc);
  const Image image = CpuRenderer(1).Render(frame, kWidth, kHeight);
  int black = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const auto p = image.Pixel(x, y);
      ASSERT_TRUE(p == Rgba(0, 0, 0) || p == Rgba(255, 255, 255)) << x << ", " << y;
      black += p[0] == 0;
    }
  const P3d a = frame.view.ToPixel({0, 0, 0}, kWidth, kHeight), b = frame.view.ToPixel({5, 0, 0}, kWidth, kHeight);
  const Real r = b.x - a.x;
  EXPECT_NEAR(black, PI * r * r, 2 * PI * r);  // the disc's area, within its rim
}

// Half-transparent red over white: 255 · a + 255 · (1 − a) and 255 · (1 − a) with a = 128/255.
TEST(CpuRendererTest, BlendingIsGlsArithmetic) {
  Frame frame = WhiteFrame2d();
  AddPixelRect(frame, 10, 10, 60, 60, Color{1, 0, 0, 0.5f});
  const Image image = CpuRenderer().Render(frame, kWidth, kHeight);
  EXPECT_EQ(image.Pixel(30, 30), Rgba(255, 127, 127));
  HeadlessGl gl(kWidth, kHeight);
  const auto reference = gl.Render(frame).Pixel(30, 30);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(reference[static_cast<std::size_t>(k)], image.Pixel(30, 30)[static_cast<std::size_t>(k)], 1);
}

// A corner at pixel (x, y) of a 16 × 16 window, as a clip-space vertex.
cpu::ClipVertex At16(double x, double y) {
  cpu::ClipVertex v;
  v.c[0] = x / 8 - 1;
  v.c[1] = y / 8 - 1;
  v.c[2] = 0;
  return v;
}

// Two triangles sharing the diagonal of a 5 × 15 rectangle, which has slope 3 and so passes exactly
// through the sample at (3/8, 1/8) of a pixel in every third row: with half-transparent black each
// sample must be blended once — 128 — never twice (64), which the top-left rule guarantees.
TEST(CpuRasteriserTest, SamplesOnASharedEdgeBelongToOneTriangle) {
  const cpu::BandLayout layout{16, 16, 16};
  auto geometry = std::make_shared<cpu::Geometry>(layout, 0);
  geometry->Add(cpu::Clip(At16(0, 0), At16(5, 0), At16(5, 15), false), 0);
  geometry->Add(cpu::Clip(At16(0, 0), At16(5, 15), At16(0, 15), false), 0);
  const auto shade = [](int, int, const cpu::TriangleWeights&, const float (&)[3], float (&rgba)[4], unsigned&,
                        std::uint32_t) {
    rgba[0] = rgba[1] = rgba[2] = 0;
    rgba[3] = 0.5f;
    return true;
  };
  const auto command = cpu::MakeCommand(geometry, shade, {cpu::DepthFunc::LessEqual, false, cpu::Blend::Alpha});
  cpu::SampleBuffer target(16, 16, 4);
  target.Begin(0, 16, PureWhite, 1.0f);
  command->Draw({0, 0, 16}, target);
  Image image(16, 16);
  target.Resolve(image);
  for (int x = 0; x < 5; ++x)
    for (int y = 1; y < 16; ++y) ASSERT_EQ(image.Pixel(x, y)[0], 128) << x << ", " << y;  // window rows 0..14
  EXPECT_EQ(image.Pixel(5, 8)[0], 255);   // the right edge is not a left edge: its samples stay out
  EXPECT_EQ(image.Pixel(2, 0)[0], 255);   // nor is the top one (window row 15 lies outside)
}

Frame Frame3d() {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = {0, -30, 5};
  frame.view.camera.target = {0, 0, 0};
  frame.background = PureWhite;
  return frame;
}

// A floor reaching behind the eye is cut at the near plane, as GL clips it: same picture.
TEST(CpuRendererTest, SurfacesThroughTheEyePlaneAreClippedLikeOpenGl) {
  Frame frame = Frame3d();
  Mesh floor;
  floor.vertices = {{-100, -100, 0}, {100, -100, 0}, {100, 100, 0}, {-100, 100, 0}};
  floor.indices = {0, 1, 2, 0, 2, 3};
  floor.style = Colored(Color{0.8f, 0.7f, 0.2f});
  frame.Add(floor);
  Polyline line{{{-100, -50, 0.5}, {100, 60, 0.5}}, false, Colored(Black)};
  line.style.weight = 3;
  frame.Add(line);
  HeadlessGl gl(kWidth, kHeight);
  const ImageDifference d = CompareImages(gl.Render(frame), CpuRenderer().Render(frame, kWidth, kHeight));
  EXPECT_LT(d.mean, 0.5);
  EXPECT_LT(d.fraction_over, 0.002);
}

}  // namespace
}  // namespace og
