// Smooth surfaces in the vector formats: Gouraud shadings (type 4) in PDF and EPS carry the
// lighting at each vertex, SVG pieces carry linear gradients between the colours at their
// extreme points, and flat meshes are written as before (one colour a triangle).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../../src/render/vector/flat_shading.h"
#include "../../src/render/vector/svg_sink.h"
#include "og/render/image.h"
#include "og/render/vector_writer.h"

#include "sphere_mesh.h"
#include "vector_svg_fills.h"
#include "vector_tools.h"

namespace og {
namespace {

using namespace vector_tools;
namespace fs = std::filesystem;

constexpr int kWidth = 400, kHeight = 400;
const V3d kLight = V3d(0.3, 0.5, 0.8).Normalized();

// An orthographic view from +z onto a unit sphere filling most of the picture.
View TopView() {
  View view;
  view.kind = View::ThreeD;
  view.camera.eye = {0, 0, 30};
  view.camera.target = {0, 0, 0};
  view.camera.up = {0, 1, 0};
  view.camera.ortho = true;
  view.camera.ortho_height = 2.5;
  return view;
}

// A unit sphere of `rings` × 2·`rings` quads whose pole points to the light, so that one vertex
// faces it; normals at the vertices (SMOOTH) unless `flat`.
Mesh Sphere(int rings, bool reflecting, bool flat = false) {
  const V3d w = kLight, u = (w ^ V3d(0, 0, 1)).Normalized(), v = w ^ u;
  Mesh mesh = vector_tools::SphereMesh(rings, w, u, v, flat);
  mesh.reflecting = reflecting;
  return mesh;
}

Frame SphereFrame(const Mesh& mesh) {
  Frame frame;
  frame.view = TopView();
  frame.light = kLight;
  frame.background = White;
  frame.Add(mesh);
  return frame;
}

fs::path Write(const Frame& frame, VectorFormat format, const std::string& name) {
  const fs::path path = Folder() / name;
  WriteVector(frame, kWidth, kHeight, format, path.string());
  return path;
}

// The colour FlatShade gives a normal of the sphere, seen from the orthographic eye.
Color Expected(const Mesh& mesh, const V3d& normal) {
  return vector::FlatShade(mesh.style.color, normal, V3d(0, 0, 1), kLight, mesh.reflecting);
}

int Level(float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); }

// The front-facing vertex of the sphere that projects within 0.05 pixels of (x, y), if any.
const V3d* VertexAt(const Mesh& mesh, const View& view, Real x, Real y) {
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (mesh.normals.size() == mesh.vertices.size() && mesh.normals[i].z <= 0) continue;
    const P3d p = view.ToPixel(mesh.vertices[i], kWidth, kHeight);
    if (std::hypot(p.x - x, p.y - y) < 0.05) return &mesh.normals[i];
  }
  return nullptr;
}

struct DecodedVertex {
  Real x, y;
  int r, g, b;
};

// The vertices of every type-4 shading stream of the PDF (BitsPerCoordinate 16, BitsPerComponent
// 8, BitsPerFlag 8), mapped by their Decode arrays.
std::vector<DecodedVertex> ShadingVertices(const std::string& pdf) {
  std::vector<DecodedVertex> vertices;
  const std::regex dictionary(R"(/ShadingType 4 [^\[]*/Decode \[([-0-9. ]+)\][^>]*>>\s*stream\n)");
  for (auto it = std::sregex_iterator(pdf.begin(), pdf.end(), dictionary); it != std::sregex_iterator(); ++it) {
    std::istringstream decode((*it)[1].str());
    Real x0, x1, y0, y1;
    decode >> x0 >> x1 >> y0 >> y1;
    const std::size_t start = static_cast<std::size_t>(it->position() + it->length());
    const std::size_t end = pdf.find("\nendstream", start);
    EXPECT_EQ((end - start) % 8, 0u) << "8 bytes a vertex";
    for (std::size_t at = start; at + 8 <= end; at += 8) {
      const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(pdf[at + k]); };
      EXPECT_EQ(byte(0), 0) << "every triangle is three vertices of its own (flag 0)";
      const Real x = x0 + (x1 - x0) * (byte(1) << 8 | byte(2)) / 65535.0;
      const Real y = y0 + (y1 - y0) * (byte(3) << 8 | byte(4)) / 65535.0;
      vertices.push_back({x, y, byte(5), byte(6), byte(7)});
    }
  }
  return vertices;
}

// ---- PDF and EPS -------------------------------------------------------------------------------

TEST(SmoothVector, PdfShadingCarriesTheLightingAtEachVertex) {
  const Mesh sphere = Sphere(12, true);
  const Frame frame = SphereFrame(sphere);
  const std::string pdf = InflatePdfStreams(Slurp(Write(frame, VectorFormat::Pdf, "sphere.pdf")));
  EXPECT_NE(pdf.find(" sh\n"), std::string::npos) << "the shading is painted";
  const std::vector<DecodedVertex> vertices = ShadingVertices(pdf);
  ASSERT_GT(vertices.size(), 300u);
  // The page is flipped (y down), so the stream's coordinates are pixels.
  int matched = 0;
  bool facing_light = false;
  for (const DecodedVertex& d : vertices) {
    const V3d* normal = VertexAt(sphere, frame.view, d.x, d.y);
    if (!normal) continue;  // a corner of a piece that the order cut
    ++matched;
    const Color expected = Expected(sphere, *normal);
    EXPECT_NEAR(d.r, Level(expected.r), 1) << "at (" << d.x << ", " << d.y << ")";
    EXPECT_NEAR(d.g, Level(expected.g), 1) << "at (" << d.x << ", " << d.y << ")";
    EXPECT_NEAR(d.b, Level(expected.b), 1) << "at (" << d.x << ", " << d.y << ")";
    facing_light = facing_light || (*normal - kLight).Length() < 1e-9;
  }
  EXPECT_GT(matched, 300) << "of " << vertices.size();
  EXPECT_TRUE(facing_light) << "the vertex facing the light is in a shading";
}

TEST(SmoothVector, FlatMeshHasNoShadingAndOneColourATriangle) {
  const Frame frame = SphereFrame(Sphere(12, true, true));
  const std::string pdf = InflatePdfStreams(Slurp(Write(frame, VectorFormat::Pdf, "flat.pdf")));
  EXPECT_EQ(pdf.find("/ShadingType"), std::string::npos);
  EXPECT_EQ(pdf.find("/Shading"), std::string::npos) << "no empty resource either";
  const std::string eps = Slurp(Write(frame, VectorFormat::Eps, "flat.eps"));
  EXPECT_EQ(eps.find("shfill"), std::string::npos);
  EXPECT_NE(eps.find("%%LanguageLevel: 2"), std::string::npos);
  const std::string svg = Slurp(Write(frame, VectorFormat::Svg, "flat.svg"));
  EXPECT_EQ(svg.find("Gradient"), std::string::npos);
  // One colour a triangle: many paths of plain fills.
  const std::vector<vector_tools::SvgFill> fills = vector_tools::SvgFills(svg);
  const auto paths = std::count_if(fills.begin(), fills.end(), [](const vector_tools::SvgFill& f) { return !f.colour.empty(); });
  EXPECT_GT(paths, 200);
}

TEST(SmoothVector, EpsIsLevel3WithShadingsThatGhostscriptPaints) {
  const Frame frame = SphereFrame(Sphere(12, true));
  const fs::path path = Write(frame, VectorFormat::Eps, "sphere.eps");
  const std::string eps = Slurp(path);
  EXPECT_NE(eps.find("%%LanguageLevel: 3"), std::string::npos);
  EXPECT_NE(eps.find("/ShadingType 4"), std::string::npos);
  EXPECT_NE(eps.find("shfill"), std::string::npos);
  if (!HasTool("gs")) GTEST_SKIP() << "ghostscript is not installed";
  const Image picture = Rasterise(path, VectorFormat::Eps);
  ASSERT_EQ(picture.width, kWidth);
  // The point facing the light (orthographic: its image is the light's x and y).
  const P3d p = frame.view.ToPixel(P3d(kLight), kWidth, kHeight);
  const auto pixel = picture.Pixel(static_cast<int>(p.x), static_cast<int>(p.y));
  const Color expected = Expected(Sphere(12, true), kLight);
  EXPECT_NEAR(pixel[0], Level(expected.r), 6);
  EXPECT_NEAR(pixel[1], Level(expected.g), 6);
  EXPECT_NEAR(pixel[2], Level(expected.b), 6);
}

// The largest change of a channel between neighbouring pixels along the row through the centre of
// the highlight (where the half vector between light and eye is the normal), 40 pixels each way.
int LargestStep(const Image& picture) {
  const P3d centre = TopView().ToPixel(P3d((kLight + V3d(0, 0, 1)).Normalized()), kWidth, kHeight);
  const int y = static_cast<int>(centre.y);
  int largest = 0;
  for (int x = static_cast<int>(centre.x) - 40; x < static_cast<int>(centre.x) + 40; ++x) {
    const auto a = picture.Pixel(x, y), b = picture.Pixel(x + 1, y);
    for (int k = 0; k < 3; ++k) largest = std::max(largest, std::abs(a[k] - b[k]));
  }
  return largest;
}

// Across the highlight of a coarse sphere, flat facets jump by 40–50 levels from one pixel to the
// next. A Gouraud shading changes by its slope, a few levels a pixel (7 measured in PDF); SVG's
// gradients, each along one direction, leave steps where the highlight's white and the diffuse
// colour change in different directions, about a third of the facets' (13 measured).
TEST(SmoothVector, PdfAndSvgHaveNoBandsAcrossTheHighlight) {
  const Frame smooth = SphereFrame(Sphere(16, true)), flat = SphereFrame(Sphere(16, true, true));
  for (const VectorFormat format : {VectorFormat::Pdf, VectorFormat::Svg}) {
    if (!HasTool(Rasteriser(format))) continue;
    const std::string ext = Extension(format);
    const int shaded = LargestStep(Rasterise(Write(smooth, format, "bands." + ext), format));
    const int faceted = LargestStep(Rasterise(Write(flat, format, "bands_flat." + ext), format));
    EXPECT_LE(shaded, format == VectorFormat::Pdf ? 8 : 16) << ext << ": shaded across (flat: " << faceted << ")";
    EXPECT_GE(faceted, 20) << ext << ": flat facets (the check can tell them apart)";
  }
}

// A translucent smooth sphere (half opaque) over a blue square behind its centre, as poppler
// shows the PDF. Both of the sphere's layers are blended once each, so over the square a pixel
// differs from the same pixel without it by (1 − α)² (square − background) exactly (viewers
// paint a plain `sh` opaque whatever the fill's opacity; the runs are transparency groups). And
// the sphere's disc has no seams where its runs meet.
TEST(SmoothVector, PdfTranslucentSmoothSurfaceShowsWhatLiesBehind) {
  if (!HasTool(Rasteriser(VectorFormat::Pdf))) GTEST_SKIP() << "pdftoppm is missing";
  Mesh sphere = Sphere(16, true);
  constexpr float kAlpha = 0.5f;
  sphere.style.color.a = kAlpha;
  Frame frame = SphereFrame(sphere);
  FilledPolygon square;
  square.loops = {{P3d(-0.4, -0.4, -2), P3d(0.4, -0.4, -2), P3d(0.4, 0.4, -2), P3d(-0.4, 0.4, -2)}};
  square.style.color = Color(0.1f, 0.2f, 0.9f);
  frame.Add(square);
  const Image pdf = Rasterise(Write(frame, VectorFormat::Pdf, "translucent.pdf"), VectorFormat::Pdf);
  const Image alone = Rasterise(Write(SphereFrame(sphere), VectorFormat::Pdf, "translucent_alone.pdf"), VectorFormat::Pdf);
  ASSERT_EQ(pdf.width, kWidth);
  ASSERT_EQ(alone.width, kWidth);
  const auto background = alone.Pixel(2, 2);
  const float square_levels[3] = {0.1f * 255, 0.2f * 255, 0.9f * 255};
  // Inside the square, which spans ±0.4 of the view's 2.5 units: ±64 pixels about the centre.
  for (const auto& [x, y] : {std::pair{200, 200}, {160, 170}, {240, 230}, {175, 235}, {150, 250}}) {
    const auto p = pdf.Pixel(x, y), a = alone.Pixel(x, y);
    for (int k = 0; k < 3; ++k) {
      const float expected = (1 - kAlpha) * (1 - kAlpha) * (square_levels[k] - static_cast<float>(background[k]));
      EXPECT_NEAR(int{p[k]} - int{a[k]}, expected, 6) << "(" << x << ", " << y << ") channel " << k << ": " << int{p[k]}
                                                      << " over the square, " << int{a[k]} << " without it";
    }
  }
  // Seams: the sphere's neighbouring pixels differ by a few levels across its highlight, and its
  // pieces are painted in a few groups (its far half, its near half), not one a piece.
  EXPECT_LE(LargestStep(alone), 12) << "the translucent sphere's largest step between neighbouring pixels";
  const std::string content = InflatePdfStreams(Slurp(Folder() / "translucent_alone.pdf"));
  const std::regex group(R"(/G\d+ Do)");
  const auto groups = std::distance(std::sregex_iterator(content.begin(), content.end(), group), std::sregex_iterator());
  EXPECT_GE(groups, 2);
  EXPECT_LE(groups, 4) << "groups for the sphere's " << sphere.indices.size() / 3 << " triangles";
}

// ---- SVG ---------------------------------------------------------------------------------------

vector::ShadedPiece Piece(const std::vector<vector::PixelPoint>& corners, const std::vector<Color>& colors) {
  return {corners, colors, {vector::PathPaint::FillNonZero, colors[0], 0, 0.5}};
}

TEST(SvgGradient, ExactWhereTheColourIsOneScalarTimesABase) {
  // Colour = s · (0.8, 0.4, 0.2) with s affine in the page: exact along its gradient.
  const Color base(0.8f, 0.4f, 0.2f);
  const auto colour = [&](Real x, Real y) {
    const float s = static_cast<float>(0.3 + 0.01 * x + 0.02 * y);
    return Color(base.r * s, base.g * s, base.b * s);
  };
  const std::vector<vector::PixelPoint> corners = {{10, 10, 0}, {30, 12, 0}, {14, 25, 0}};
  const std::vector<Color> colors = {colour(10, 10), colour(30, 12), colour(14, 25)};
  const vector::SvgGradient g(Piece(corners, colors));
  ASSERT_FALSE(g.flat);
  // Along (1, 2)/√5, from the corner of least s to that of most.
  const Real dx = g.x2 - g.x1, dy = g.y2 - g.y1;
  // (The colours are floats: exact to about 1e-7 of the range.)
  EXPECT_NEAR((dx * 2 - dy * 1) / std::hypot(dx, dy), 0, 1e-5) << "the direction of steepest change";
  EXPECT_NEAR((g.x1 - 10) * 1 + (g.y1 - 10) * 2, 0, 1e-4) << "starts level with (10, 10)";
  EXPECT_NEAR((g.x2 - 14) * 1 + (g.y2 - 25) * 2, 0, 1e-4) << "ends level with (14, 25)";
  EXPECT_NEAR(g.from.r, colour(10, 10).r, 1e-6);
  EXPECT_NEAR(g.from.b, colour(10, 10).b, 1e-6);
  EXPECT_NEAR(g.to.g, colour(14, 25).g, 1e-6);
  EXPECT_NEAR(g.to.r, colour(14, 25).r, 1e-6);
}

TEST(SvgGradient, UnderALevelIsFlat) {
  const std::vector<vector::PixelPoint> corners = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
  const Color c(0.5f, 0.5f, 0.5f);
  EXPECT_TRUE(vector::SvgGradient(Piece(corners, {c, Color(0.5f + 0.5f / 255, 0.5f, 0.5f), c})).flat);
  EXPECT_FALSE(vector::SvgGradient(Piece(corners, {c, Color(0.5f + 3.0f / 255, 0.5f, 0.5f), c})).flat);
}

// Every gradient of the SVG of a sphere without highlight (its colours one scalar times the base)
// carries the colours at the extreme corners of its path, where these are vertices of the mesh.
TEST(SmoothVector, SvgGradientsCarryTheColoursAtTheExtremeCorners) {
  const Mesh sphere = Sphere(12, false);
  const Frame frame = SphereFrame(sphere);
  const std::string svg = Slurp(Write(frame, VectorFormat::Svg, "sphere.svg"));
  const std::vector<vector_tools::SvgFill> fills = vector_tools::SvgFills(svg);
  std::set<std::string> gradients;
  for (const vector_tools::SvgFill& f : fills)
    if (!f.gradient.empty()) gradients.insert(f.gradient);
  ASSERT_GT(gradients.size(), 100u);
  int checked = 0;
  for (const vector_tools::SvgFill& f : fills) {
    if (f.gradient.empty()) continue;
    const std::string& id = f.gradient;
    const auto [x1, y1, x2, y2] = std::array<Real, 4>{f.linear.x1, f.linear.y1, f.linear.x2, f.linear.y2};
    // The path's corners, and which lie lowest and highest along the gradient.
    std::vector<std::pair<Real, Real>> corners;
    for (const auto& loop : f.loops) corners.insert(corners.end(), loop.begin(), loop.end());
    ASSERT_GE(corners.size(), 3u);
    const auto t = [&](const std::pair<Real, Real>& c) { return (c.first - x1) * (x2 - x1) + (c.second - y1) * (y2 - y1); };
    const auto [low, high] = std::minmax_element(corners.begin(), corners.end(), [&](auto& a, auto& b) { return t(a) < t(b); });
    // In pixels along the gradient: it spans the corners (its own ends at the extreme ones, or a
    // template's line of colours beyond them), so that no corner takes a padded colour.
    const Real length = std::hypot(x2 - x1, y2 - y1);
    EXPECT_GE(t(*low) / length, -0.05) << id << ": starts at or before the lowest corner";
    EXPECT_LE(t(*high) / length, length + 0.05) << id << ": ends at or after the highest corner";
    const V3d* n_low = VertexAt(sphere, frame.view, low->first, low->second);
    const V3d* n_high = VertexAt(sphere, frame.view, high->first, high->second);
    if (!n_low || !n_high) continue;
    ++checked;
    const Color c_low = Expected(sphere, *n_low), c_high = Expected(sphere, *n_high);
    // Within a level of its own stops, and half a level more where it takes a template's line of
    // colours (SvgSink::kLineSlack).
    const std::array<Real, 3> at_low = f.linear.At(low->first, low->second), at_high = f.linear.At(high->first, high->second);
    EXPECT_NEAR(at_low[0], Level(c_low.r), 1.5) << id;
    EXPECT_NEAR(at_low[1], Level(c_low.g), 1.5) << id;
    EXPECT_NEAR(at_high[0], Level(c_high.r), 1.5) << id;
    EXPECT_NEAR(at_high[2], Level(c_high.b), 1.5) << id;
  }
  EXPECT_GT(checked, 100);
}

// The figure reached (656,695 bytes for 4,512 visible triangles, 145.5 B; the SVG grows past it
// only if the encoding or the choice between bands and gradients gets worse).
constexpr double kSphereBytesATriangle = 150;

// The triangles of a sphere seen in the orthographic top view that face the eye (a convex
// surface: those whose centroid is on the near half).
std::size_t FrontTriangles(const Mesh& mesh) {
  std::size_t count = 0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    count += mesh.vertices[mesh.indices[t]].z + mesh.vertices[mesh.indices[t + 1]].z + mesh.vertices[mesh.indices[t + 2]].z > 0;
  return count;
}

// A diffusely lit surface of one base colour has its colours on one line in RGB (one scalar times
// the base): its gradients take their stops from one template and write only their ends.
TEST(SmoothVector, SvgGradientsOfOneBaseColourInheritTheStopsOfOneLine) {
  const std::string svg = Slurp(Write(SphereFrame(Sphere(24, false)), VectorFormat::Svg, "line_sphere.svg"));
  const std::regex own(R"re(<linearGradient id="[A-Za-z0-9]+" href="#[A-Za-z0-9]+" x1[^>]*><stop)re");
  const std::regex inherited(R"re(<linearGradient id="[A-Za-z0-9]+" href="#[A-Za-z0-9]+" x1[^>]*/>)re");
  const std::regex line(R"re(<linearGradient id="[A-Za-z0-9]+" gradientUnits="userSpaceOnUse"><stop)re");
  const auto count = [&](const std::regex& r) { return std::distance(std::sregex_iterator(svg.begin(), svg.end(), r), std::sregex_iterator()); };
  const auto with_stops = count(own), without = count(inherited);
  EXPECT_GT(without, 100) << "gradients on the line";
  // Those with their own stops are steep ones along the silhouette, where the line's gradient
  // would go on darkening under the seam beyond the piece.
  EXPECT_LE(with_stops * 5, without) << with_stops << " gradients with stops of their own";
  EXPECT_LE(count(line), 2) << "one line (two where the rounded stops of the first miss a piece)";
}

// The bytes the SVG of a shaded sphere with a highlight takes a visible triangle (the figure this
// encoding reaches: gradients on one line of colours and of their own in the highlight, bands
// where the colour changes by at most four levels across a piece).
TEST(SmoothVector, SvgOfAShadedSphereTakesAtMostItsBytesAVisibleTriangle) {
  const Mesh sphere = Sphere(48, true);
  const fs::path file = Write(SphereFrame(sphere), VectorFormat::Svg, "budget_sphere.svg");
  const auto bytes = static_cast<double>(fs::file_size(file));
  const auto triangles = static_cast<double>(FrontTriangles(sphere));
  ASSERT_GT(triangles, 4000);
  EXPECT_LE(bytes / triangles, kSphereBytesATriangle) << bytes << " bytes, " << triangles << " visible triangles";
}

}  // namespace
}  // namespace og
