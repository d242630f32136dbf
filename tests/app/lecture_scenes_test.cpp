// The lecture's figures ("More Drawing Tools"), read off their frames.
#include <gtest/gtest.h>

#include <cmath>

#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/core/rand_num.h"
#include "scene_tools.h"

namespace og {
namespace {

using namespace scene_tools;

// "Fractal trees": each bush lies whole in its viewport — clipping at the window would put the
// ends of cut branches on the viewports' vertical edges (x = 0, 213, 426, 640) — and fills it.
TEST(FractalTrees, TheBushesAreWholeInTheirViewports) {
  for (std::uint64_t seed : {20260101u, 1u, 2u}) {
    SetRandomSeed(seed);
    SceneRunner runner = Runner("fractal_trees");
    runner.Start();
    const Frame& frame = runner.DrawFrame(1);
    Real lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9}, top[3] = {0, 0, 0};
    int segments = 0;
    for (const auto& item : frame.items)
      if (const auto* l = std::get_if<Polyline>(&item))
        for (const P3d& p : l->points) {
          for (Real edge : {0.0, 213.0, 426.0, 640.0}) ASSERT_GT(std::fabs(p.x - edge), 1e-6) << "seed " << seed;
          const int k = std::min(2, static_cast<int>(p.x / 213));
          lo[k] = std::min(lo[k], p.x);
          hi[k] = std::max(hi[k], p.x);
          top[k] = std::max(top[k], p.y);
          ++segments;
        }
    EXPECT_GT(segments, 3 * 2000);
    for (int k = 0; k < 3; ++k) {
      EXPECT_GT(lo[k], 213.0 * k) << "seed " << seed << " bush " << k;
      EXPECT_LT(hi[k], 213.0 * (k + 1)) << "seed " << seed << " bush " << k;
      // the largest of the three fills its viewport's width or height (the others are as large)
      EXPECT_GT(std::max((hi[k] - lo[k]) / 213, top[k] / 420), 0.6) << "seed " << seed << " bush " << k;
    }
  }
  SetRandomSeed(20260101);
}

}  // namespace
}  // namespace og
