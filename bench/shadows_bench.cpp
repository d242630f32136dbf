// Cast shadows: frames per second of the `cast_shadows` scene headless at 1280×720, as the window
// draws it (frame built, drawn by OpenGL on llvmpipe, finished; no read-back), with shadows
// (the depth pass from the light into the 1024² map, then the 3 × 3 comparison per fragment) and,
// as the peer in the same run, the same frames with the shadows switched off; the CPU rasteriser
// on the same frames; and the exact shadow polygons of the vector output. Results: bench/README.md.
#include <benchmark/benchmark.h>

#include "gallery_scene.h"
#include "../src/render/frontend/shadow_polygons.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/render/cpu_renderer.h"
#include "og/render/headless_gl.h"

namespace og {
namespace {

HeadlessGl& Gl() {
  static HeadlessGl* gl = new HeadlessGl(1280, 720);
  return *gl;
}

enum class Renderer { Gl, Cpu };

void CastShadowsFrames(benchmark::State& state, Renderer renderer, bool shadows) {
  SceneRunner runner(bench::GalleryScene("cast_shadows"));
  runner.Start();
  CpuRenderer cpu;
  Gl().Render(runner.Draw());  // warm up: shaders, glyph atlas
  for (auto _ : state) {
    runner.Advance();
    Frame frame = runner.Draw();
    frame.shadows = shadows;
    if (renderer == Renderer::Gl) {
      Gl().Draw(frame);
      Gl().Finish();
    } else {
      benchmark::DoNotOptimize(cpu.Render(frame, 1280, 720).rgba.data());
    }
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_CastShadowsGl(benchmark::State& state) { CastShadowsFrames(state, Renderer::Gl, true); }
void BM_CastShadowsGlWithoutShadows(benchmark::State& state) { CastShadowsFrames(state, Renderer::Gl, false); }
void BM_CastShadowsCpu(benchmark::State& state) { CastShadowsFrames(state, Renderer::Cpu, true); }
void BM_CastShadowsCpuWithoutShadows(benchmark::State& state) { CastShadowsFrames(state, Renderer::Cpu, false); }

// Building the frames alone (Animate, Projection::Def, Draw), what every renderer's figure includes.
void BM_CastShadowsFrameBuild(benchmark::State& state) {
  SceneRunner runner(bench::GalleryScene("cast_shadows"));
  runner.Start();
  for (auto _ : state) {
    runner.Advance();
    benchmark::DoNotOptimize(runner.Draw().Size());
  }
}

// The vector output's shadow polygons of one frame (every caster projected on the floor, the union
// traced by GLU's tessellator and cut to the floor).
void BM_CastShadowsPolygons(benchmark::State& state) {
  SceneRunner runner(bench::GalleryScene("cast_shadows"));
  runner.Start();
  const Frame& frame = runner.Draw();
  for (auto _ : state) benchmark::DoNotOptimize(frontend::ShadowPolygons(frame).size());
}

BENCHMARK(BM_CastShadowsGl)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(120);
BENCHMARK(BM_CastShadowsGlWithoutShadows)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(120);
BENCHMARK(BM_CastShadowsCpu)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(40);
BENCHMARK(BM_CastShadowsCpuWithoutShadows)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(40);
BENCHMARK(BM_CastShadowsFrameBuild)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(120);
BENCHMARK(BM_CastShadowsPolygons)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace og
