// Finely traced polylines in space, as the curvature_lines scene draws them: 24 curves on an
// ellipsoid of 40,000 points each, a few hundredths of a pixel apart at 1280×720, drawn with a
// weight of 3 by OpenGL (headless) and by the CPU renderer. What it measures is the front end's
// merging of the points into segments and the drawing of those. Results: bench/README.md.
#include <benchmark/benchmark.h>

#include <cmath>

#include "og/render/cpu_renderer.h"
#include "og/render/headless_gl.h"

namespace og {
namespace {

constexpr int kWidth = 1280, kHeight = 720;

Frame DenseCurvesInSpace() {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = {0, -30, 8};
  frame.view.camera.target = {0, 0, 0};
  frame.view.camera.up = {0, 0, 1};
  frame.background = PureWhite;
  constexpr int kCurves = 24, kPoints = 40000;
  for (int c = 0; c < kCurves; ++c) {
    // Latitude circles and meridians of the ellipsoid x²/64 + y²/36 + z²/16 = 1, bent a little.
    Polyline line;
    line.style.color = c % 2 ? Blue : Red;
    line.style.weight = 3;
    const Real fixed = PI * (c / 2 + 0.5) / (kCurves / 2);
    for (int i = 0; i < kPoints; ++i) {
      const Real t = 2 * PI * i / kPoints, u = c % 2 ? fixed : t, v = c % 2 ? 0.5 * t : fixed + 0.05 * std::sin(5 * t);
      line.points.emplace_back(8 * std::cos(u) * std::sin(v), 6 * std::sin(u) * std::sin(v), 4 * std::cos(v));
    }
    frame.Add(line);
  }
  return frame;
}

void BM_DenseChainsInSpaceGl(benchmark::State& state) {
  const Frame frame = DenseCurvesInSpace();
  HeadlessGl gl(kWidth, kHeight);
  gl.Render(frame);  // shaders
  for (auto _ : state) benchmark::DoNotOptimize(gl.Render(frame).rgba.data());
  state.counters["vertices"] = static_cast<double>(gl.LastStats().vertices);  // 4 a segment and pass
}
BENCHMARK(BM_DenseChainsInSpaceGl)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DenseChainsInSpaceCpu(benchmark::State& state) {
  const Frame frame = DenseCurvesInSpace();
  CpuRenderer cpu;
  for (auto _ : state) benchmark::DoNotOptimize(cpu.Render(frame, kWidth, kHeight).rgba.data());
}
BENCHMARK(BM_DenseChainsInSpaceCpu)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace og
