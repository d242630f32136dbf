// Cast shadows in the renderers: the shadow map of OpenGL and of the CPU rasteriser darken the
// same pixels (the floor under a cube, for a parallel and a central light), and the vector output
// holds the exact shadow polygon on the floor.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "../../src/render/frontend/shadow_polygons.h"
#include "../../src/render/frontend/surface_shadows.h"
#include "og/render/cpu_renderer.h"
#include "og/render/headless_gl.h"
#include "og/render/image.h"
#include "vector_svg_fills.h"
#include "vector_tools.h"

namespace og {
namespace {

constexpr int kWidth = 320, kHeight = 240;
const Color kFloor{0.8f, 0.8f, 0.8f};

Mesh Quad(const std::vector<P3d>& corners, const Color& c) {
  Mesh mesh;
  mesh.vertices = corners;
  mesh.normals.assign(corners.size(), ((corners[1] - corners[0]) ^ (corners[2] - corners[0])).Normalized());
  mesh.indices = {0, 1, 2, 0, 2, 3};
  mesh.style.color = c;
  return mesh;
}

// The cube [−1, 1]² × [1, 3] as six flat quads.
void AddCube(Frame& frame) {
  const Real x0 = -1, x1 = 1, y0 = -1, y1 = 1, z0 = 1, z1 = 3;
  const Color red{0.9f, 0.1f, 0.1f};
  frame.Add(Quad({{x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}}, red));
  frame.Add(Quad({{x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}}, red));
  frame.Add(Quad({{x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}}, red));
  frame.Add(Quad({{x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}}, red));
  frame.Add(Quad({{x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}}, red));
  frame.Add(Quad({{x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}}, red));
}

// A floor with a cube floating above it, lit from (1, 0, 1): the cube's shadow on the floor is
// the rectangle [−4, 0] × [−1, 1] (the bottom square moved by −1 in x, the top one by −3).
Frame CubeOverFloor(bool shadows) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = {6, -22, 16};
  frame.view.camera.target = {-1, 0, 0.5};
  frame.background = PureWhite;
  frame.light = V3d(1, 0, 1);
  frame.shadows = shadows;
  frame.Add(Quad({{-8, -6, 0}, {8, -6, 0}, {8, 6, 0}, {-8, 6, 0}}, kFloor));
  AddCube(frame);
  return frame;
}

int Grey(const Image& image, const P3d& world, const Frame& frame) {
  const P3d p = frame.view.ToPixel(world, image.width, image.height);
  return image.Pixel(static_cast<int>(p.x), static_cast<int>(p.y))[1];
}

TEST(Shadows, TheFloorIsDarkInTheCubesShadowAndLitBesideIt) {
  const Frame lit = CubeOverFloor(false), shadowed = CubeOverFloor(true);
  CpuRenderer cpu;
  const Image without = cpu.Render(lit, kWidth, kHeight), with = cpu.Render(shadowed, kWidth, kHeight);
  // In the shadow: ambient light only, 0.3 of the floor's grey; beside it the floor as lit before.
  const P3d in_shadow(-3.2, 0, 0), beside(-3.2, 3, 0);
  const int ambient = static_cast<int>(std::lround(0.8 * 0.3 * 255));
  EXPECT_NEAR(Grey(with, in_shadow, shadowed), ambient, 2);
  EXPECT_GT(Grey(without, in_shadow, lit), ambient + 60);
  EXPECT_EQ(Grey(with, beside, shadowed), Grey(without, beside, lit));
}

TEST(Shadows, OpenGlAndTheCpuRasteriserCastTheSameShadows) {
  HeadlessGl gl(kWidth, kHeight);
  CpuRenderer cpu;
  for (const bool central : {false, true}) {
    Frame frame = CubeOverFloor(true);
    if (central) {
      frame.central_light = true;
      frame.light_point = P3d(4, 1, 9);
    }
    const Image a = gl.Render(frame), b = cpu.Render(frame, kWidth, kHeight);
    const ImageDifference d = CompareImages(a, b);
    SCOPED_TRACE(central ? "central light" : "parallel light");
    EXPECT_LT(d.mean, 0.5);
    EXPECT_LT(d.fraction_over, 0.002);
    // The shadow is there in both: a pixel well inside it is at the ambient level.
    const P3d inside = central ? P3d(-2, 0, 0) : P3d(-3.2, 0, 0);
    EXPECT_LT(Grey(a, inside, frame), 70);
    EXPECT_LT(Grey(b, inside, frame), 70);
  }
}

// A small flat caster at height 2 over (x, 2): inside the bounds of the floor and the cube, so
// moving it leaves the light's view of the scene as it is.
void AddTile(Frame& frame, Real x) {
  frame.Add(Quad({{x, 1.5, 2}, {x + 1, 1.5, 2}, {x + 1, 2.5, 2}, {x, 2.5, 2}}, Color{0.1f, 0.6f, 0.1f}));
}

// OpenGL keeps its shadow map while the light and every casting triangle stay where they are:
// drawing the frame again or from another eye reuses it, and the picture is the one a renderer
// drawing the map afresh makes; a turned light or a moved caster has the map drawn again.
TEST(Shadows, OpenGlDrawsTheShadowMapAgainOnlyWhenTheLightOrACasterMoves) {
  HeadlessGl gl(kWidth, kHeight);
  const auto fresh = [](const Frame& frame) {
    HeadlessGl other(kWidth, kHeight);
    return other.Render(frame);
  };
  Frame frame = CubeOverFloor(true);
  AddTile(frame, 2);
  const Image first = gl.Render(frame);
  EXPECT_EQ(gl.LastStats().shadow_passes, 1);
  EXPECT_EQ(gl.Render(frame).rgba, first.rgba);
  EXPECT_EQ(gl.LastStats().shadow_passes, 0) << "the same frame again";

  Frame turned = frame;
  turned.view.camera.eye = {14, -18, 12};
  const Image from_elsewhere = gl.Render(turned);
  EXPECT_EQ(gl.LastStats().shadow_passes, 0) << "only the eye moved";
  EXPECT_EQ(from_elsewhere.rgba, fresh(turned).rgba);
  EXPECT_NE(from_elsewhere.rgba, first.rgba);

  Frame relit = turned;
  relit.light = V3d(0, 1, 1);
  const Image relit_image = gl.Render(relit);
  EXPECT_EQ(gl.LastStats().shadow_passes, 1) << "the light turned";
  EXPECT_EQ(relit_image.rgba, fresh(relit).rgba);

  Frame moved = CubeOverFloor(true);
  moved.light = relit.light;
  moved.view = relit.view;
  AddTile(moved, 3);
  const Image moved_image = gl.Render(moved);
  EXPECT_EQ(gl.LastStats().shadow_passes, 1) << "a caster moved";
  EXPECT_EQ(moved_image.rgba, fresh(moved).rgba);
  EXPECT_NE(moved_image.rgba, relit_image.rgba);
}

// The SVG paints the shadow as one polygon in the floor's colour in the shade, and its corners
// are those of the exact shadow, the rectangle [−4, 0] × [−1, 1] seen by the camera.
TEST(Shadows, TheSvgHoldsTheExactShadowPolygon) {
  const Frame frame = CubeOverFloor(true);
  const auto path = vector_tools::Folder() / "shadow.svg";
  WriteVector(frame, kWidth, kHeight, VectorFormat::Svg, path.string());
  const std::string svg = vector_tools::Slurp(path);
  const Color shade = frontend::InTheShade(kFloor);
  char fill[32];
  const auto byte = [](float v) { return static_cast<int>(std::clamp(v, 0.0f, 1.0f) * 255 + 0.5f); };
  std::snprintf(fill, sizeof fill, "fill=\"#%02x%02x%02x\"", byte(shade.r), byte(shade.g), byte(shade.b));
  const std::regex shape("<path d=\"([^\"]*)\" " + std::string(fill));
  std::smatch match;
  ASSERT_TRUE(std::regex_search(svg, match, shape)) << "no path filled with " << fill;
  // Every point of the path lies on the image of the rectangle's border, and the four corners
  // are among them.
  const P3d corners[4] = {{-4, -1, 0}, {0, -1, 0}, {0, 1, 0}, {-4, 1, 0}};
  P3d image[4];
  for (int k = 0; k < 4; ++k) image[k] = frame.view.ToPixel(corners[k], kWidth, kHeight);
  const std::string d = match[1];
  const std::regex number("-?[0-9]+(\\.[0-9]+)?");
  std::vector<Real> values;
  for (auto it = std::sregex_iterator(d.begin(), d.end(), number); it != std::sregex_iterator(); ++it)
    values.push_back(std::stod(it->str()));
  ASSERT_EQ(values.size() % 2, 0u);
  ASSERT_GE(values.size(), 8u);
  int corners_found = 0;
  for (int k = 0; k < 4; ++k) {
    bool found = false;
    for (std::size_t i = 0; i < values.size(); i += 2)
      found = found || std::hypot(values[i] - image[k].x, values[i + 1] - image[k].y) < 0.02;
    corners_found += found;
  }
  EXPECT_EQ(corners_found, 4);
  for (std::size_t i = 0; i < values.size(); i += 2) {
    Real nearest = 1e9;
    for (int k = 0; k < 4; ++k) {
      const P3d& a = image[k];
      const P3d& b = image[(k + 1) % 4];
      const Real ex = b.x - a.x, ey = b.y - a.y;
      const Real t = std::clamp(((values[i] - a.x) * ex + (values[i + 1] - a.y) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
      nearest = std::min(nearest, std::hypot(values[i] - a.x - t * ex, values[i + 1] - a.y - t * ey));
    }
    EXPECT_LT(nearest, 0.02) << "path point (" << values[i] << ", " << values[i + 1] << ")";
  }
}

// A shadow falls only where the receiver is: the floor's outline cuts it.
TEST(Shadows, ShadowPolygonsAreCutToTheirReceiver) {
  Frame frame = CubeOverFloor(true);
  std::get<Mesh>(frame.items[0]) = Quad({{-2, -6, 0}, {8, -6, 0}, {8, 6, 0}, {-2, 6, 0}}, kFloor);
  const auto shadows = frontend::ShadowPolygons(frame);
  ASSERT_FALSE(shadows.empty());
  ASSERT_EQ(shadows[0].receiver, 0u);  // the floor (the cube's faces receive their own shadows too)
  ASSERT_FALSE(shadows[0].polygon.loops.empty());
  for (const auto& loop : shadows[0].polygon.loops)
    for (const P3d& p : loop) {
      EXPECT_GE(p.x, -2 - 1e-9);
      EXPECT_LE(p.x, 0 + 1e-9);
      EXPECT_NEAR(p.z, 0, 1e-12);
    }
}

// Under a lamp, a flat face takes one shade in the vector files: each triangle lit from its own
// centroid would give the floor's two triangles two shades and a seam along their diagonal. With
// smooth normals it is shaded across instead, as in the raster pictures: each triangle a gradient,
// the two of the same grey at the corners they share.
TEST(Shadows, UnderALampAFlatFaceOfTwoTrianglesHasOneShadeInSvg) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = {6, -22, 16};
  frame.view.camera.target = {0, 0, 0};
  frame.background = PureWhite;
  frame.central_light = true;
  frame.light_point = P3d(7, 5, 4);  // near one corner: its two triangles' centroids see it at different angles
  frame.light = frame.light_point - P3d(0, 0, 0);
  frame.Add(Quad({{-8, -6, 0}, {8, -6, 0}, {8, 6, 0}, {-8, 6, 0}}, kFloor));
  for (const bool normals : {true, false}) {  // smooth normals (Poly3d, O3d) and face normals only
    if (!normals) std::get<Mesh>(frame.items[0]).normals.clear();
    const auto path = vector_tools::Folder() / "lamp_floor.svg";
    WriteVector(frame, kWidth, kHeight, VectorFormat::Svg, path.string());
    const std::string svg = vector_tools::Slurp(path);
    if (normals) {
      const std::vector<vector_tools::SvgFill> fills = vector_tools::SvgFills(svg);
      std::vector<vector_tools::SvgLinear> gradients;
      std::vector<std::pair<Real, Real>> corners;
      for (const vector_tools::SvgFill& f : fills) {
        if (f.gradient.empty()) continue;
        gradients.push_back(f.linear);
        for (const auto& loop : f.loops) corners.insert(corners.end(), loop.begin(), loop.end());
      }
      ASSERT_EQ(gradients.size(), 2u) << svg;
      // Corners as written, to 1/20 pixel: the same point in both triangles is the same pair.
      for (auto& c : corners) c = {std::round(c.first * 20) / 20, std::round(c.second * 20) / 20};
      int shared = 0;
      for (const auto& a : corners)
        if (std::count(corners.begin(), corners.end(), a) == 2) {
          ++shared;
          EXPECT_NEAR(gradients[0].At(a.first, a.second)[0], gradients[1].At(a.first, a.second)[0], 1.5) << a.first << " " << a.second;
        }
      EXPECT_EQ(shared, 4) << "two corners, each in both triangles";
      continue;
    }
    std::set<std::string> fills;
    for (const vector_tools::SvgFill& f : vector_tools::SvgFills(svg))
      if (!f.colour.empty()) fills.insert(f.colour);
    ASSERT_FALSE(fills.empty()) << svg;
    EXPECT_EQ(fills.size(), 1u) << "normals " << normals << ": " << svg.substr(0, 2000);
  }
}

// A grid mesh of z = f( x, y ) over [−a, a]², n × n points, with its exact normals.
template <class F, class G>
Mesh Graph(int n, Real a, F f, G gradient, const Color& c) {
  Mesh m;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Real x = -a + 2 * a * i / (n - 1), y = -a + 2 * a * j / (n - 1);
      m.vertices.emplace_back(x, y, f(x, y));
      const P2d g = gradient(x, y);
      m.normals.push_back(V3d(-g.x, -g.y, 1).Normalized());
    }
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const auto k = static_cast<std::uint32_t>(i * n + j), up = k + static_cast<std::uint32_t>(n);
      m.indices.insert(m.indices.end(), {k, up, k + 1, k + 1, up, up + 1});
    }
  m.style.color = c;
  return m;
}

Real PolygonAreaXY(const std::vector<P3d>& p) {
  Real twice = 0;
  for (std::size_t i = 0; i < p.size(); ++i) twice += p[i].x * p[(i + 1) % p.size()].y - p[(i + 1) % p.size()].x * p[i].y;
  return 0.5 * std::fabs(twice);
}

// The cube over a shallow bowl in light from straight above: the bowl's triangles are cut along
// the cube's footprint, [−1, 1]², exactly — its pieces in shade fill it (area 4), those in light
// lie outside it.
TEST(SurfaceShadows, TheCubesShadowOnACurvedReceiverIsItsExactFootprint) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = {6, -22, 16};
  frame.view.camera.target = {0, 0, 0};
  frame.light = V3d(0, 0, 1);
  frame.shadows = true;
  frame.Add(Graph(16, 4, [](Real x, Real y) { return 0.02 * (x * x + y * y); },  // grid lines off the footprint
                  [](Real x, Real y) { return P2d(0.04 * x, 0.04 * y); }, kFloor));
  AddCube(frame);
  const frontend::SurfaceShadowMap shadows = frontend::SurfaceShadows(frame);
  ASSERT_EQ(shadows.count(0), 1u);
  EXPECT_EQ(shadows.size(), 1u);  // the cube's faces are planes: ShadowPolygons' receivers
  Real dark = 0;
  int lit_pieces = 0;
  for (const auto& pieces : shadows.at(0))
    for (const frontend::ShadowPiece& piece : pieces) {
      if (!piece.lit) dark += PolygonAreaXY(piece.polygon);
      lit_pieces += piece.lit;
      for (const P3d& p : piece.polygon) {
        const Real inside = std::max(std::fabs(p.x), std::fabs(p.y)) - 1;  // < 0 in the footprint
        if (piece.lit) EXPECT_GE(inside, -1e-9) << "a lit piece in the shadow at " << p.x << ", " << p.y;
        else EXPECT_LE(inside, 1e-9) << "a piece in shade outside it at " << p.x << ", " << p.y;
      }
    }
  EXPECT_NEAR(dark, 4, 1e-9);
  EXPECT_GT(lit_pieces, 0);
}

// A sphere in parallel light: its mesh is cut where the interpolated n · l vanishes — for a
// sphere's normals, on the plane through the centre perpendicular to the light — and a convex
// surface casts no shadow on itself.
TEST(SurfaceShadows, TheAttachedShadowOfASphereEndsOnItsTerminatorPlane) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = {10, -30, 12};
  frame.view.camera.target = {0, 0, 0};
  const V3d l = V3d(1, 0.5, 0.8).Normalized();
  frame.light = l;
  frame.shadows = true;
  Mesh sphere;
  const int n = 24;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= 2 * n; ++j) {
      const Real u = -PI / 2 + PI * i / n, v = 2 * PI * j / (2 * n);
      const V3d p(std::cos(u) * std::cos(v), std::cos(u) * std::sin(v), std::sin(u));
      sphere.vertices.push_back(P3d(2 * p));
      sphere.normals.push_back(p);
    }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      const auto k = static_cast<std::uint32_t>(i * (2 * n + 1) + j), up = k + static_cast<std::uint32_t>(2 * n + 1);
      sphere.indices.insert(sphere.indices.end(), {k, k + 1, up, k + 1, up + 1, up});
    }
  sphere.style.color = Blue;
  frame.Add(sphere);
  const frontend::SurfaceShadowMap shadows = frontend::SurfaceShadows(frame);
  ASSERT_EQ(shadows.count(0), 1u);
  const P3d eye = frame.view.camera.eye;
  int cut = 0;
  for (const auto& pieces : shadows.at(0)) {
    bool lit = false, dark = false, seen = !pieces.empty();
    for (const frontend::ShadowPiece& piece : pieces)
      for (const P3d& p : piece.polygon) seen = seen && p.ToVector() * (eye - p) > 0.1;  // its outer side
    if (!seen) continue;  // the back half is lit from inside, as the renderers light the side seen
    for (const frontend::ShadowPiece& piece : pieces) {
      (piece.lit ? lit : dark) = true;
      for (const P3d& p : piece.polygon) {
        const Real height = p.ToVector() * l;  // n · l times the radius
        if (piece.lit) EXPECT_GE(height, -1e-9) << "lit beyond the terminator";
        else EXPECT_LE(height, 1e-9) << "in shade before the terminator";
      }
    }
    cut += lit && dark;
  }
  EXPECT_GE(cut, n / 2);  // the terminator crosses the grid's rows on the seen side
}

}  // namespace
}  // namespace og
