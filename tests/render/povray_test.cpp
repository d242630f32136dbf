// The POV-Ray exporter: what the scene file holds (camera, light, native objects, compact mesh2
// declared once, lines, finishes), what povray makes of it, and its errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "../../src/render/povray/mesh2_encoder.h"
#include "../../src/render/povray/pov_scene.h"
#include "og/core/error.h"
#include "og/render/backend.h"
#include "og/render/image.h"
#include "vector_tools.h"

namespace og {
namespace {

using namespace vector_tools;
namespace fs = std::filesystem;

constexpr int kWidth = 320, kHeight = 240;

Frame Frame3d() {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = P3d(20, 0, 0);
  frame.view.camera.target = P3d(0, 0, 0);
  frame.view.camera.fov_degrees = 30;
  return frame;
}

// A torus of n1 × n2 grid points, smooth, as ParamSurface::Shade makes it (seams included).
Mesh TorusMesh(int n1, int n2, Real R = 2, Real r = 0.7, const P3d& centre = P3d(0, 0, 0)) {
  Mesh m;
  for (int i = 0; i < n1; ++i)
    for (int j = 0; j < n2; ++j) {
      const Real u = 2 * PI * i / (n1 - 1), v = 2 * PI * j / (n2 - 1), d = R + r * std::cos(v);
      m.vertices.emplace_back(centre.x + d * std::cos(u), centre.y + d * std::sin(u), centre.z + r * std::sin(v));
      m.normals.emplace_back(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
    }
  for (int i = 0; i + 1 < n1; ++i)
    for (int j = 0; j + 1 < n2; ++j) {
      const auto a = static_cast<std::uint32_t>(i * n2 + j), b = a + static_cast<std::uint32_t>(n2);
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  m.style.color = Orange;
  return m;
}

std::string Scene(const Frame& frame, povray::PovStats* stats = nullptr) {
  std::ostringstream out;
  const povray::PovStats s = povray::WritePovScene(frame, kWidth, kHeight, out);
  if (stats) *stats = s;
  return out.str();
}

std::size_t Count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(Mesh2, ASmoothGridTakesFewerThan25BytesATriangle) {
  for (const auto& [n1, n2] : {std::pair{60, 30}, {200, 100}, {363, 363}}) {
    const auto m = povray::EncodeMesh2(TorusMesh(n1, n2));
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(m->triangles, static_cast<std::size_t>(2 * (n1 - 1) * (n2 - 1)));
    EXPECT_LE(static_cast<double>(m->body.size()) / m->triangles, 25.0) << n1 << " x " << n2;
  }
}

TEST(Mesh2, FlatMeshesHaveNoNormalsAndDroppedTrianglesAreCounted) {
  Mesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {NAN, 0, 0}};
  m.indices = {0, 1, 2, 0, 1, 3, 0, 1, 7, 0, 0, 1};  // one good, one non-finite, one out of range, one degenerate
  const auto encoded = povray::EncodeMesh2(m);
  ASSERT_TRUE(encoded.has_value());
  EXPECT_EQ(encoded->triangles, 1u);
  EXPECT_EQ(encoded->body.find("normal_vectors"), std::string::npos);
  EXPECT_NE(encoded->body.find("vertex_vectors{3"), std::string::npos);
  Mesh nothing;
  nothing.vertices = {{0, 0, 0}};
  EXPECT_FALSE(povray::EncodeMesh2(nothing).has_value());
}

TEST(PovScene, ATwoDimensionalFrameIsAnError) {
  Frame frame;
  try {
    Scene(frame);
    FAIL() << "a 2D frame was exported";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs a 3D frame"), std::string::npos) << e.what();
  }
}

TEST(PovScene, CameraIsTheFramesInPovRaysAxes) {
  Frame frame = Frame3d();
  frame.view.camera.eye = P3d(1, 2, 3);
  const std::string pov = Scene(frame);
  // World (x, y, z) is POV-Ray's <x, z, y>; the image's up (world z, nearly) is POV-Ray's y.
  EXPECT_NE(pov.find("camera{perspective location<1,3,2>"), std::string::npos) << pov.substr(0, 400);
  frame.view.camera.ortho = true;
  frame.view.camera.ortho_height = 10;
  EXPECT_NE(Scene(frame).find("camera{orthographic location<1,3,2>"), std::string::npos);
}

TEST(PovScene, NativeShapesMeshesDeclaredOnceAndFinishes) {
  Frame frame = Frame3d();
  Mesh sphere = TorusMesh(8, 8);  // any triangles: the shape is what POV-Ray draws
  sphere.shape = std::make_shared<const Shape>(Shape{SphereShape{P3d(1, 2, 3), 0.5}, Mat4::Identity()});
  sphere.reflecting = true;
  frame.Add(sphere);
  Mesh torus = TorusMesh(30, 15);
  torus.shape = std::make_shared<const Shape>(Shape{TorusShape{2, 0.7}, Mat4::Translation(V3d(0, 0, 1))});
  frame.Add(torus);
  frame.Add(TorusMesh(20, 10));
  Mesh moved = TorusMesh(20, 10, 2, 0.7, P3d(5, 0, 0));  // the same mesh elsewhere
  moved.style.color = Color(0, 0, 1, 0.25f);
  frame.Add(moved);
  povray::PovStats stats;
  const std::string pov = Scene(frame, &stats);
  EXPECT_NE(pov.find("sphere{<1,3,2>,0.5 texture{pigment{rgb<"), std::string::npos);
  EXPECT_NE(pov.find("finish{OgShiny}"), std::string::npos);
  EXPECT_NE(pov.find("torus{2,0.7 matrix<1,0,0,0,1,0,0,0,1,0,1,0>"), std::string::npos);  // moved up: POV-Ray's y
  EXPECT_EQ(Count(pov, "#declare OgMesh"), 1u);
  EXPECT_EQ(Count(pov, "object{OgMesh1 "), 2u);
  EXPECT_NE(pov.find("rgbt<0,0,1,0.75>"), std::string::npos);  // opacity 0.25 → transmission 0.75
  EXPECT_EQ(Count(pov, "no_shadow"), 1u);  // the translucent copy only
  EXPECT_EQ(stats.native_objects, 2u);
  EXPECT_EQ(stats.meshes, 4u);
}

// A spline surface's patches: one is a bicubic_patch, several a union taking the mesh's matrix
// and texture once; the control points in POV-Ray's axes (y and z swapped).
TEST(PovScene, BezierPatchesAreBicubicPatchesInOneUnion) {
  Frame frame = Frame3d();
  BezierPatchShape two;
  two.patches.resize(2);
  for (std::size_t k = 0; k < 16; ++k) {
    two.patches[0][k] = P3d(static_cast<Real>(k / 4), static_cast<Real>(k % 4), 0.5 * static_cast<Real>(k));
    two.patches[1][k] = two.patches[0][k] + V3d(3, 0, 0);
  }
  Mesh surface = TorusMesh(8, 8);
  surface.shape = std::make_shared<const Shape>(Shape{two, Mat4::Translation(V3d(0, 0, 1))});
  frame.Add(surface);
  Mesh single = TorusMesh(8, 8);
  single.style.color = Blue;
  BezierPatchShape one;
  one.patches = {two.patches[1]};
  single.shape = std::make_shared<const Shape>(Shape{one, Mat4::Identity()});
  frame.Add(single);
  povray::PovStats stats;
  const std::string pov = Scene(frame, &stats);
  EXPECT_EQ(stats.native_objects, 2u);
  EXPECT_EQ(Count(pov, "bicubic_patch{type 1 flatness 0.001 u_steps 4 v_steps 4,"), 3u);
  EXPECT_NE(pov.find("union{bicubic_patch{type 1 flatness 0.001 u_steps 4 v_steps 4,<0,0,0>,<0,0.5,1>,<0,1,2>,<0,1.5,3>,"
                     "<1,2,0>"),
            std::string::npos)
      << pov;
  EXPECT_NE(pov.find(",<6,7.5,3>}\n matrix<1,0,0,0,1,0,0,0,1,0,1,0> texture{pigment{rgb<"), std::string::npos) << pov;
  EXPECT_NE(pov.find("\nbicubic_patch{type 1 flatness 0.001 u_steps 4 v_steps 4,<3,0,0>,"), std::string::npos) << pov;
  EXPECT_EQ(Count(pov, "union{bicubic_patch"), 1u);
  EXPECT_EQ(Count(pov, "OgMesh"), 0u);  // no triangles for either
}

TEST(PovScene, LinesAreConesOfTheDrawnWidthWithSpheresAtTheJoints) {
  Frame frame = Frame3d();
  frame.view.camera.ortho = true;
  frame.view.camera.ortho_height = 24;  // 10 pixels a unit at 240 pixels
  Style style;
  // 72 reference pixels = 24 pixels at 240 pixels, drawn with a rim of a quarter pixel: 24.25
  // pixels of ink, a radius of 1.2125 units.
  style.weight = 72;
  // The second point differs from the first only beyond the digits written: no cone between them.
  frame.AddPolyline({{0, 0, 0}, {0, 1e-13, 0}, {0, 1, 0}, {0, 1, 1}}, false, style);
  frame.AddText({0, 0, 0}, "left out", 12, TextAlign::Left, style);
  const std::string pov = Scene(frame);
  EXPECT_EQ(Count(pov, "sphere{"), 4u);
  EXPECT_EQ(Count(pov, "cone{"), 2u);
  EXPECT_NE(pov.find("cone{<0,0,0>,1.2125,<0,0,1>,1.2125}"), std::string::npos) << pov;
  EXPECT_NE(pov.find("// 1 labels and pixel images"), std::string::npos);
}

// povray's own rendering of a frame: the sphere at the target is in the middle of the picture,
// lit from the light's side; an unwritable folder and a failing povray are one-line errors.
class PovrayProgram : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!HasTool("povray")) GTEST_SKIP() << "povray is not installed (Debian package povray)";
  }
  static void Write(const Frame& frame, const std::string& format, const std::string& path) {
    auto backend = FindBackend(format)->make();
    backend->Open(kWidth, kHeight);
    backend->Render(frame);
    backend->Finish(path);
  }
};

TEST_F(PovrayProgram, RendersTheSphereAtTheTargetLitFromTheLight) {
  Frame frame = Frame3d();
  frame.light = V3d(0, 1, 0);  // toward +y: the right half of the picture from this eye
  Mesh mesh = TorusMesh(4, 4);
  mesh.style.color = Gray;
  mesh.shape = std::make_shared<const Shape>(Shape{SphereShape{P3d(0, 0, 0), 2}, Mat4::Identity()});
  frame.Add(mesh);
  const fs::path png = Folder() / "sphere_povray.png";
  Write(frame, "pov-png", png.string());
  const Image image = ReadPng(png.string());
  ASSERT_EQ(image.width, kWidth);
  // A sphere of radius 2 at distance 20 under 30°: 2 / (20 tan 15°) of the half height, 44.8 pixels.
  const auto luminance = [&](int x, int y) { const auto p = image.Pixel(x, y); return p[0] + p[1] + p[2]; };
  EXPECT_LT(luminance(160, 120), 3 * 250);       // the sphere
  EXPECT_LT(luminance(160, 120 - 42), 3 * 250);  // just inside its outline
  EXPECT_GT(luminance(160, 120 - 48), 3 * 250);  // just outside: the white background
  EXPECT_LT(luminance(160 + 42, 120), 3 * 250);
  EXPECT_GT(luminance(200, 120), luminance(120, 120));  // world +y is to the right from +x
}

// An orthographic camera: the picture is ortho_height high whatever the distance, and its right
// is the frame's right (world +y from an eye on +x looking at the origin, with z up).
TEST_F(PovrayProgram, OrthographicSphereHasItsSizeAndSide) {
  Frame frame = Frame3d();
  frame.view.camera.ortho = true;
  frame.view.camera.ortho_height = 24;  // 10 pixels a unit at 240 pixels
  Mesh mesh = TorusMesh(4, 4);
  mesh.style.color = Gray;
  mesh.shape = std::make_shared<const Shape>(Shape{SphereShape{P3d(0, 4, 0), 2}, Mat4::Identity()});
  frame.Add(mesh);
  const fs::path png = Folder() / "ortho_povray.png";
  Write(frame, "pov-png", png.string());
  const Image image = ReadPng(png.string());
  const auto dark = [&](int x, int y) { const auto p = image.Pixel(x, y); return p[0] + p[1] + p[2] < 3 * 250; };
  // World y = 4 is 40 pixels right of the centre; the radius is 20 pixels.
  EXPECT_TRUE(dark(200, 120));
  EXPECT_TRUE(dark(200 + 18, 120));
  EXPECT_FALSE(dark(200 + 22, 120));
  EXPECT_TRUE(dark(200, 120 - 18));
  EXPECT_FALSE(dark(200, 120 - 22));
  EXPECT_FALSE(dark(120, 120));  // nothing on the left
}

TEST_F(PovrayProgram, FailuresAreOneLineAndLeaveNoFile) {
  Frame frame = Frame3d();
  frame.Add(TorusMesh(10, 10));
  try {
    Write(frame, "pov-png", "/nonexistent-folder/x.png");
    FAIL() << "wrote into a missing folder";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  // A povray that fails, first on PATH.
  const fs::path bin = Folder() / "fake_bin";
  fs::create_directories(bin);
  {
    std::ofstream fake(bin / "povray");
    fake << "#!/bin/sh\necho 'Parse Error: something is wrong'\necho 'more'\nexit 1\n";
  }
  fs::permissions(bin / "povray", fs::perms::owner_all);
  const std::string path = std::getenv("PATH");
  setenv("PATH", (bin.string() + ":" + path).c_str(), 1);
  const fs::path png = Folder() / "failed.png";
  try {
    Write(frame, "pov-png", png.string());
    ADD_FAILURE() << "a failing povray went unnoticed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("povray failed: Parse Error: something is wrong"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
  setenv("PATH", bin.c_str(), 1);  // no povray at all
  fs::remove(bin / "povray");
  try {
    Write(frame, "pov-png", png.string());
    ADD_FAILURE() << "a missing povray went unnoticed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("povray program is not installed"), std::string::npos) << e.what();
  }
  setenv("PATH", path.c_str(), 1);
  for (const auto& entry : fs::directory_iterator(Folder()))
    EXPECT_EQ(entry.path().filename().string().find("failed"), std::string::npos) << entry.path();
}

}  // namespace
}  // namespace og
