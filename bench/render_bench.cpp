// Frame building and rendering of the circumference scene: headless OpenGL at 1280×720 (with and
// without read-back) and Cairo SVG/PDF/EPS. Results: bench/README.md.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "gallery_scene.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/render/headless_gl.h"
#include "og/render/vector_writer.h"

namespace og {
namespace {

const SceneInfo& Circumference() { return bench::GalleryScene("circumference"); }

void BM_BuildFrame(benchmark::State& state) {
  SceneRunner runner(Circumference());
  runner.Start();
  for (auto _ : state) {
    benchmark::DoNotOptimize(runner.Draw().Size());
    runner.Advance();
  }
}
BENCHMARK(BM_BuildFrame);

void BM_GlDraw(benchmark::State& state, bool read_back) {
  SceneRunner runner(Circumference());
  runner.Start();
  const Frame frame = runner.Draw();
  HeadlessGl gl(1280, 720);
  gl.Render(frame);  // warm up: shaders, glyph atlas
  for (auto _ : state) {
    if (read_back) {
      benchmark::DoNotOptimize(gl.Render(frame).rgba.data());
    } else {
      gl.Draw(frame);
      gl.Finish();
    }
  }
  state.counters["draw_calls"] = gl.LastStats().draw_calls;
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_GlDraw, without_read_back, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_GlDraw, with_read_back, true)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Vector(benchmark::State& state, VectorFormat format, const char* name) {
  SceneRunner runner(Circumference());
  runner.Start();
  const Frame frame = runner.Draw();
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  for (auto _ : state) WriteVector(frame, 1280, 720, format, path);
}
BENCHMARK_CAPTURE(BM_Vector, svg, VectorFormat::Svg, "og_bench.svg")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Vector, pdf, VectorFormat::Pdf, "og_bench.pdf")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Vector, eps, VectorFormat::Eps, "og_bench.eps")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace og

BENCHMARK_MAIN();
