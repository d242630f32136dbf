// The direct SVG, PDF and EPS writers against Cairo's: the same frames, rasterised by the same
// independent program (librsvg, poppler, ghostscript), must give nearly the same picture.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>

#include "../../src/render/vector/vector_backend.h"
#include "og/render/image.h"
#include "vector_tools.h"

namespace og {
namespace {

namespace fs = std::filesystem;
using namespace vector_tools;
using vector::VectorBackend;

constexpr int kWidth = 960, kHeight = 640;

// ---- the frames --------------------------------------------------------------------------------

Style Pen(const Color& color, float weight = 2) {
  Style s;
  s.color = color;
  s.weight = weight;
  return s;
}

// Circles, a disc, arcs both ways, a sector, a polygon with a hole, a polyline with NaN gaps,
// translucent shapes over the background only (EPS blends them with it, which is exact there),
// and labels with Greek letters in all three alignments.
Frame Frame2d() {
  Frame f;
  f.view.window = {-12, 12, -8, 8};
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  f.AddArc({-7, 3}, 3, 0, 2 * PI, false, Pen(Black));
  f.AddArc({-7, 3}, 1.5, 0, 2 * PI, true, Pen(Red));
  f.AddArc({0, 4}, 2.5, Arc(30), Arc(200), false, Pen(Blue, 4));
  f.AddArc({0, 4}, 1.5, Arc(90), Arc(-120), false, Pen(Green, 3));
  f.AddArc({6, 4}, 2.5, Arc(-20), Arc(100), true, Pen(Green));
  FilledPolygon square;
  square.loops = {{{-10, -7, 0}, {-4, -7, 0}, {-4, -1, 0}, {-10, -1, 0}},
                  {{-8, -5, 0}, {-6, -5, 0}, {-6, -3, 0}, {-8, -3, 0}}};
  square.style = Pen(Orange);
  f.Add(square);
  f.AddPolyline({{-2, -6, 0}, {-1, -3, 0}, {nan, 0, 0}, {0, -6, 0}, {1, -3, 0}, {2, -6, 0}, {nan, nan, 0}, {3, -3, 0}, {4, -6, 0}},
                false, Pen(Magenta, 3));
  f.AddArc({9, -5}, 2, 0, 2 * PI, true, Pen(Color(0.1f, 0.2f, 0.85f, 0.5f)));
  f.AddSegment({5, -7.5, 0}, {6.5, -6, 0}, Pen(Color(0.8f, 0.1f, 0.1f, 0.4f), 8));
  f.AddText({-11, 7, 0}, "\xCE\xB3=65.772 \xCE\xB1", 24, TextAlign::Left, Pen(Black));
  f.AddText({0, 0.2, 0}, "Centre AVAW", 30, TextAlign::Center, Pen(DarkBlue));
  f.AddText({11.5, 7, 0}, "right & <x>", 20, TextAlign::Right, Pen(DarkGreen));
  return f;
}

// A shaded pyramid on a reflecting floor, lines in front of and behind them, a line that ignores
// the z-buffer and a label.
Frame Frame3d() {
  Frame f;
  f.view.kind = View::ThreeD;
  f.view.camera.eye = {32, 20, 18};
  Mesh pyramid;
  pyramid.vertices = {{-4, -4, 0}, {4, -4, 0}, {4, 4, 0}, {-4, 4, 0}, {0, 0, 5}};
  pyramid.indices = {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4, 0, 1, 2, 0, 2, 3};
  pyramid.style = Pen(Color(0.9f, 0.6f, 0.2f));
  f.Add(pyramid);
  Mesh floor;
  floor.vertices = {{-6, -6, -1}, {6, -6, -1}, {6, 6, -1}, {-6, 6, -1}};
  floor.indices = {0, 1, 2, 0, 2, 3};
  floor.style = Pen(Color(0.3f, 0.6f, 0.9f));
  floor.reflecting = true;
  f.Add(floor);
  f.AddSegment({-6, 0, 3}, {6, 0, 3}, Pen(Black, 3));
  f.AddSegment({-6, 2, -2}, {6, 2, -2}, Pen(Red, 3));
  Style on_top = Pen(DarkGreen);
  on_top.zbuffer = false;
  f.AddSegment({0, -6, -1}, {0, 6, 6}, on_top);
  f.AddText({0, 0, 5.5}, "apex \xCE\xB3", 24, TextAlign::Center, Pen(Black));
  return f;
}

// ---- files and tools -------------------------------------------------------------------------

Image Picture(const Frame& frame, VectorFormat format, VectorBackend backend, const std::string& name) {
  const fs::path file = Folder() / (name + (backend == VectorBackend::Direct ? "_direct." : "_cairo.") + Extension(format));
  vector::WriteVectorWith(backend, frame, kWidth, kHeight, format, file.string());
  return Rasterise(file, format);
}

// ---- the comparisons ---------------------------------------------------------------------------

struct Case {
  VectorFormat format;
  bool three_d;
};

class DirectWriter : public ::testing::TestWithParam<Case> {};

// The pictures differ by anti-aliasing only, and near the labels: the viewers hint Cairo's
// embedded fonts, our outlines are unhinted, and librsvg kerns the <text> ("AV") where Cairo's
// text API does not. A misplaced or missing shape would differ by far more.
TEST_P(DirectWriter, DrawsWhatCairoDraws) {
  const Case c = GetParam();
  if (!HasTool(Rasteriser(c.format))) GTEST_SKIP() << Rasteriser(c.format) << " is not installed";
  const Frame frame = c.three_d ? Frame3d() : Frame2d();
  const std::string name = c.three_d ? "frame3d" : "frame2d";
  const Image direct = Picture(frame, c.format, VectorBackend::Direct, name);
  const Image cairo = Picture(frame, c.format, VectorBackend::Cairo, name);
  ASSERT_EQ(direct.width, kWidth);
  ASSERT_EQ(direct.height, kHeight);
  const ImageDifference d = CompareImages(direct, cairo, 64);
  EXPECT_LT(d.mean, 1.0) << "max " << d.max;
  EXPECT_LT(d.fraction_over, 0.006) << "max " << d.max;
}

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  return std::string(Extension(info.param.format)) + (info.param.three_d ? "_3d" : "_2d");
}

INSTANTIATE_TEST_SUITE_P(All, DirectWriter,
                         ::testing::Values(Case{VectorFormat::Svg, false}, Case{VectorFormat::Pdf, false},
                                           Case{VectorFormat::Eps, false}, Case{VectorFormat::Svg, true},
                                           Case{VectorFormat::Pdf, true}, Case{VectorFormat::Eps, true}),
                         CaseName);

// Where a translucent shape lies over another one, PostScript's blend with the background is an
// approximation; over the background it is exact. The disc of Frame2d lies on white.
TEST(DirectWriter, EpsTranslucencyOverTheBackgroundIsExact) {
  if (!HasTool("gs")) GTEST_SKIP() << "ghostscript is not installed";
  const Frame frame = Frame2d();
  const Image eps = Picture(frame, VectorFormat::Eps, VectorBackend::Direct, "translucent");
  const P3d centre = frame.view.ToPixel(P3d(9, -5, 0), kWidth, kHeight);
  const auto pixel = eps.Pixel(static_cast<int>(centre.x), static_cast<int>(centre.y));
  // Blue (0.1, 0.2, 0.85) at half opacity over white.
  EXPECT_NEAR(pixel[0], 255 * (0.5 * 0.1 + 0.5), 2);
  EXPECT_NEAR(pixel[1], 255 * (0.5 * 0.2 + 0.5), 2);
  EXPECT_NEAR(pixel[2], 255 * (0.5 * 0.85 + 0.5), 2);
}

}  // namespace
}  // namespace og
