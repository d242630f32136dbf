// What running a scene in a worker process costs: the frame drawn there, written into shared
// memory and read back by og, against the same frame drawn in og itself. The Koch curve of level
// 12 (16,777,217 points, 400 MB of coordinates a frame) is the heaviest frame of the gallery;
// circumference (10 primitives) shows the cost of one round trip. Results: bench/README.md.
#include <benchmark/benchmark.h>

#include "gallery_scene.h"
#include "og/app/scene_host.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_worker.h"

namespace og {
namespace {

const SceneInfo& Scene(const char* name) { return bench::GalleryScene(name); }

// Frame k drawn again and again (Draw, not DrawFrame, which returns a frame already drawn as it
// is): the steady state of an animation or of a window's redraws.
void DrawAgain(benchmark::State& state, SceneHost& host, int k, double points) {
  host.Start();
  host.DrawFrame(k);
  for (auto _ : state) benchmark::DoNotOptimize(host.Draw().Size());
  if (points > 0) state.counters["points/s"] = benchmark::Counter(points * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_KochLevel12InProcess(benchmark::State& state) {
  const std::unique_ptr<SceneHost> host = OpenScene(Scene("koch_curve"));
  DrawAgain(state, *host, 13, 16777217);
}
BENCHMARK(BM_KochLevel12InProcess)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_KochLevel12InWorker(benchmark::State& state) {
  SceneWorker worker(Scene("koch_curve"), SceneLimits());
  DrawAgain(state, worker, 13, 16777217);
}
BENCHMARK(BM_KochLevel12InWorker)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CircumferenceInProcess(benchmark::State& state) {
  const std::unique_ptr<SceneHost> host = OpenScene(Scene("circumference"));
  DrawAgain(state, *host, 1, 0);
}
BENCHMARK(BM_CircumferenceInProcess)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_CircumferenceInWorker(benchmark::State& state) {
  SceneWorker worker(Scene("circumference"), SceneLimits());
  DrawAgain(state, worker, 1, 0);
}
BENCHMARK(BM_CircumferenceInWorker)->Unit(benchmark::kMicrosecond)->UseRealTime();

// Starting a worker and loading a scene in it (the cost of each restart after a crash).
void BM_WorkerStart(benchmark::State& state) {
  for (auto _ : state) {
    SceneWorker worker(Scene("circumference"), SceneLimits());
    worker.Start();
    benchmark::DoNotOptimize(worker.Pid());
  }
}
BENCHMARK(BM_WorkerStart)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace og
