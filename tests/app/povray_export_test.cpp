// POV-Ray export of every 3D gallery scene: the scene file rendered by povray shows the frame
// where the CPU renderer's picture shows it — the same silhouette at 320 × 240.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>

#include "../render/vector_tools.h"
#include "og/app/output_format.h"
#include "og/app/scene_registry.h"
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

}  // namespace
}  // namespace og
