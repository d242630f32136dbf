// Smooth surfaces in SVG as bands of one 8-bit colour: ColorBands splits a Gouraud-shaded piece
// along the level lines of its colour, and the SVG writer paints the cells of one colour of a run
// as one path.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../../src/render/vector/color_bands.h"
#include "../../src/render/vector/fragment_merge.h"
#include "../../src/render/vector/frame_painter.h"
#include "og/render/vector_writer.h"

#include "pixel_loops.h"
#include "sphere_mesh.h"
#include "vector_svg_fills.h"
#include "vector_tools.h"

namespace og {
namespace {

using namespace vector_tools;
using vector::PixelPoint;
using vector_tools::SignedArea;  // beside the overload for loops read back from SVG below
namespace fs = std::filesystem;

constexpr int kWidth = 400, kHeight = 400;

std::span<const PixelPoint> LoopOf(const vector::ColorBands& bands, const vector::ColorBands::Cell& cell) {
  return std::span(bands.Points()).subspan(cell.loop.first, cell.loop.count);
}

int Channel(std::uint32_t rgb, int k) { return static_cast<int>(rgb >> (16 - 8 * k) & 255); }

// A quad 512 pixels wide whose red goes from 0 on the left to 1 on the right (green and blue
// constant): 256 bands, band k between the level lines 255 r = k ± ½, x = 512 (k ± ½) / 255.
TEST(ColorBands, ARampFromZeroToFullIsTwoHundredAndFiftySixBands) {
  const PixelPoint corners[4] = {{0, 0}, {512, 0}, {512, 8}, {0, 8}};
  const Color left(0, 0.2f, 0.4f), right(1, 0.2f, 0.4f);
  const Color colors[4] = {left, right, right, left};
  vector::ColorBands bands;
  bands.Split({corners, colors, {}}, 0);
  std::map<std::uint32_t, Real> area;
  std::map<std::uint32_t, std::pair<Real, Real>> extent;
  for (const vector::ColorBands::Cell& cell : bands.Cells()) {
    EXPECT_EQ(Channel(cell.rgb, 1), 51);
    EXPECT_EQ(Channel(cell.rgb, 2), 102);
    const std::span<const PixelPoint> loop = LoopOf(bands, cell);
    // Counter-clockwise on the page, y down.
    EXPECT_LT(SignedArea(loop), 0) << "every cell winds the same way";
    area[cell.rgb] -= SignedArea(loop);
    auto [it, added] = extent.try_emplace(cell.rgb, HUGE_VAL, -HUGE_VAL);
    for (const PixelPoint& p : loop) it->second = {std::min(it->second.first, p.x), std::max(it->second.second, p.x)};
  }
  ASSERT_EQ(area.size(), 256u);
  for (int k = 0; k < 256; ++k) {
    const auto rgb = static_cast<std::uint32_t>(k << 16 | 51 << 8 | 102);
    ASSERT_TRUE(area.count(rgb)) << k;
    const Real x0 = std::max(0.0, 512 * (k - 0.5) / 255), x1 = std::min(512.0, 512 * (k + 0.5) / 255);
    EXPECT_NEAR(extent[rgb].first, x0, 1e-9) << k;
    EXPECT_NEAR(extent[rgb].second, x1, 1e-9) << k;
    EXPECT_NEAR(area[rgb], 8 * (x1 - x0), 1e-9) << k;
  }
}

// Random triangles of random colours (fixed seed): the cells cover each exactly, and every cell's
// colour is the shading's within half a level on the primary channel and a level and a half on
// the others at each of its corners.
TEST(ColorBands, TheCellsCoverThePieceAndCarryItsColours) {
  std::mt19937 random(7);
  std::uniform_real_distribution<Real> coordinate(0, 300);
  std::uniform_real_distribution<float> channel(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    PixelPoint corners[3];
    Color colors[3];
    for (int i = 0; i < 3; ++i) {
      corners[i] = {coordinate(random), coordinate(random)};
      // Mostly one scalar times a base, as lit surfaces are, plus a little of each channel.
      const float s = channel(random);
      colors[i] = Color(std::min(1.0f, 0.9f * s + 0.05f * channel(random)), std::min(1.0f, 0.6f * s + 0.05f * channel(random)),
                        std::min(1.0f, 0.2f * s + 0.05f * channel(random)));
    }
    const Real area = std::abs(SignedArea(corners));
    if (area < 1) continue;
    const vector::ShadedPiece piece{corners, colors, {}};
    const int primary = vector::ColorBands::Primary(std::span(&piece, 1));
    vector::ColorBands bands;
    bands.Split(piece, primary);
    // The colour at p, by barycentric coordinates, in 8-bit levels.
    const auto at = [&](const PixelPoint& p, int k) {
      const PixelPoint &a = corners[0], &b = corners[1], &c = corners[2];
      const Real d = (b.y - c.y) * (a.x - c.x) + (c.x - b.x) * (a.y - c.y);
      const Real u = ((b.y - c.y) * (p.x - c.x) + (c.x - b.x) * (p.y - c.y)) / d;
      const Real v = ((c.y - a.y) * (p.x - c.x) + (a.x - c.x) * (p.y - c.y)) / d;
      const auto value = [&](const Color& col) { return 255.0 * (k == 0 ? col.r : k == 1 ? col.g : col.b); };
      return u * value(colors[0]) + v * value(colors[1]) + (1 - u - v) * value(colors[2]);
    };
    Real covered = 0;
    for (const vector::ColorBands::Cell& cell : bands.Cells()) {
      const std::span<const PixelPoint> loop = LoopOf(bands, cell);
      covered -= SignedArea(loop);
      for (const PixelPoint& p : loop)
        for (int k = 0; k < 3; ++k)
          ASSERT_LE(std::abs(at(p, k) - Channel(cell.rgb, k)), k == primary ? 0.5 + 1e-6 : 1.5 + 1e-6)
              << "trial " << trial << " channel " << k << " at " << p.x << " " << p.y;
    }
    EXPECT_NEAR(covered, area, 1e-6 * area + 1e-5) << "trial " << trial;
  }
}

// An orthographic view from +z onto a unit sphere, lit from the front left.
Frame SphereFrame(int rings) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = {0, 0, 30};
  frame.view.camera.target = {0, 0, 0};
  frame.view.camera.up = {0, 1, 0};
  frame.view.camera.ortho = true;
  frame.view.camera.ortho_height = 2.5;
  frame.light = V3d(0.3, 0.5, 0.8).Normalized();
  frame.background = White;
  Mesh mesh = SphereMesh(rings, V3d(0, 0, 1), V3d(1, 0, 0), V3d(0, 1, 0));
  frame.Add(mesh);
  return frame;
}

// The area the painter hands a sink: smooth pieces, and the fills of flat ones.
class AreaSink final : public vector::VectorSink {
 public:
  Real area = 0;
  std::size_t pieces = 0;
  void Begin(int, int, const Color&) override {}
  void MoveTo(Real x, Real y) override { path_.push_back({{x, y}}); }
  void LineTo(Real x, Real y) override { path_.back().push_back({x, y}); }
  void Arc(Real, Real, Real, Real, Real, bool) override {}
  void Circle(Real, Real, Real) override {}
  void ClosePath() override {}
  void Paint(const vector::PathPaint& paint) override {
    Real signed_area = 0;
    for (const auto& loop : path_) signed_area += SignedArea(loop);
    if (paint.op != vector::PathPaint::Stroke) area += std::abs(signed_area);
    path_.clear();
  }
  void Text(const vector::TextRun&) override {}
  void Image(const vector::ImageRun&) override {}
  void Shaded(std::span<const vector::ShadedPiece> pieces_) override {
    for (const vector::ShadedPiece& piece : pieces_) area += vector::LoopArea(piece.corners), ++pieces;
  }
  bool ReordersShadedRuns() const override { return true; }  // the runs the SVG writer gets
  void End() override {}

 private:
  std::vector<std::vector<PixelPoint>> path_;
};

// The same of a loop read back from an SVG file.
Real SignedArea(const std::vector<vector_tools::SvgPoint>& loop) {
  std::vector<PixelPoint> points;
  for (const auto& [x, y] : loop) points.push_back({x, y, 0});
  return SignedArea(points);
}

// A finely meshed sphere (each piece crossed by a few level lines at most): its SVG is bands of
// one colour, one path a colour, with no loop under a hundredth of a square pixel, and their union
// has the area of the visible pieces.
TEST(SvgBands, TheUnionOfASmoothSpheresBandsHasTheAreaOfItsPieces) {
  const Frame frame = SphereFrame(60);
  AreaSink sink;
  vector::FramePainter(sink, frame, kWidth, kHeight).Paint();
  ASSERT_GT(sink.pieces, 3000u);
  const fs::path file = Folder() / "bands_sphere.svg";
  WriteVector(frame, kWidth, kHeight, VectorFormat::Svg, file.string());
  const std::string svg = Slurp(file);
  Real area = 0;
  std::size_t bands = 0;
  std::set<std::string> colours;
  std::size_t slivers = 0;  // loops under a hundredth of a square pixel: level lines cutting corners
  for (const vector_tools::SvgFill& f : vector_tools::SvgFills(svg)) {
    Real signed_area = 0;
    for (const auto& loop : f.loops) {
      signed_area += SignedArea(loop);
      slivers += std::abs(SignedArea(loop)) < vector::kSliverArea * (1 - 1e-9);  // exactly 0.01 is none
    }
    area += std::abs(signed_area);
    if (!f.colour.empty()) ++bands, colours.insert(f.colour);
  }
  EXPECT_EQ(slivers, 0u);
  EXPECT_GT(bands, 100u);
  EXPECT_LT(bands, sink.pieces / 10) << "many pieces to a band";
  EXPECT_NEAR(area, sink.area, 1e-3 * sink.area);
}

}  // namespace
}  // namespace og
