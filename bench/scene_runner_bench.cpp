// What frame K costs now that every frame on the way is drawn (SceneRunner::DrawFrame, behind
// `og render --frame K`), against the earlier path that only animated up to K and drew frame K —
// which gave the wrong picture for scenes that change their state in Draw. The heaviest scenes
// of the gallery, at their middle frame. Results: bench/README.md.
#include <benchmark/benchmark.h>

#include "gallery_scene.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"

namespace og {
namespace {

// Frame k as og render --frame k draws it: Draw and Animate for frames 1 … k − 1, then Draw.
void DrawEveryFrame(benchmark::State& state, const char* name, int k) {
  const SceneInfo& info = bench::GalleryScene(name);
  for (auto _ : state) {
    SceneRunner runner(info);
    benchmark::DoNotOptimize(runner.DrawFrame(k).Size());
  }
}

// The earlier path: Animate only (with Projection::Def) up to frame k, then one Draw.
void AnimateOnly(benchmark::State& state, const char* name, int k) {
  const SceneInfo& info = bench::GalleryScene(name);
  for (auto _ : state) {
    SceneRunner runner(info);
    runner.Start();
    for (int i = 1; i < k; ++i) runner.Advance();
    benchmark::DoNotOptimize(runner.Draw().Size());
  }
}

BENCHMARK_CAPTURE(DrawEveryFrame, catacaustic_150, "catacaustic", 150)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(AnimateOnly, catacaustic_150, "catacaustic", 150)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(DrawEveryFrame, torus_as_locus2_90, "torus_as_locus2", 90)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(AnimateOnly, torus_as_locus2_90, "torus_as_locus2", 90)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(DrawEveryFrame, mandelbrot_set2_24, "mandelbrot_set2", 24)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(AnimateOnly, mandelbrot_set2_24, "mandelbrot_set2", 24)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(DrawEveryFrame, refraction_on_line_150, "refraction_on_line", 150)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(AnimateOnly, refraction_on_line_150, "refraction_on_line", 150)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(DrawEveryFrame, edge_orthogonal_850, "edge_orthogonal", 850)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(AnimateOnly, edge_orthogonal_850, "edge_orthogonal", 850)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace og
