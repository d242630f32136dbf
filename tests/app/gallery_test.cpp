// Every gallery scene runs: its first frame and a later animated one draw without error, no
// coordinate is NaN, and the picture is not blank (templates excepted).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "og/app/frame_json.h"
#include "og/app/scene_registry.h"
#include "og/core/installation.h"
#include "og/core/rand_num.h"
#include "og/app/scene_runner.h"
#include "og/render/cpu_renderer.h"
#include "og/render/headless_gl.h"

#include "scene_tools.h"

namespace og {
namespace {

bool Finite(const P3d& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

struct NoNaN {
  bool operator()(const Polyline& l) const {
    for (const auto& p : l.points)
      if (!Finite(p)) return false;
    return true;
  }
  bool operator()(const FilledPolygon& f) const {
    for (const auto& loop : f.loops)
      for (const auto& p : loop)
        if (!Finite(p)) return false;
    return true;
  }
  bool operator()(const CircleArc& a) const {
    return std::isfinite(a.center.x) && std::isfinite(a.center.y) && std::isfinite(a.radius) && std::isfinite(a.sweep);
  }
  bool operator()(const Text& t) const { return Finite(t.position); }
  bool operator()(const Mesh& m) const {
    for (const auto& p : m.vertices)
      if (!Finite(p)) return false;
    return true;
  }
  bool operator()(const PixelImage& m) const {
    return std::isfinite(m.x1) && std::isfinite(m.x2) && std::isfinite(m.y1) && std::isfinite(m.y2);
  }
};

class GalleryScene : public ::testing::TestWithParam<std::string> {};

TEST_P(GalleryScene, DrawsFirstAndLaterFramesWithoutNaN) {
  const SceneInfo* info = SceneRegistry::Instance().Find(GetParam());
  ASSERT_NE(info, nullptr);
  SceneRunner runner(*info);
  runner.Start();
  const int later = std::max(2, std::min(info->frames, 40));
  for (int k : {1, 2, later}) {
    const Frame& frame = runner.DrawFrame(k);
    for (const auto& item : frame.items) ASSERT_TRUE(std::visit(NoNaN{}, item)) << "frame " << k;
  }
  const Frame& first = runner.DrawFrame(1);
  if (info->name.rfind("minimal", 0) == 0) return;  // the templates draw nothing on purpose
  EXPECT_GT(first.Size(), 0u);
  static HeadlessGl gl(320, 200);
  const Image image = gl.Render(first);
  int drawn = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto c = image.Pixel(x, y);
      drawn += c[0] + c[1] + c[2] < 3 * 200;
    }
  EXPECT_GT(drawn, 50) << "the picture is blank";
}

// The frame as JSON (which gives meshes as counts) and the bounding box of every mesh.
std::string Fingerprint(const Frame& frame) {
  std::string out = FrameToJson(frame, -1);
  for (const auto& item : frame.items)
    if (const auto* m = std::get_if<Mesh>(&item)) {
      P3d low(1e300, 1e300, 1e300), high(-1e300, -1e300, -1e300);
      for (const P3d& p : m->vertices) {
        low = P3d(std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z));
        high = P3d(std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z));
      }
      char box[160];
      std::snprintf(box, sizeof box, "\n%.9g %.9g %.9g %.9g %.9g %.9g", low.x, low.y, low.z, high.x, high.y, high.z);
      out += box;
    }
  return out;
}

// A scene runs again as it ran first (the window's restart, the gallery coming back to it): its
// Init defines its objects anew, so what Init moved is not moved twice. manipulate_camera1 and 2
// show another model after each restart, as the handbook's do.
TEST_P(GalleryScene, RunsTheSameTheSecondTime) {
  const SceneInfo* info = SceneRegistry::Instance().Find(GetParam());
  ASSERT_NE(info, nullptr);
  if (info->name == "manipulate_camera1" || info->name == "manipulate_camera2") GTEST_SKIP() << "changes on purpose";
  std::string frames[2];
  for (std::string& json : frames) {
    ResetRandomStreams();
    SceneRunner runner(*info);
    runner.Start();
    json = Fingerprint(runner.DrawFrame(2));
  }
  EXPECT_TRUE(frames[0] == frames[1]) << "the second run draws another frame 2";
}

// A scene is registered by its path under examples/, the same in every checkout (so a build of
// another clone finds its compiled wrapper in ccache), and the installation finds the file: the
// window's source view and the gallery page show it.
TEST_P(GalleryScene, ItsSourceFileIsFound) {
  const SceneInfo* info = SceneRegistry::Instance().Find(GetParam());
  ASSERT_NE(info, nullptr);
  EXPECT_TRUE(std::filesystem::path(info->source).is_relative()) << info->source;
  EXPECT_TRUE(std::filesystem::is_regular_file(Installation::Current().SceneFile(info->source))) << info->source;
}

// The CPU rasteriser makes the same picture as OpenGL: both take the same batches, and it follows
// the pipelines' rules. Where they differ is at edges, by rounding (vertex snapping, the order of
// float operations): a small fraction of a grey level on average, strong differences on a few
// pixels of edges that graze a sample.
TEST_P(GalleryScene, CpuPictureAgreesWithOpenGl) {
  const SceneInfo* info = SceneRegistry::Instance().Find(GetParam());
  ASSERT_NE(info, nullptr);
  SceneRunner runner(*info);
  runner.Start();
  const Frame& frame = runner.DrawFrame(1);
  static HeadlessGl gl(480, 270);
  static CpuRenderer cpu;
  const ImageDifference d = CompareImages(gl.Render(frame), cpu.Render(frame, 480, 270), 32);
  // Measured over the gallery: mean at most 0.09 grey levels, at most 0.003% of pixels off by more than 32.
  EXPECT_LT(d.mean, 0.5);
  EXPECT_LT(d.fraction_over, 0.001);
}

INSTANTIATE_TEST_SUITE_P(All, GalleryScene, ::testing::ValuesIn(scene_tools::SceneNames()),
                         [](const auto& info) { return scene_tools::TestName(info.param); });

}  // namespace
}  // namespace og
