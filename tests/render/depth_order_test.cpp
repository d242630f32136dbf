// The visibility order of 3D frames in the vector path (BspOrder): cases where a sort by mean depth
// paints the wrong shape in front, checked at pixels where the front shape is known by hand, in
// the Cairo PNG (the vector path), in SVG read back by librsvg, and in the z-buffered OpenGL image.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <string>

#include "og/render/headless_gl.h"
#include "og/render/image.h"
#include "og/render/vector_writer.h"
#include "vector_tools.h"

namespace og {
namespace {

constexpr int kWidth = 320, kHeight = 240;
constexpr Real kStdOffset = 0.001;  // STD_OFFSET of og/geo3d/drawing3d.h

// The viewer on the z axis looking down at the origin, in perspective or orthographic.
Frame TopView(bool ortho) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = {0, 0, 30};
  frame.view.camera.target = {0, 0, 0};
  frame.view.camera.up = {0, 1, 0};
  frame.view.camera.ortho = ortho;
  frame.view.camera.ortho_height = 16;
  frame.background = PureWhite;
  return frame;
}

Mesh Triangles(std::vector<P3d> vertices, const Color& color) {
  Mesh mesh;
  mesh.vertices = std::move(vertices);
  for (std::uint32_t i = 0; i < mesh.vertices.size(); ++i) mesh.indices.push_back(i);
  mesh.style.color = color;
  return mesh;
}

// A long thin triangle, its base (1.6 wide) at `base` and its apex at `apex`, falling from z = 1 at
// the base to z = −1 at the apex (all three spears have the same mean depth).
Mesh Spear(P2d base, P2d apex, const Color& color) {
  const V2d d = apex - base;
  const V2d across = V2d(-d.y, d.x) * (0.8 / d.Length());
  return Triangles({{base.x - across.x, base.y - across.y, 1}, {base.x + across.x, base.y + across.y, 1}, {apex.x, apex.y, -1}},
                   color);
}

Polyline Line(const P3d& a, const P3d& b, const Color& color, Real offset = 0) {
  Polyline line;
  line.points = {a, b};
  line.style.color = color;
  line.style.weight = 6;
  line.style.offset = static_cast<float>(offset);
  return line;
}

enum class Hue { Red, Green, Blue, Other };
const char* Name(Hue h) { return h == Hue::Red ? "red" : h == Hue::Green ? "green" : h == Hue::Blue ? "blue" : "other"; }

// The dominant channel of a shaded pure colour (flat shading in the vector path, smooth in GL).
Hue HueOf(const std::array<std::uint8_t, 4>& p) {
  const int r = p[0], g = p[1], b = p[2];
  if (r > g + 50 && r > b + 50) return Hue::Red;
  if (g > r + 50 && g > b + 50) return Hue::Green;
  if (b > r + 50 && b > g + 50) return Hue::Blue;
  return Hue::Other;
}

struct Probe {
  P3d world;  // a point of the shape expected in front
  Hue hue;
};

// The pictures of the frame, each with the expected hue at every probe.
void ExpectInFront(const Frame& frame, const std::vector<Probe>& probes, const std::string& name, bool with_gl = true) {
  const std::filesystem::path png = vector_tools::Folder() / (name + ".png");
  const std::filesystem::path svg = vector_tools::Folder() / (name + ".svg");
  WriteVector(frame, kWidth, kHeight, VectorFormat::CairoPng, png.string());
  WriteVector(frame, kWidth, kHeight, VectorFormat::Svg, svg.string());
  static HeadlessGl gl(kWidth, kHeight);
  std::vector<std::pair<const char*, Image>> images;
  images.emplace_back("vector path (Cairo PNG)", vector_tools::Rasterise(png, VectorFormat::CairoPng));
  if (vector_tools::HasTool("rsvg-convert")) images.emplace_back("SVG", vector_tools::Rasterise(svg, VectorFormat::Svg));
  if (with_gl) images.emplace_back("OpenGL", gl.Render(frame));
  if (const char* dir = std::getenv("OG_RENDER_PNG_DIR"))  // to look at what the tests draw
    for (std::size_t k = 0; k < images.size(); ++k) WritePng(images[k].second, std::string(dir) + "/" + name + "_" + std::to_string(k) + ".png");
  for (const auto& [what, image] : images)
    for (const Probe& probe : probes) {
      const P3d p = frame.view.ToPixel(probe.world, kWidth, kHeight);
      const Hue hue = HueOf(image.Pixel(static_cast<int>(p.x), static_cast<int>(p.y)));
      EXPECT_EQ(hue, probe.hue) << name << ", " << what << ": at (" << probe.world.x << ", " << probe.world.y << ", "
                                << probe.world.z << ") " << Name(hue) << " instead of " << Name(probe.hue);
    }
}

class DepthOrder : public ::testing::TestWithParam<bool> {
 protected:
  Frame frame_ = TopView(GetParam());
  std::string Name(const char* what) const { return std::string(what) + (GetParam() ? "_ortho" : "_perspective"); }
};

// Two triangles in the planes z = x/2 and z = −x/2, with the same outline on screen and the same
// mean depth: each pierces the other along x = 0, so no order of the whole triangles is right.
TEST_P(DepthOrder, IntersectingTrianglesShowEachInFrontOnItsSide) {
  frame_.Add(Triangles({{-4, -4, -2}, {4, -4, 2}, {0, 4, 0}}, Red));
  frame_.Add(Triangles({{-4, -4, 2}, {4, -4, -2}, {0, 4, 0}}, Blue));
  ExpectInFront(frame_, {{{1.5, -1, 0.75}, Hue::Red}, {{-1.5, -1, 0.75}, Hue::Blue}}, Name("intersecting"));
}

// 2,000 lines through one point make too many overlapping pairs for the topological sort, which
// then leaves the whole frame to the BSP tree: the piercing triangles still come out right.
TEST_P(DepthOrder, ManyLinesThroughOnePointLeaveTheOrderToTheBspTree) {
  frame_.Add(Triangles({{-4, -4, -2}, {4, -4, 2}, {0, 4, 0}}, Red));
  frame_.Add(Triangles({{-4, -4, 2}, {4, -4, -2}, {0, 4, 0}}, Blue));
  for (int k = 0; k < 2000; ++k) {
    const Real angle = 2 * PI * k / 2000;
    Polyline spoke = Line({6, 5, 0}, {6 + std::cos(angle), 5 + std::sin(angle), 0.5 * std::sin(3 * angle)}, Green);
    spoke.style.weight = 1;
    frame_.Add(spoke);
  }
  ExpectInFront(frame_, {{{1.5, -1, 0.75}, Hue::Red}, {{-1.5, -1, 0.75}, Hue::Blue}, {{6, 5, 0}, Hue::Green}},
                Name("pile_up"));
}

// A long triangle reaching far back has the farther mean depth (−4), but where a small triangle
// (mean depth 0) lies under it, it is in front (z = 2 there).
TEST_P(DepthOrder, LongTriangleInFrontOfASmallOneWithANearerMeanDepth) {
  frame_.Add(Triangles({{-5, -2, 4}, {-5, 2, 4}, {7, 0, -20}}, Red));
  frame_.Add(Triangles({{-4.8, -0.7, 0}, {-3.2, -0.7, 0}, {-4, 1, 0}}, Blue));
  ExpectInFront(frame_, {{{-4, 0, 2}, Hue::Red}, {{-4, 0.6, 2}, Hue::Red}}, Name("long_small"));
}

// Three spears along the sides of a triangle a, b, c, from before one corner to beyond the next:
// at every corner the spear that starts there (z ≈ 0.83) lies over the one that passes on toward
// its apex (z ≈ −0.31), a cycle that only splitting can paint.
TEST_P(DepthOrder, CyclicOverlapOfThreeTriangles) {
  const P2d a(-4, -2.3), b(4, -2.3), c(0, 4.6);
  const auto along = [](P2d from, P2d to, Real t) { return from + (to - from) * t; };
  frame_.Add(Spear(along(a, b, -0.15), along(a, b, 1.6), Red));
  frame_.Add(Spear(along(b, c, -0.15), along(b, c, 1.6), Green));
  frame_.Add(Spear(along(c, a, -0.15), along(c, a, 1.6), Blue));
  ExpectInFront(frame_, {{{b.x, b.y, 0.83}, Hue::Green}, {{c.x, c.y, 0.83}, Hue::Blue}, {{a.x, a.y, 0.83}, Hue::Red}},
                Name("cyclic"));
}

// A thick line through a triangle in z = 0: in front of it on one side, hidden on the other.
TEST_P(DepthOrder, SegmentPassingThroughATriangle) {
  frame_.Add(Line({-5, 0, 2}, {5, 0, -2}, Blue));
  frame_.Add(Triangles({{-6, -5, 0}, {6, -5, 0}, {0, 6, 0}}, Red));
  ExpectInFront(frame_, {{{-2.5, 0, 1}, Hue::Blue}, {{2.5, 0, -1}, Hue::Red}, {{-2.5, -2, 0}, Hue::Red}},
                Name("segment_through"));
}

// A thick line on a plane that recedes steeply (z = 3 y), a little behind it as a chord of a
// curve on a curved surface may be: where the plane comes nearer across the line's width it would
// cover half of the line (in OpenGL) or all of it (in the vector path), but the faces are placed
// behind lines moved back by the widest line's reach times their depth slope, so the line shows
// whole in every picture; a line a clear distance behind the plane stays hidden.
TEST_P(DepthOrder, ThickLineInASteepPlaneShowsItsWholeWidth) {
  const auto on_plane = [](Real x, Real y) { return P3d(x, y, 3 * y); };
  Polyline on = Line(on_plane(-5, 0) - V3d(0, 0, 0.1), on_plane(5, 0) - V3d(0, 0, 0.1), Blue);
  on.style.weight = 12;  // 4 pixels wide; 1.5 units of depth across it
  frame_.Add(on);
  Polyline behind = Line({-5, 2, 3}, {5, 2, 3}, Blue);  // 3 units behind the plane
  behind.style.weight = 12;
  frame_.Add(behind);
  frame_.Add(Triangles({on_plane(-8, -5), on_plane(8, -5), on_plane(8, 5), on_plane(-8, -5), on_plane(8, 5), on_plane(-8, 5)},
                       Red));
  ExpectInFront(frame_,
                {{on_plane(2, -0.07), Hue::Blue}, {on_plane(2, 0), Hue::Blue}, {on_plane(2, 0.07), Hue::Blue},
                 {on_plane(2, 2), Hue::Red}},
                Name("line_in_steep_plane"));
}

// Two lines crossing on screen, no surface in the frame (so neither is cut into pieces): the long
// one reaches far back (mean depth −4) but where it crosses the short one (depth −1) it lies at
// depth 0, in front.
TEST_P(DepthOrder, CrossingLinesAreOrderedWhereTheyCross) {
  frame_.Add(Line({-6, 0, 2}, {6, 0, -10}, Blue));
  frame_.Add(Line({-4, -5, -1}, {-4, 5, -1}, Green));
  ExpectInFront(frame_, {{{-4, 0, 0}, Hue::Blue}, {{-4, 3, -1}, Hue::Green}, {{2, 0, -6}, Hue::Blue}},
                Name("crossing_lines"));
}

// Two lines drawn on each other (the second a part of the first, its mean depth farther): the one
// drawn later is on top, as a depth buffer's "less or equal" paints it. (In OpenGL the two
// interpolate their depths from other ends, so rounding decides pixel by pixel there.)
TEST_P(DepthOrder, CoincidentLinesShowTheLaterOnTop) {
  frame_.Add(Line({-6, 0, 2}, {6, 0, -2}, Blue));
  frame_.Add(Line({0, 0, 0}, {6, 0, -2}, Green));
  frame_.Add(Line({-6, 3, 2}, {0, 3, 0}, Green));
  frame_.Add(Line({-6, 3, 2}, {6, 3, -2}, Blue));
  ExpectInFront(frame_, {{{3, 0, -1}, Hue::Green}, {{-3, 0, 1}, Hue::Blue}, {{-3, 3, 1}, Hue::Blue}}, Name("coincident_lines"),
                false);
}

// A sphere of radius `r` about the origin, `rows` bands of latitude by 2 × `rows` of longitude.
Mesh Sphere(Real r, int rows, const Color& color) {
  Mesh mesh;
  for (int i = 0; i <= rows; ++i)
    for (int j = 0; j <= 2 * rows; ++j) {
      const Real theta = PI * i / rows, phi = PI * j / rows;
      const V3d n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      mesh.vertices.push_back(P3d(0, 0, 0) + n * r);
      mesh.normals.push_back(n);
    }
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * (2 * rows + 1) + j); };
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < 2 * rows; ++j)
      mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
  mesh.style.color = color;
  return mesh;
}

// A curve on a surface traced with a fine step, as a curvature line to 1e-8 is (hundreds of
// points a pixel): its segments piled up so that the order's search for overlapping pairs gave up
// and left the frame to the BSP tree, whose leaves and halves along the view rays go by mean
// depth and painted faces over parts of the line. It shows whole, as on a depth buffer.
TEST_P(DepthOrder, FinelyTracedCurveOnASphereShowsWhole) {
  frame_.Add(Sphere(6, 48, Red));
  Polyline circle;
  const Real theta = 0.8, z = 6 * std::cos(theta), rho = 6 * std::sin(theta);
  for (int k = 0; k < 300000; ++k) {
    const Real phi = 2 * PI * k / 300000;
    circle.points.push_back({rho * std::cos(phi), rho * std::sin(phi), z});
  }
  circle.closed = true;
  circle.style.color = Blue;
  circle.style.weight = 6;
  frame_.Add(circle);
  std::vector<Probe> probes;
  for (int k = 0; k < 48; ++k) {
    const Real phi = 2 * PI * (k + 0.25) / 48;
    probes.push_back({{rho * std::cos(phi), rho * std::sin(phi), z}, Hue::Blue});
  }
  ExpectInFront(frame_, probes, Name("fine_curve_on_sphere"));
}

// Translucent triangles: the far one is painted first, so the near one's colour dominates.
// (OpenGL blends translucent items in frame order, so it is no reference here.)
TEST_P(DepthOrder, TranslucentShapesBackToFront) {
  Mesh near = Triangles({{-4, -4, 1}, {4, -4, 1}, {0, 4, 1}}, Red);
  Mesh far = Triangles({{-4, -4, -1}, {4, -4, -1}, {0, 4, -1}}, Blue);
  near.style.color.a = far.style.color.a = 0.7f;
  frame_.Add(near);
  frame_.Add(far);
  ExpectInFront(frame_, {{{0, -1, 1}, Hue::Red}}, Name("translucent"), false);
}

// ---- coplanar shapes and lines on faces: the vector path alone (a depth buffer ties there) -----

Hue VectorHueAt(const Frame& frame, const P3d& world, const std::string& name) {
  const std::filesystem::path png = vector_tools::Folder() / (name + ".png");
  WriteVector(frame, kWidth, kHeight, VectorFormat::CairoPng, png.string());
  const Image image = vector_tools::Rasterise(png, VectorFormat::CairoPng);
  const P3d p = frame.view.ToPixel(world, kWidth, kHeight);
  return HueOf(image.Pixel(static_cast<int>(p.x), static_cast<int>(p.y)));
}

// Two overlapping triangles in the tilted plane z = 0.3 x: the later one is on top, even where
// the first has the nearer mean depth (the small blue triangle lies at the near end).
TEST_P(DepthOrder, CoplanarTrianglesKeepTheirDrawingOrder) {
  const auto on_plane = [](Real x, Real y) { return P3d(x, y, 0.3 * x); };
  const Mesh big = Triangles({on_plane(-5, -4), on_plane(5, -4), on_plane(0, 5)}, Red);
  const Mesh small = Triangles({on_plane(1, -3), on_plane(3, -3), on_plane(2, -1)}, Blue);
  const P3d inside = on_plane(2, -2.5);
  Frame first_small = frame_;
  first_small.Add(small);
  first_small.Add(big);
  EXPECT_EQ(VectorHueAt(first_small, inside, Name("coplanar_small_first")), Hue::Red);
  Frame first_big = frame_;
  first_big.Add(big);
  first_big.Add(small);
  EXPECT_EQ(VectorHueAt(first_big, inside, Name("coplanar_big_first")), Hue::Blue);
}

// An edge drawn on a tilted face with the standard offset toward the eye shows, although it is
// drawn before the face; without the offset, lying in the face and drawn after it, it shows too.
TEST_P(DepthOrder, EdgeWithTheStandardOffsetOnAFaceIsVisible) {
  const auto on_plane = [](Real x, Real y) { return P3d(x, y, 0.5 * x - 0.2 * y); };
  const Mesh face = Triangles({on_plane(-5, -4), on_plane(5, -4), on_plane(0, 5)}, Red);
  const P3d middle = on_plane(0, -1);
  Frame offset = frame_;
  offset.Add(Line(on_plane(-3, -1), on_plane(3, -1), Blue, kStdOffset));
  offset.Add(face);
  EXPECT_EQ(VectorHueAt(offset, middle, Name("edge_offset")), Hue::Blue);
  Frame later = frame_;
  later.Add(face);
  later.Add(Line(on_plane(-3, -1), on_plane(3, -1), Blue));
  EXPECT_EQ(VectorHueAt(later, middle, Name("edge_drawn_later")), Hue::Blue);
}

INSTANTIATE_TEST_SUITE_P(Views, DepthOrder, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& info) { return info.param ? "Ortho" : "Perspective"; });

}  // namespace
}  // namespace og
