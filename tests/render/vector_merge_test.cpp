// Merged fragments in the vector files: pieces of one paint become the outline of their union
// (FragmentMerge), pieces under 0.01 square pixels are absorbed or dropped, and smooth pieces
// share SVG gradients and Cairo mesh patterns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "../../src/render/vector/depth_list.h"
#include "../../src/render/vector/fragment_merge.h"
#include "../../src/render/vector/frame_painter.h"
#include "og/render/image.h"
#include "og/render/vector_writer.h"

#include "pixel_loops.h"
#include "vector_svg_fills.h"
#include "vector_tools.h"

namespace og {
namespace {

using namespace vector_tools;
using vector::PixelPoint;
namespace fs = std::filesystem;

constexpr int kWidth = 400, kHeight = 400;

// The cells (i, j) of an n × n grid over [x0, x0 + n·h]², each two triangles wound alike; `keep`
// says which triangles (2·(i·n + j) and the one after) are added.
template <class Keep>
Real AddGrid(vector::FragmentMerge& merge, int n, Real x0, Real h, Keep keep) {
  Real area = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const PixelPoint a{x0 + i * h, x0 + j * h}, b{a.x + h, a.y}, c{a.x + h, a.y + h}, d{a.x, a.y + h};
      const PixelPoint t1[3] = {a, b, c}, t2[3] = {a, c, d};
      const int k = 2 * (i * n + j);
      if (keep(k)) merge.Add(t1), area += SignedArea(t1);
      if (keep(k + 1)) merge.Add(t2), area += SignedArea(t2);
    }
  return area;
}

TEST(FragmentMerge, AGridOfTwentyThousandTrianglesIsOneRectangle) {
  vector::FragmentMerge merge;
  AddGrid(merge, 100, 10.25, 3.5, [](int) { return true; });
  std::vector<PixelPoint> points;
  std::vector<vector::PointRange> loops;
  merge.Outline(points, loops);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].count, 4u) << "the straight corners along the sides are dropped";
  EXPECT_NEAR(vector::LoopArea(points), 350.0 * 350.0, 1e-6);
}

// Any subset of a grid's triangles: the outline's loops (holes wound the other way) add up to
// the area of the triangles, and no inner edge is left.
TEST(FragmentMerge, TheOutlineHasTheAreaOfThePieces) {
  for (const unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    std::mt19937 random(seed);
    std::bernoulli_distribution kept(0.7);
    std::vector<bool> keep(2 * 30 * 30);
    for (std::size_t k = 0; k < keep.size(); ++k) keep[k] = kept(random);
    vector::FragmentMerge merge;
    const Real area = AddGrid(merge, 30, -5, 2, [&](int k) { return keep[static_cast<std::size_t>(k)]; });
    std::vector<PixelPoint> points;
    std::vector<vector::PointRange> loops;
    merge.Outline(points, loops);
    Real outline = 0;
    for (const vector::PointRange& loop : loops) outline += SignedArea(std::span(points).subspan(loop.first, loop.count));
    EXPECT_NEAR(outline, area, 1e-6) << "seed " << seed;
    EXPECT_LT(points.size(), 3 * 2 * 30 * 30 * 7 / 10 / 2) << "seed " << seed << ": inner edges are gone";
  }
}

TEST(FragmentMerge, PointsWithinTheWeldMatch) {
  // The shared edge of two triangles, computed twice with a rounding difference.
  const PixelPoint t1[3] = {{0, 0}, {10, 0}, {10, 10}}, t2[3] = {{0, 0.0001}, {10.0001, 10}, {0, 10}};
  vector::FragmentMerge merge;
  merge.Add(t1);
  merge.Add(t2);
  std::vector<PixelPoint> points;
  std::vector<vector::PointRange> loops;
  merge.Outline(points, loops);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].count, 4u);
}

// An orthographic view from +z onto [−1, 1]² filling most of the picture.
View TopView() {
  View view;
  view.kind = View::ThreeD;
  view.camera.eye = {0.3, 0.2, 30};
  view.camera.target = {0, 0, 0};
  view.camera.up = {0, 1, 0};
  view.camera.ortho = true;
  view.camera.ortho_height = 2.5;
  return view;
}

// The plane z = h over [−s, s]² as an n × n grid of quads, two triangles each, without normals
// (flat: one colour everywhere), optionally tilted by `slope` (z += slope·x).
Mesh Plane(int n, Real s, Real h, const Color& color, Real slope = 0) {
  Mesh mesh;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const Real x = -s + 2 * s * i / n, y = -s + 2 * s * j / n;
      mesh.vertices.push_back({x, y, h + slope * x});
    }
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  mesh.style.color = color;
  return mesh;
}

Frame PlaneFrame() {
  Frame frame;
  frame.view = TopView();
  frame.light = V3d(0, 0, 1);
  frame.background = White;
  return frame;
}

fs::path Write(const Frame& frame, VectorFormat format, const std::string& name) {
  const fs::path path = Folder() / name;
  WriteVector(frame, kWidth, kHeight, format, path.string());
  return path;
}

// The filled subpaths the painter hands a sink, with the colour they are painted in.
class RecordingSink final : public vector::VectorSink {
 public:
  struct Fill {
    std::vector<std::vector<PixelPoint>> loops;
    Color color;
  };
  std::vector<Fill> fills;
  std::vector<Real> shaded_areas;

  void Begin(int, int, const Color&) override {}
  void MoveTo(Real x, Real y) override { path_.push_back({{x, y}}); }
  void LineTo(Real x, Real y) override { path_.back().push_back({x, y}); }
  void Arc(Real, Real, Real, Real, Real, bool) override {}
  void Circle(Real, Real, Real) override {}
  void ClosePath() override {}
  void Paint(const vector::PathPaint& paint) override {
    if (paint.op != vector::PathPaint::Stroke) fills.push_back({path_, paint.color});
    path_.clear();
  }
  void Text(const vector::TextRun&) override {}
  void Image(const vector::ImageRun&) override {}
  void Shaded(std::span<const vector::ShadedPiece> pieces) override {
    for (const vector::ShadedPiece& piece : pieces) shaded_areas.push_back(vector::LoopArea(piece.corners));
  }
  void End() override {}

 private:
  std::vector<std::vector<PixelPoint>> path_;
};

TEST(VectorMerge, AFlatPlaneOfTwentyThousandTrianglesIsOnePathOfFourCorners) {
  Frame frame = PlaneFrame();
  frame.Add(Plane(100, 1, 0, Color(0.2f, 0.5f, 0.8f)));
  const std::string svg = Slurp(Write(frame, VectorFormat::Svg, "plane.svg"));
  const std::vector<vector_tools::SvgFill> fills = vector_tools::SvgFills(svg);
  ASSERT_EQ(fills.size(), 1u) << svg.substr(0, 2000);
  ASSERT_FALSE(fills[0].colour.empty()) << svg.substr(0, 2000);
  ASSERT_EQ(fills[0].loops.size(), 1u) << svg.substr(0, 2000);
  EXPECT_EQ(fills[0].loops[0].size(), 4u) << svg.substr(0, 2000);
  EXPECT_LT(svg.size(), 1000u);
  // The same in PDF: one fill of four corners.
  const std::string pdf = InflatePdfStreams(Slurp(Write(frame, VectorFormat::Pdf, "plane.pdf")));
  std::size_t lines = 0;
  for (std::size_t at = pdf.find(" l\n"); at != std::string::npos; at = pdf.find(" l\n", at + 1)) ++lines;
  EXPECT_EQ(lines, 3u);
}

// A plane with a square in front of its middle: the plane's visible pieces (those the square does
// not hide wholly) are one fill whose outline, holes included, has their area.
TEST(VectorMerge, TheMergedOutlineHasTheAreaOfTheVisiblePieces) {
  Frame frame = PlaneFrame();
  const Color blue(0.2f, 0.5f, 0.8f), red(0.8f, 0.2f, 0.1f);
  frame.Add(Plane(40, 1, 0, blue));
  frame.Add(Plane(3, 0.37, 0.5, red));
  const vector::PixelMapper mapper(frame.view, kWidth, kHeight);
  vector::DepthList list(mapper, frame.light);
  for (const Primitive& item : frame.items) list.Add(item);
  list.OrderBackToFront();
  Real visible = 0;
  std::size_t pieces = 0;
  for (const vector::DepthShape& shape : list.Shapes()) {
    if (list.PaintOf(shape).color.b < 0.5f) continue;  // the red square
    ++pieces;
    for (const vector::PointRange& range : list.LoopsOf(shape)) visible += vector::LoopArea(list.PointsOf(range));
  }
  ASSERT_GT(pieces, 100u);
  ASSERT_LT(visible, 0.99 * 320 * 320) << "some of the plane is hidden";
  RecordingSink sink;
  vector::FramePainter(sink, frame, kWidth, kHeight).Paint();
  std::size_t blue_fills = 0;
  Real outline = 0;
  std::size_t corners = 0;
  for (const RecordingSink::Fill& fill : sink.fills) {
    if (fill.color.b < 0.5f) continue;
    ++blue_fills;
    for (const auto& loop : fill.loops) outline += SignedArea(loop), corners += loop.size();
  }
  EXPECT_EQ(blue_fills, 1u);
  EXPECT_NEAR(std::abs(outline), visible, 1e-6 * visible);
  EXPECT_LT(corners, 100u) << "an outer square and the hole's staircase";
}

// A plane seen almost edge-on: each of its triangles covers less than a hundredth of a square
// pixel on screen. None is painted on its own, and together they still cover what they did: the
// fills have the area of all the pieces.
TEST(VectorMerge, NoPieceUnderAHundredthOfAPixelIsPaintedAndNoneIsLost) {
  Frame frame = PlaneFrame();
  frame.view.camera.eye = {0, -30, 0.017};
  frame.view.camera.up = {0, 0, 1};
  frame.Add(Plane(60, 1, 0, Color(0.2f, 0.5f, 0.8f)));
  const vector::PixelMapper mapper(frame.view, kWidth, kHeight);
  vector::DepthList list(mapper, frame.light);
  for (const Primitive& item : frame.items) list.Add(item);
  list.OrderBackToFront();
  std::size_t slivers = 0;
  Real pieces = 0;
  for (const vector::DepthShape& shape : list.Shapes()) {
    Real area = 0;
    for (const vector::PointRange& range : list.LoopsOf(shape)) area += vector::LoopArea(list.PointsOf(range));
    slivers += area < vector::kSliverArea;
    pieces += area;
  }
  ASSERT_GT(slivers, list.Shapes().size() / 2) << "the frame must make slivers for this test to mean anything";
  RecordingSink sink;
  vector::FramePainter(sink, frame, kWidth, kHeight).Paint();
  Real painted = 0;
  for (const RecordingSink::Fill& fill : sink.fills) {
    Real signed_area = 0;
    for (const auto& loop : fill.loops) {
      EXPECT_GE(vector::LoopArea(loop), vector::kSliverArea);
      signed_area += SignedArea(loop);
    }
    painted += std::abs(signed_area);
  }
  for (const Real area : sink.shaded_areas) EXPECT_GE(area, vector::kSliverArea);
  EXPECT_NEAR(painted, pieces, 1e-3 * pieces) << slivers << " slivers of " << list.Shapes().size();
}

// A sliver that joins the path of a piece of its paint it does not touch is not painted as a loop
// of its own (tube_knot had one such loop of 0.0056 square pixels).
TEST(VectorMerge, ASliverBesideAPieceItDoesNotTouchIsNoLoopOfItsOwn) {
  Frame frame = PlaneFrame();
  const Real pixel = 2.5 / kHeight;  // world units a pixel in TopView
  Mesh mesh;
  mesh.vertices = {{0, 0, 0}, {20 * pixel, 0, 0}, {0, 20 * pixel, 0},
                   {-50 * pixel, -50 * pixel, 0}, {-49.9 * pixel, -50 * pixel, 0}, {-50 * pixel, -49.9 * pixel, 0}};
  mesh.indices = {0, 1, 2, 3, 4, 5};
  mesh.style.color = Color(0.2f, 0.5f, 0.8f);
  frame.Add(mesh);
  RecordingSink sink;
  vector::FramePainter(sink, frame, kWidth, kHeight).Paint();
  std::size_t loops = 0;
  for (const RecordingSink::Fill& fill : sink.fills)
    for (const auto& loop : fill.loops) {
      EXPECT_GE(vector::LoopArea(loop), vector::kSliverArea);
      ++loops;
    }
  EXPECT_EQ(loops, 1u);
}

// A smooth triangle whose corners are red, green and blue, facing the eye and the light: the
// Cairo PNG shades it across (a mesh pattern), so near each corner that corner's colour leads.
TEST(VectorMerge, CairoPngShadesSmoothMeshesAcross) {
  Frame frame = PlaneFrame();
  Mesh mesh;
  mesh.vertices = {{-1, -0.9, 0}, {1, -0.9, 0}, {0, 1, 0}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh.colors = {Color(1, 0, 0), Color(0, 1, 0), Color(0, 0, 1)};
  mesh.indices = {0, 1, 2};
  mesh.style.color = White;
  frame.Add(mesh);
  const Image png = Rasterise(Write(frame, VectorFormat::CairoPng, "rgb.png"), VectorFormat::CairoPng);
  const P3d centre = frame.view.ToPixel(P3d(0, -0.27, 0), kWidth, kHeight);
  for (int k = 0; k < 3; ++k) {
    const P3d corner = frame.view.ToPixel(mesh.vertices[static_cast<std::size_t>(k)], kWidth, kHeight);
    const Real x = centre.x + 0.85 * (corner.x - centre.x), y = centre.y + 0.85 * (corner.y - centre.y);
    const auto c = png.Pixel(static_cast<int>(x), static_cast<int>(y));
    for (int other = 0; other < 3; ++other) {
      if (other == k) continue;
      EXPECT_GT(c[k], c[other] + 100) << "corner " << k << ": " << +c[0] << " " << +c[1] << " " << +c[2];
    }
  }
}

// A unit sphere of 10 × 20 quads seen from +z, smooth (normals at the vertices) unless `flat`.
Mesh Sphere(bool flat) {
  Mesh mesh;
  constexpr int kRings = 10, kSegments = 20;
  for (int i = 0; i <= kRings; ++i)
    for (int j = 0; j <= kSegments; ++j) {
      const Real theta = PI * i / kRings, phi = 2 * PI * j / kSegments;
      const V3d n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      mesh.vertices.push_back(P3d(n));
      if (!flat) mesh.normals.push_back(n);
    }
  const auto at = [](int i, int j) { return static_cast<std::uint32_t>(i * (kSegments + 1) + j); };
  for (int i = 0; i < kRings; ++i)
    for (int j = 0; j < kSegments; ++j) {
      if (i > 0) mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j)});
      if (i + 1 < kRings) mesh.indices.insert(mesh.indices.end(), {at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
    }
  mesh.style.color = Color(0.9f, 0.5f, 0.2f);
  return mesh;
}

// The Cairo PNG of a smooth sphere is close to the PDF's Gouraud shading (rasterised by poppler),
// and closer than the same sphere painted flat.
TEST(VectorMerge, CairoPngOfASmoothSphereMatchesThePdfsShading) {
  if (!HasTool("pdftoppm")) GTEST_SKIP() << "pdftoppm missing";
  Frame smooth = PlaneFrame(), flat = PlaneFrame();
  smooth.light = flat.light = V3d(0.3, 0.5, 0.8).Normalized();
  smooth.Add(Sphere(false));
  flat.Add(Sphere(true));
  const Image pdf = Rasterise(Write(smooth, VectorFormat::Pdf, "sphere.pdf"), VectorFormat::Pdf);
  const Image cairo = Rasterise(Write(smooth, VectorFormat::CairoPng, "sphere.png"), VectorFormat::CairoPng);
  const Image cairo_flat = Rasterise(Write(flat, VectorFormat::CairoPng, "sphere_flat.png"), VectorFormat::CairoPng);
  const ImageDifference shaded = CompareImages(cairo, pdf, 8), faceted = CompareImages(cairo_flat, pdf, 8);
  EXPECT_LT(shaded.mean, 0.5 * faceted.mean) << shaded.mean << " against " << faceted.mean;
  EXPECT_LT(shaded.fraction_over, 0.01) << "pixels differing by more than 8 levels";
}

}  // namespace
}  // namespace og
