// POV-Ray export of every 3D gallery scene: the scene file rendered by povray shows the frame
// where the CPU renderer's picture shows it — the same silhouette at 320 × 240.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>

#include "../render/vector_tools.h"
#include "og/app/output_format.h"
#include "og/app/scene_registry.h"
#include "og/freeform/b_spline_surface.h"
#include "og/freeform/bezier_surface.h"
#include "og/render/cpu_renderer.h"
#include "og/render/image.h"
#include "scene_tools.h"

namespace og {
namespace {

constexpr int kWidth = 320, kHeight = 240;

bool HasPovray() { return vector_tools::HasTool("povray"); }

// The pixels that show something (a tenth dark or more; the frame is drawn black on white).
std::vector<bool> Silhouette(const Image& image) {
  std::vector<bool> covered(static_cast<std::size_t>(image.width) * image.height);
  for (std::size_t i = 0; i < covered.size(); ++i)
    covered[i] = image.rgba[4 * i] + image.rgba[4 * i + 1] + image.rgba[4 * i + 2] < 3 * 230;
  return covered;
}

std::vector<bool> Widened(const std::vector<bool>& mask, int w, int h) {
  std::vector<bool> wide(mask.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (mask[static_cast<std::size_t>(std::clamp(y + dy, 0, h - 1)) * w + std::clamp(x + dx, 0, w - 1)])
            wide[static_cast<std::size_t>(y) * w + x] = true;
  return wide;
}

// Intersection over union of two silhouettes, with a tolerance of one pixel: a pixel of either
// counts as shared when the other covers it or a neighbour of it (the band in which two
// renderers' antialiasing and line profiles differ by design: the pictures' 3D lines are solid
// wherever a pixel is half covered, POV-Ray's are supersampled cylinders). Without tolerance
// this is the plain intersection over union; a wrong camera, shape or width shows far beyond it.
struct Agreement {
  double tolerant = 0, plain = 0;
};
Agreement Compare(const std::vector<bool>& a, const std::vector<bool>& b, int w, int h) {
  const std::vector<bool> wide_a = Widened(a, w, h), wide_b = Widened(b, w, h);
  std::size_t a_matched = 0, b_matched = 0, a_count = 0, b_count = 0, both = 0, either = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    a_count += a[i], b_count += b[i];
    a_matched += a[i] && wide_b[i], b_matched += b[i] && wide_a[i];
    both += a[i] && b[i], either += a[i] || b[i];
  }
  // Shared pixels over all pixels of the union, counting each picture's pixels by their match.
  const double shared = 0.5 * static_cast<double>(a_matched + b_matched);
  const double unmatched = static_cast<double>(a_count - a_matched + b_count - b_matched);
  return {shared + unmatched == 0 ? 1.0 : shared / (shared + unmatched), either == 0 ? 1.0 : static_cast<double>(both) / either};
}

// The frame's silhouette: every item opaque black on white, so that only where things are
// counts, not how either renderer lights them. Labels and pixel images have no POV-Ray
// counterpart: they are left out.
Frame SilhouetteOf(Frame frame) {
  std::erase_if(frame.items, [](const Primitive& item) {
    return std::holds_alternative<Text>(item) || std::holds_alternative<PixelImage>(item);
  });
  for (Primitive& item : frame.items)
    std::visit(
        [](auto& p) {
          if (p.style.color.none) return;
          p.style.color = Black;
          if constexpr (std::is_same_v<std::decay_t<decltype(p)>, Mesh>) p.reflecting = false;
        },
        item);
  frame.background = PureWhite;
  return frame;
}

class PovSilhouette : public ::testing::TestWithParam<std::string> {};

TEST_P(PovSilhouette, PovrayShowsWhatTheCpuRendererShows) {
  if (!HasPovray()) GTEST_SKIP() << "povray is not installed (Debian package povray; scripts/install-deps)";
  SceneRunner runner = scene_tools::Runner(GetParam());
  runner.Start();
  const Frame frame = SilhouetteOf(runner.DrawFrame(1));
  CpuRenderer cpu;
  const Image ours = cpu.Render(frame, kWidth, kHeight);
  const std::filesystem::path png = vector_tools::Folder() / (GetParam() + "_povray.png");
  WriteFrame(frame, OutputFormat{"pov-png"}, kWidth, kHeight, png.string());
  const Image povray = ReadPng(png.string());
  if (const char* dir = std::getenv("OG_RENDER_PNG_DIR")) {
    WritePng(ours, std::string(dir) + "/" + GetParam() + "_cpu.png");
    WritePng(povray, std::string(dir) + "/" + GetParam() + "_povray.png");
  }
  const Agreement iou = Compare(Silhouette(ours), Silhouette(povray), kWidth, kHeight);
  RecordProperty("iou", std::to_string(iou.tolerant));
  RecordProperty("plain_iou", std::to_string(iou.plain));
  std::printf("%s: intersection over union %.4f (without tolerance %.4f)\n", GetParam().c_str(), iou.tolerant, iou.plain);
  EXPECT_GE(iou.tolerant, 0.99) << GetParam();
  // Without tolerance, a line of the wrong width would fall far lower (measured: 0.89 and more).
  EXPECT_GE(iou.plain, 0.85) << GetParam();
}

std::vector<std::string> Scenes3d() {
  std::vector<std::string> names;
  for (const auto& s : SceneRegistry::Instance().Sorted())
    if (s.is3d && s.name.rfind("minimal", 0) != 0) names.push_back(s.name);  // the templates draw nothing
  return names;
}

INSTANTIATE_TEST_SUITE_P(Gallery3d, PovSilhouette, ::testing::ValuesIn(Scenes3d()),
                         [](const auto& info) { return scene_tools::TestName(info.param); });

// ---- the spline surfaces as POV-Ray's bicubic_patch ----

// The frame with every mesh's shape dropped: what POV-Ray drew before the patches (mesh2).
Frame AsTriangles(Frame frame) {
  for (Primitive& item : frame.items)
    if (auto* m = std::get_if<Mesh>(&item)) m->shape.reset();
  return frame;
}

std::size_t PatchCount(const Frame& frame) {
  std::size_t n = 0;
  for (const Primitive& item : frame.items)
    if (const auto* m = std::get_if<Mesh>(&item))
      if (m->shape)
        if (const auto* b = std::get_if<BezierPatchShape>(&m->shape->form)) n += b->patches.size();
  return n;
}

// Colour differences of two pictures: the mean over all pixels (of 255 a channel) and the share
// of pixels where a channel differs by more than 24.
struct Difference {
  double mean = 0, far = 0;
};
Difference Compare(const Image& a, const Image& b) {
  Difference d;
  const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
  for (std::size_t i = 0; i < pixels; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int delta = std::abs(int(a.rgba[4 * i + c]) - int(b.rgba[4 * i + c]));
      d.mean += delta / 3.0;
      worst = std::max(worst, delta);
    }
    d.far += worst > 24;
  }
  d.mean /= static_cast<double>(pixels);
  d.far /= static_cast<double>(pixels);
  return d;
}

class PovPatches : public ::testing::TestWithParam<std::string> {};

// POV-Ray draws the surface from its exact patches where it drew the mesh's triangles: the same
// picture, shaded (within what a finer surface changes at the silhouette and in the highlight),
// and the CPU renderer's triangles agree with both as well.
TEST_P(PovPatches, ThePatchesPictureIsTheTrianglesPicture) {
  if (!HasPovray()) GTEST_SKIP() << "povray is not installed (Debian package povray; scripts/install-deps)";
  SceneRunner runner = scene_tools::Runner(GetParam());
  runner.Start();
  Frame frame = runner.DrawFrame(1);
  std::erase_if(frame.items, [](const Primitive& item) { return std::holds_alternative<Text>(item); });
  ASSERT_GE(PatchCount(frame), 1u) << GetParam() << " records no bicubic patches";
  const std::filesystem::path folder = vector_tools::Folder();
  const std::string patches_png = (folder / (GetParam() + "_patches.png")).string();
  const std::string triangles_png = (folder / (GetParam() + "_triangles.png")).string();
  WriteFrame(frame, OutputFormat{"pov-png"}, kWidth, kHeight, patches_png);
  WriteFrame(AsTriangles(frame), OutputFormat{"pov-png"}, kWidth, kHeight, triangles_png);
  const Image patches = ReadPng(patches_png), triangles = ReadPng(triangles_png);
  CpuRenderer cpu;
  const Image ours = cpu.Render(frame, kWidth, kHeight);
  if (const char* dir = std::getenv("OG_RENDER_PNG_DIR")) {
    WritePng(patches, std::string(dir) + "/" + GetParam() + "_povray_patches.png");
    WritePng(triangles, std::string(dir) + "/" + GetParam() + "_povray_triangles.png");
    WritePng(ours, std::string(dir) + "/" + GetParam() + "_cpu.png");
  }
  const Difference same_renderer = Compare(patches, triangles), cpu_renderer = Compare(patches, ours);
  std::printf("%s: %zu patches; povray patches vs triangles mean %.2f, %.2f%% of pixels beyond 24; vs the CPU "
              "renderer mean %.2f, %.2f%%\n",
              GetParam().c_str(), PatchCount(frame), same_renderer.mean, 100 * same_renderer.far, cpu_renderer.mean,
              100 * cpu_renderer.far);
  EXPECT_LT(same_renderer.mean, 1.0) << GetParam();
  EXPECT_LT(same_renderer.far, 0.01) << GetParam();
  EXPECT_LT(cpu_renderer.mean, 4.0) << GetParam();
  EXPECT_LT(cpu_renderer.far, 0.05) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(SplineSurfaces, PovPatches, ::testing::Values("bezier_surface", "nubs_surf"),
                         [](const auto& info) { return scene_tools::TestName(info.param); });

// The numbers in the bicubic_patch are the surface's control points (to the 7 digits written),
// in POV-Ray's axes; for a B-spline surface those of its Bézier patches, which evaluate to it.
TEST(PovPatches, TheWrittenControlPointsAreTheNet) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<Real> x(-5, 5);
  freeform::Net net(4);
  for (auto& row : net)
    for (int j = 0; j < 4; ++j) row.emplace_back(x(rng), x(rng), x(rng));
  BezierSurface patch;
  patch.Def(Yellow, 12, 12, net);
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = P3d(20, 10, 10);
  {
    ScopedFrame scope(frame);
    patch.Shade(SMOOTH);
  }
  const std::string pov = (vector_tools::Folder() / "bezier_net.pov").string();
  WriteFrame(frame, OutputFormat{"pov"}, kWidth, kHeight, pov);
  std::ifstream in(pov);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::size_t at = text.find("bicubic_patch{type 1 flatness 0.001 u_steps 4 v_steps 4");
  ASSERT_NE(at, std::string::npos) << text;
  const std::string body = text.substr(at, text.find(" texture{", at) - at);
  const std::regex point("<([-0-9.e+]+),([-0-9.e+]+),([-0-9.e+]+)>");
  std::vector<P3d> written;
  for (auto m = std::sregex_iterator(body.begin(), body.end(), point); m != std::sregex_iterator(); ++m)
    written.emplace_back(std::stod((*m)[1]), std::stod((*m)[3]), std::stod((*m)[2]));  // POV-Ray's <x, z, y>
  ASSERT_EQ(written.size(), 16u) << body;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_LE(written[static_cast<std::size_t>(4 * i + j)].Distance(net[i][j]), 1e-6 * 5) << i << ", " << j << "\n"
                                                                                             << body;
}

}  // namespace
}  // namespace og
