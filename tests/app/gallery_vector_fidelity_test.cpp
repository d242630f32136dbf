// How far the vector files of every 3D gallery scene are from its PNG: frame 1 (without its text,
// which librsvg and poppler set with their own hinting) drawn by the CPU renderer, as SVG read back
// by librsvg and as PDF read back by poppler, and the share of pixels that differ by more than 40
// grey levels outside a one-pixel band along the edges of either picture
// (vector_tools::DifferOutsideEdges), against the bound of 0.2 %. Writing and reading back the
// vector files of the whole gallery takes minutes, so this runs only with OG_VECTOR_FIDELITY=1
// (scripts/vector-fidelity prints the table); OG_VECTOR_FIDELITY_SCENES=a,b takes only those,
// OG_VECTOR_FIDELITY_DIR=DIR keeps the pictures.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "../render/vector_tools.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/render/cpu_renderer.h"
#include "og/render/image.h"
#include "og/render/vector_writer.h"

#include "scene_tools.h"

namespace og {
namespace {

constexpr int kWidth = 480, kHeight = 360, kThreshold = 40;
constexpr double kMaxShare = 0.002;

// Scenes over the bound, and why: each line names a scene, a format and what is wrong.
struct KnownExcess {
  const char* scene;
  VectorFormat format;
  const char* what;
};
// Empty since the lines in front of translucent surfaces are drawn after them in the PNG too.
const std::vector<KnownExcess> kKnownExcess = {};

bool Known(const std::string& scene, VectorFormat format) {
  for (const KnownExcess& k : kKnownExcess)
    if (scene == k.scene && format == k.format) return true;
  return false;
}

// Whether `name` is one of the comma-separated `names` (built by appending: GCC 12 warns
// falsely about "," + string).
bool Listed(const char* names, const std::string& name) {
  std::string all = ",";
  all += names;
  all += ',';
  std::string one = ",";
  one += name;
  one += ',';
  return all.find(one) != std::string::npos;
}

// One line a scene: its name, then for SVG and PDF the pixels that differ and their share.
TEST(GalleryVectorFidelity, SvgAndPdfDifferFromThePngInAtMostATenthOfAPercent) {
  if (!std::getenv("OG_VECTOR_FIDELITY")) GTEST_SKIP() << "set OG_VECTOR_FIDELITY=1 (minutes for the gallery)";
  const char* only = std::getenv("OG_VECTOR_FIDELITY_SCENES");  // e.g. "tribar,helix"
  const char* dir = std::getenv("OG_VECTOR_FIDELITY_DIR");
  static CpuRenderer cpu;
  for (const std::string& name : scene_tools::SceneNames()) {
    const SceneInfo* info = SceneRegistry::Instance().Find(name);
    ASSERT_NE(info, nullptr);
    if (!info->is3d || (only && !Listed(only, name))) continue;
    SceneRunner runner(*info);
    runner.SetImageSize(kWidth, kHeight);
    runner.Start();
    Frame frame = runner.Draw();
    std::erase_if(frame.items, [](const Primitive& item) { return std::holds_alternative<Text>(item); });
    const Image png = cpu.Render(frame, kWidth, kHeight);
    if (dir) WritePng(png, std::string(dir) + "/" + name + "_png.png");
    std::string row = name;
    for (const VectorFormat format : {VectorFormat::Svg, VectorFormat::Pdf}) {
      const std::filesystem::path file = vector_tools::Folder() / (name + "." + vector_tools::Extension(format));
      WriteVector(frame, kWidth, kHeight, format, file.string());
      const Image drawn = vector_tools::Rasterise(file, format);
      ASSERT_EQ(drawn.width, kWidth) << name;
      ASSERT_EQ(drawn.height, kHeight) << name;
      if (dir) WritePng(drawn, std::string(dir) + "/" + name + "_" + vector_tools::Extension(format) + ".png");
      const vector_tools::PictureDifference d = vector_tools::DifferOutsideEdges(png, drawn, kThreshold);
      const bool over = d.Share() > kMaxShare, known = Known(name, format);
      char cell[80];
      std::snprintf(cell, sizeof cell, " | %s %6ld px %6.3f %% %s", vector_tools::Extension(format), d.differ, 100 * d.Share(),
                    over ? (known ? "over (known)" : "OVER") : "ok");
      row += cell;
      if (known) EXPECT_TRUE(over) << name << " as " << vector_tools::Extension(format) << " is within the bound now: take it off the list";
      else EXPECT_FALSE(over) << name << " as " << vector_tools::Extension(format) << ": " << d.differ << " pixels";
    }
    std::printf("FIDELITY %s\n", row.c_str());
    std::fflush(stdout);
  }
}

}  // namespace
}  // namespace og
