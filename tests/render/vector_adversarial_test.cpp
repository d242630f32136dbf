// 3D frames that painters' algorithms get wrong — interlocking tori, bars overlapping in a cycle, a
// line through a cube, intersecting surfaces, and the cases of matplotlib issues #29060 and #12620
// and three.js issues #22150 and #6887 — drawn as SVG (read back by librsvg) and PDF (by poppler):
// each differs from the CPU renderer's picture of the same frame in at most 0.2 % of the pixels
// outside a one-pixel band along the edges of either picture (vector_tools::DifferOutsideEdges).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "og/render/cpu_renderer.h"
#include "og/render/image.h"
#include "og/render/vector_writer.h"
#include "vector_tools.h"

namespace og {
namespace {

constexpr int kWidth = 320, kHeight = 240;
// Colours closer than this (grey levels, in every channel) are the same; shading that the vector
// path rounds differently stays within it, a face or line that is missing does not.
constexpr int kThreshold = 40;
constexpr double kMaxShare = 0.002;

Frame View3d(const P3d& eye, const P3d& target = {0, 0, 0}) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = eye;
  frame.view.camera.target = target;
  frame.view.camera.up = {0, 0, 1};
  frame.light = {1, 2, 3};
  frame.background = PureWhite;
  return frame;
}

Style Colored(const Color& c, float weight = 1) {
  Style s;
  s.color = c;
  s.weight = weight;
  return s;
}

Polyline Line(const P3d& a, const P3d& b, const Color& c, float weight) { return {{a, b}, false, Colored(c, weight)}; }

// A grid of u × v quads of the surface f( s, t ), s and t in [0, 1], flat (no normals).
template <class F>
Mesh Grid(int u, int v, const Color& c, F f) {
  Mesh mesh;
  for (int i = 0; i <= u; ++i)
    for (int j = 0; j <= v; ++j) mesh.vertices.push_back(f(static_cast<Real>(i) / u, static_cast<Real>(j) / v));
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * (v + 1) + j); };
  for (int i = 0; i < u; ++i)
    for (int j = 0; j < v; ++j)
      mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
  mesh.style = Colored(c);
  return mesh;
}

// A torus about the axis `axis` (0: x, 2: z) through `centre`, radii `big` and `small`.
Mesh Torus(const P3d& centre, int axis, Real big, Real small, const Color& c) {
  return Grid(48, 24, c, [&](Real s, Real t) {
    const Real a = 2 * PI * s, b = 2 * PI * t, r = big + small * std::cos(b);
    const V3d in_plane(r * std::cos(a), r * std::sin(a), small * std::sin(b));
    return axis == 2 ? centre + in_plane : centre + V3d(in_plane.z, in_plane.x, in_plane.y);
  });
}

// The box with opposite corners `lo` and `hi`, its faces turned by `angle` about the z axis
// through `pivot`.
Mesh Box(const P3d& lo, const P3d& hi, const Color& c, Real angle = 0, const P3d& pivot = {0, 0, 0}) {
  Mesh mesh;
  for (int k = 0; k < 8; ++k) {
    const P3d p(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
    const Real x = p.x - pivot.x, y = p.y - pivot.y;
    mesh.vertices.push_back({pivot.x + x * std::cos(angle) - y * std::sin(angle), pivot.y + x * std::sin(angle) + y * std::cos(angle), p.z});
  }
  mesh.indices = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
  mesh.style = Colored(c);
  return mesh;
}

// A long bar from `a` to `b` (its ends' centres), `w` wide and `h` high.
Mesh Bar(const P3d& a, const P3d& b, Real w, Real h, const Color& c) {
  const V3d d = b - a;
  const V3d across = V3d(-d.y, d.x, 0) * (0.5 * w / std::hypot(d.x, d.y));
  const V3d up(0, 0, 0.5 * h);
  Mesh mesh;
  for (int k = 0; k < 8; ++k) mesh.vertices.push_back((k & 1 ? b : a) + across * (k & 2 ? 1 : -1) + up * (k & 4 ? 1 : -1));
  mesh.indices = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
  mesh.style = Colored(c);
  return mesh;
}

Mesh Ball(const P3d& centre, Real r, const Color& c) {
  return Grid(16, 8, c, [&](Real s, Real t) {
    const Real a = 2 * PI * s, b = PI * (t - 0.5);
    return centre + V3d(r * std::cos(a) * std::cos(b), r * std::sin(a) * std::cos(b), r * std::sin(b));
  });
}

struct Case {
  std::string name;
  Frame frame;
};

std::vector<Case> AdversarialCases() {
  std::vector<Case> cases;
  {  // two interlocking tori: each passes through the other's hole
    Frame f = View3d({10, -14, 9}, {1.5, 0, 0});
    f.Add(Torus({0, 0, 0}, 2, 3, 0.8, Color{0.9f, 0.7f, 0.2f}));
    f.Add(Torus({3, 0, 0}, 0, 3, 0.8, Color{0.3f, 0.5f, 0.9f}));
    cases.push_back({"interlocking_tori", f});
  }
  {  // three bars, each lying over the next: no order of the whole bars is right
    Frame f = View3d({0, -4, 26}, {0, 0.5, 0});
    const P2d corner[3] = {{-4, -2.3}, {4, -2.3}, {0, 4.6}};
    const Color colour[3] = {Color{0.9f, 0.3f, 0.2f}, Color{0.3f, 0.8f, 0.3f}, Color{0.3f, 0.4f, 0.9f}};
    for (int k = 0; k < 3; ++k) {
      const P2d p = corner[k], q = corner[(k + 1) % 3];
      const P2d from = p + (q - p) * -0.2, to = p + (q - p) * 1.2;
      f.Add(Bar({from.x, from.y, 1}, {to.x, to.y, -1}, 1.2, 0.5, colour[k]));
    }
    cases.push_back({"three_bars", f});
  }
  {  // a thick line through a cube: in front of it on one side, inside and behind on the other
    Frame f = View3d({9, -12, 7});
    f.Add(Box({-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5}, Color{0.8f, 0.8f, 0.6f}));
    f.Add(Line({-5, -4, -2}, {5, 4, 2}, Color{0.8f, 0.1f, 0.1f}, 8));
    cases.push_back({"line_through_cube", f});
  }
  {  // two curved surfaces crossing along a curve
    Frame f = View3d({8, -10, 7});
    f.Add(Grid(24, 24, Color{0.9f, 0.6f, 0.3f}, [](Real s, Real t) {
      const Real x = 4 * s - 2, y = 4 * t - 2;
      return P3d(x, y, (x * x + y * y) / 4 - 1);
    }));
    f.Add(Grid(24, 24, Color{0.4f, 0.6f, 0.9f}, [](Real s, Real t) {
      const Real x = 4 * s - 2, y = 4 * t - 2;
      return P3d(x, y, (x * x - y * y) / 4);
    }));
    cases.push_back({"intersecting_surfaces", f});
  }
  {  // matplotlib #29060: the planes z = 0 and z = y over [−1, 1]², crossing along y = 0
    Frame f = View3d({3, -4, 2.5});
    f.Add(Grid(1, 1, Color{0.3f, 0.5f, 0.8f}, [](Real s, Real t) { return P3d(2 * s - 1, 2 * t - 1, 0); }));
    f.Add(Grid(1, 1, Color{0.9f, 0.5f, 0.2f}, [](Real s, Real t) { return P3d(2 * s - 1, 2 * t - 1, 2 * t - 1); }));
    cases.push_back({"matplotlib_29060", f});
  }
  {  // matplotlib #12620: a white square with black edges in z = 0, a segment standing on it, two
     // points above it
    Frame f = View3d({12, -9, 8}, {2.5, 2.5, 1});
    f.Add(Grid(1, 1, Color{0.95f, 0.95f, 0.95f}, [](Real s, Real t) { return P3d(5 * s, 5 * t, 0); }));
    f.Add(Polyline{{{0, 0, 0}, {0, 5, 0}, {5, 5, 0}, {5, 0, 0}}, true, Colored(Black, 2)});
    f.Add(Line({2, 2, 0}, {2, 2, 4}, PureRed, 4));
    f.Add(Ball({1, 1, 1}, 0.15, PureRed));
    f.Add(Ball({3, 3, 3}, 0.15, PureRed));
    cases.push_back({"matplotlib_12620", f});
  }
  // three.js #22150: the unit cube about the origin and the line (1, 0, 0) – (0, 0, 2), which
  // passes in front of it without touching it, from several sides
  const P3d eyes[3] = {{3, -4, 2}, {-2, -4, 1}, {4, 1, 3}};
  for (int k = 0; k < 3; ++k) {
    Frame f = View3d(eyes[k], {0.3, 0, 0.5});
    f.Add(Box({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}, Color{0.7f, 0.75f, 0.8f}));
    f.Add(Line({1, 0, 0}, {0, 0, 2}, Color{0.1f, 0.2f, 0.9f}, 6));
    cases.push_back({"threejs_22150_view" + std::to_string(k + 1), f});
  }
  {  // three.js #6887: an elongated box in front of another box
    Frame f = View3d({6, -9, 5});
    f.Add(Box({-1, 1, -1}, {1, 3, 1}, Color{0.6f, 0.7f, 0.9f}));
    f.Add(Box({-4, -0.8, -0.4}, {4, 0, 0.4}, Color{0.9f, 0.7f, 0.5f}, 0.15));
    cases.push_back({"threejs_6887", f});
  }
  return cases;
}

class VectorAdversarial : public ::testing::TestWithParam<VectorFormat> {};

TEST_P(VectorAdversarial, DiffersFromThePngInAtMostATenthOfAPercentOutsideEdges) {
  const VectorFormat format = GetParam();
  if (!vector_tools::HasTool(vector_tools::Rasteriser(format))) GTEST_SKIP() << vector_tools::Rasteriser(format) << " is missing";
  static CpuRenderer cpu;
  for (const Case& c : AdversarialCases()) {
    const Image png = cpu.Render(c.frame, kWidth, kHeight);
    const std::filesystem::path file = vector_tools::Folder() / (c.name + "." + vector_tools::Extension(format));
    WriteVector(c.frame, kWidth, kHeight, format, file.string());
    const Image drawn = vector_tools::Rasterise(file, format);
    ASSERT_EQ(drawn.width, kWidth) << c.name;
    ASSERT_EQ(drawn.height, kHeight) << c.name;
    if (const char* dir = std::getenv("OG_RENDER_PNG_DIR")) {  // to look at both pictures
      WritePng(png, std::string(dir) + "/" + c.name + "_png.png");
      WritePng(drawn, std::string(dir) + "/" + c.name + "_" + vector_tools::Extension(format) + ".png");
    }
    const vector_tools::PictureDifference d = vector_tools::DifferOutsideEdges(png, drawn, kThreshold);
    std::printf("%-24s %s: %5ld of %ld pixels differ outside the edge band (%.3f %%)\n", c.name.c_str(),
                vector_tools::Extension(format), d.differ, d.total, 100 * d.Share());
    EXPECT_LE(d.Share(), kMaxShare) << c.name << " as " << vector_tools::Extension(format) << ": " << d.differ << " pixels";
  }
}

INSTANTIATE_TEST_SUITE_P(Formats, VectorAdversarial, ::testing::Values(VectorFormat::Svg, VectorFormat::Pdf),
                         [](const auto& info) { return std::string(vector_tools::Extension(info.param)); });

// The measure itself: a face missing from one picture is counted, antialiased edges are not.
TEST(DifferOutsideEdges, CountsAMissingAreaButNotTheEdgesAround) {
  Image a(40, 30), b(40, 30);
  for (auto* image : {&a, &b})
    for (std::size_t i = 0; i < image->rgba.size(); ++i) image->rgba[i] = 255;
  const auto paint = [](Image& image, int x0, int x1, int y0, int y1, std::uint8_t grey) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        for (int k = 0; k < 3; ++k) image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4 + k] = grey;
  };
  paint(a, 10, 20, 10, 20, 0);  // a 10 × 10 square in both, b's a pixel wider
  paint(b, 10, 21, 10, 20, 0);
  EXPECT_EQ(vector_tools::DifferOutsideEdges(a, b).differ, 0);
  paint(a, 25, 35, 5, 15, 0);  // only in a: its inside, 8 × 8 pixels, is counted
  const vector_tools::PictureDifference d = vector_tools::DifferOutsideEdges(a, b);
  EXPECT_EQ(d.differ, 64);
  EXPECT_EQ(d.total, 1200);
}

}  // namespace
}  // namespace og
