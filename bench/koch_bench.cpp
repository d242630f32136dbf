// The Koch curve of the koch_curve scene to level 12 (16,777,217 points): generating the teragons
// with the handbook's generator, building the frame, and drawing it with headless OpenGL at
// 1280×720. Rates are in points per second. Results: bench/README.md.
#include <benchmark/benchmark.h>

#include "gallery_scene.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/render/headless_gl.h"

namespace og {
namespace {

constexpr int kLevel = 12;

const SceneInfo& KochCurve() { return bench::GalleryScene("koch_curve"); }

// p(n) = 4 p(n-1) - 3 with p(0) = 2: the points of the teragon of level n.
double KochPoints(int level) {
  double p = 2;
  for (int n = 1; n <= level; ++n) p = 4 * p - 3;
  return p;
}

// The scene at frame 13 shows level 12 (its Animate grows one level a frame).
void GrowToLevel12(SceneRunner& runner) {
  runner.Start();
  for (int n = 1; n <= kLevel; ++n) runner.Advance();
}

void BM_KochGenerate(benchmark::State& state) {
  SceneRunner runner(KochCurve());
  double points = 0;
  for (int n = 1; n <= kLevel; ++n) points += KochPoints(n);
  for (auto _ : state) GrowToLevel12(runner);
  state.counters["points/s"] = benchmark::Counter(points * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_KochGenerate)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_KochBuildFrame(benchmark::State& state) {
  SceneRunner runner(KochCurve());
  GrowToLevel12(runner);
  runner.Draw();  // the steady state of an animation: the previous frame's storage is there to reuse
  for (auto _ : state) benchmark::DoNotOptimize(runner.Draw().Size());
  state.counters["points/s"] = benchmark::Counter(KochPoints(kLevel) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_KochBuildFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_KochGlDraw(benchmark::State& state) {
  SceneRunner runner(KochCurve());
  GrowToLevel12(runner);
  const Frame& frame = runner.Draw();
  HeadlessGl gl(1280, 720);
  gl.Render(frame);  // warm up: shaders, glyph atlas
  for (auto _ : state) benchmark::DoNotOptimize(gl.Render(frame).rgba.data());
  state.counters["points/s"] = benchmark::Counter(KochPoints(kLevel) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_KochGlDraw)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace og
