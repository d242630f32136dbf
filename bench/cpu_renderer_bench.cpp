// The CPU rasteriser against headless OpenGL (llvmpipe) on the same frames: the peer torus of
// bench/compare_asymptote (100 × 50 patches, smooth and reflecting, 802 × 444), some_objects and
// torus_as_locus2 at 1280 × 720, and a 2D scene; every picture read back. Results: bench/README.md.
#include <benchmark/benchmark.h>

#include <string>

#include "gallery_scene.h"
#include "og/app/scene_loader.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/render/cpu_renderer.h"
#include "og/render/headless_gl.h"

namespace og {
namespace {

struct Shot {
  Frame frame;
  int width, height;
};

Shot ShotOf(const std::string& name) {
  const bool file = name.ends_with(".cpp");
  const SceneInfo info = file ? LoadScene(std::string(OG_BENCH_SCENES) + "/" + name) : bench::GalleryScene(name);
  SceneRunner runner(info);
  runner.Start();
  return file ? Shot{runner.Draw(), 802, 444} : Shot{runner.Draw(), 1280, 720};
}

void BM_CpuRender(benchmark::State& state, const char* name) {
  const Shot shot = ShotOf(name);
  CpuRenderer cpu;
  for (auto _ : state) benchmark::DoNotOptimize(cpu.Render(shot.frame, shot.width, shot.height).rgba.data());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_GlRender(benchmark::State& state, const char* name) {
  const Shot shot = ShotOf(name);
  HeadlessGl gl(shot.width, shot.height);
  for (int i = 0; i < 20; ++i) gl.Render(shot.frame);  // warm up: shaders, llvmpipe's threads
  for (auto _ : state) benchmark::DoNotOptimize(gl.Render(shot.frame).rgba.data());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

#define OG_RENDER_PAIR(label, name)                                                                    \
  BENCHMARK_CAPTURE(BM_CpuRender, label, name)->Unit(benchmark::kMillisecond)->UseRealTime();        \
  BENCHMARK_CAPTURE(BM_GlRender, label, name)->Unit(benchmark::kMillisecond)->UseRealTime();

OG_RENDER_PAIR(peer_torus, "torus.cpp")
OG_RENDER_PAIR(some_objects, "some_objects")
OG_RENDER_PAIR(torus_as_locus2, "torus_as_locus2")
OG_RENDER_PAIR(circumference, "circumference")

}  // namespace
}  // namespace og
