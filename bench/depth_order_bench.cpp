// The visibility order of 3D frames in the vector path: projecting a frame's items into a
// DepthList, ordering it (BspOrder), and the mean-depth sort it replaced, for the torus of
// bench/scenes/torus.cpp (100 × 50 patches) at 802 × 444, and some_objects, torus_as_locus2 and
// rocking_horse at 1280 × 720.
// Results: bench/README.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "gallery_scene.h"
#include "../src/render/vector/depth_list.h"
#include "depth_tested_items.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/geo3d/param_surface.h"

namespace og {
namespace {

// The surface of bench/scenes/torus.cpp.
class TorusSurface : public ParamSurface {
 public:
  P3d SurfacePoint(Real u, Real v) override {
    const Real R = 2, r = 0.7;
    return P3d((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
  }
};

Frame TorusFrame() {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = {6, 4, 3};  // DefaultCamera( 6, 4, 3 )
  SetCurrentFrame(&frame);
  TorusSurface torus;
  torus.Def(Orange, 101, 51, 0, 2 * PI, 0, 2 * PI);
  torus.Shade(SMOOTH, REFLECTING);
  SetCurrentFrame(nullptr);
  return frame;
}

Frame SceneFrame(const char* name) {
  SceneRunner runner(bench::GalleryScene(name));
  runner.Start();
  return runner.DrawFrame(1);
}

bool IsSurface(const Primitive& item) {
  if (const CircleArc* arc = std::get_if<CircleArc>(&item)) return arc->filled;
  return std::holds_alternative<Mesh>(item) || std::holds_alternative<FilledPolygon>(item);
}

// The depth-tested items of the frame as FramePainter::Paint3d collects them.
vector::DepthList Project(const Frame& frame, const vector::PixelMapper& mapper) {
  vector::DepthList list(mapper, frame.light);
  const bool surfaces = std::any_of(frame.items.begin(), frame.items.end(), [](const Primitive& item) {
    return IsSurface(item) && std::visit([](const auto& p) { return p.style.zbuffer; }, item);
  });
  if (surfaces) list.SetMaxSegmentPixels(8);
  bench::AddDepthTestedItems(frame, list);
  return list;
}

enum class What { Project, Order, MeanDepthSort };

// The frames are made on first use, not while benchmarks are registered (the gallery's scenes
// register themselves during static initialisation too).
void BM_DepthOrder(benchmark::State& state, const Frame& (*make)(), int width, int height, What what) {
  const Frame& frame = make();
  const vector::PixelMapper mapper(frame.view, width, height);
  std::size_t before = 0, after = 0;
  for (auto _ : state) {
    vector::DepthList list = Project(frame, mapper);
    before = list.Shapes().size();
    if (what == What::Order) list.OrderBackToFront();
    if (what == What::MeanDepthSort) {
      std::vector<vector::DepthShape> shapes = list.Shapes();
      std::stable_sort(shapes.begin(), shapes.end(),
                       [](const vector::DepthShape& a, const vector::DepthShape& b) { return a.depth > b.depth; });
      benchmark::DoNotOptimize(shapes.data());
    }
    after = list.Shapes().size();
    benchmark::DoNotOptimize(list.Shapes().data());
  }
  state.counters["shapes"] = static_cast<double>(before);
  state.counters["ordered"] = static_cast<double>(after);
}

const Frame& Torus() {
  static const Frame frame = TorusFrame();
  return frame;
}
const Frame& SomeObjects() {
  static const Frame frame = SceneFrame("some_objects");
  return frame;
}
const Frame& TorusAsLocus2() {
  static const Frame frame = SceneFrame("torus_as_locus2");
  return frame;
}

const Frame& RockingHorse() {
  static const Frame frame = SceneFrame("rocking_horse");
  return frame;
}

BENCHMARK_CAPTURE(BM_DepthOrder, torus_project, Torus, 802, 444, What::Project)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DepthOrder, torus_mean_depth_sort, Torus, 802, 444, What::MeanDepthSort)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DepthOrder, torus_bsp, Torus, 802, 444, What::Order)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DepthOrder, some_objects_project, SomeObjects, 1280, 720, What::Project)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DepthOrder, some_objects_mean_depth_sort, SomeObjects, 1280, 720, What::MeanDepthSort)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DepthOrder, some_objects_bsp, SomeObjects, 1280, 720, What::Order)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DepthOrder, torus_as_locus2_project, TorusAsLocus2, 1280, 720, What::Project)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DepthOrder, torus_as_locus2_mean_depth_sort, TorusAsLocus2, 1280, 720, What::MeanDepthSort)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DepthOrder, torus_as_locus2_bsp, TorusAsLocus2, 1280, 720, What::Order)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DepthOrder, rocking_horse_project, RockingHorse, 1280, 720, What::Project)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DepthOrder, rocking_horse_mean_depth_sort, RockingHorse, 1280, 720, What::MeanDepthSort)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DepthOrder, rocking_horse_bsp, RockingHorse, 1280, 720, What::Order)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace og
