// Surfaces: building the frame of stormy_ocean's animated 256 × 256 sea with normals, and
// curvature evaluation — numerically for a surface that only writes SurfacePoint, and with exact
// derivatives — each beside the bare cost of SurfacePoint on the same grid. Results:
// bench/README.md.
#include <sys/resource.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "gallery_scene.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/draw/frame.h"
#include "og/geo3d/surf_of_revol.h"
#include "og/render/headless_gl.h"
#include "og/surfaces/trochoidal_sea.h"

namespace og {
namespace {

std::vector<TrochoidalWave> Waves() {
  return {{0.56, 22, 0, 0}, {0.31, 13, 25, 1}, {0.18, 8, -40, 2}, {0.10, 5, 70, 0.5}, {0.057, 3, -15, 1.5}, {0.029, 1.8, 110, 2.5}};
}

// One animation step of the sea: its time advanced and its shaded mesh with normals recorded.
void BM_SeaFrame256(benchmark::State& state) {
  TrochoidalSea sea;
  sea.Def(Blue, Waves(), 256, -30, 30, -30, 30);
  Frame frame;
  ScopedFrame scope(frame);
  Real t = 0;
  for (auto _ : state) {
    frame.Clear();
    sea.SetTime(t += 0.04);
    sea.Shade(SMOOTH, REFLECTING);
    benchmark::DoNotOptimize(frame.items.data());
  }
  state.counters["points/s"] = benchmark::Counter(256.0 * 256 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SeaFrame256)->Unit(benchmark::kMillisecond);

// The peer: SurfacePoint alone at the same 256 × 256 points, one call a point.
void BM_SeaSurfacePoints256(benchmark::State& state) {
  TrochoidalSea sea;
  sea.Def(Blue, Waves(), 256, -30, 30, -30, 30);
  for (auto _ : state) {
    Real sum = 0;
    for (int i = 0; i < 256; ++i)
      for (int j = 0; j < 256; ++j) sum += sea.SurfacePoint(-30 + 60.0 * i / 255, -30 + 60.0 * j / 255).z;
    benchmark::DoNotOptimize(sum);
  }
  state.counters["points/s"] = benchmark::Counter(256.0 * 256 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SeaSurfacePoints256)->Unit(benchmark::kMillisecond);

// The CPU time of the whole process (this thread and llvmpipe's), in seconds: with a loaded
// machine the real time varies by tens of percent, the work done much less.
double ProcessCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// stormy_ocean as the window animates it, beside cast_shadows (the window's other measured 3D
// scene): one animation step built and drawn by OpenGL into a canvas of the window's size, no
// read-back; with 4× multisampling (the still frame) or one sample (the running animation's
// drafts). llvmpipe takes a few hundred frames to reach its pace.
void BM_WindowFrames(benchmark::State& state, const char* name, int samples) {
  SceneRunner runner(bench::GalleryScene(name));
  runner.Start();
  HeadlessGl gl(1200, 700, samples);
  gl.Render(runner.Draw());  // shaders, glyph atlas
  for (int i = 0; i < 200; ++i) {
    runner.Advance();
    gl.Draw(runner.Draw());
    gl.Finish();
  }
  const double cpu = ProcessCpuSeconds();
  for (auto _ : state) {
    runner.Advance();
    gl.Draw(runner.Draw());
    gl.Finish();
  }
  const auto frames = static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["cpu_ms"] = 1e3 * (ProcessCpuSeconds() - cpu) / frames;  // a frame, all threads
  state.counters["vertices"] = static_cast<double>(gl.LastStats().vertices);
}
BENCHMARK_CAPTURE(BM_WindowFrames, stormy_ocean, "stormy_ocean", 4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_WindowFrames, cast_shadows, "cast_shadows", 4)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_WindowFrames, stormy_ocean_draft, "stormy_ocean", 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_WindowFrames, cast_shadows_draft, "cast_shadows", 1)->Unit(benchmark::kMillisecond)->UseRealTime();

class UserTorus : public ParamSurface {  // what a user writes: SurfacePoint only
 public:
  P3d SurfacePoint(Real u, Real v) override {
    const Real d = 3 + std::cos(v);
    return P3d(d * std::cos(u), d * std::sin(u), std::sin(v));
  }
};

template <class Surface>
void Curvature(benchmark::State& state, Surface& s) {
  for (auto _ : state) {
    Real sum = 0;
    for (int i = 0; i < 64; ++i)
      for (int j = 0; j < 64; ++j) sum += s.GaussianCurvature(2 * PI * (i + 0.5) / 64, 2 * PI * (j + 0.5) / 64);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["points/s"] = benchmark::Counter(64.0 * 64 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_GaussianCurvatureNumeric(benchmark::State& state) {
  UserTorus torus;
  torus.Def(Yellow, 40, 20, 0, 2 * PI, 0, 2 * PI);
  Curvature(state, torus);
}
BENCHMARK(BM_GaussianCurvatureNumeric)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GaussianCurvatureExact(benchmark::State& state) {
  Torus torus;
  torus.Def(Yellow, Origin, 3, 1, 40, 20);
  Curvature(state, torus);
}
BENCHMARK(BM_GaussianCurvatureExact)->Unit(benchmark::kMillisecond)->UseRealTime();

// The peer: the user's SurfacePoint at the same 64 × 64 points.
void BM_TorusSurfacePoints(benchmark::State& state) {
  UserTorus torus;
  torus.Def(Yellow, 40, 20, 0, 2 * PI, 0, 2 * PI);
  for (auto _ : state) {
    Real sum = 0;
    for (int i = 0; i < 64; ++i)
      for (int j = 0; j < 64; ++j) sum += torus.SurfacePoint(2 * PI * (i + 0.5) / 64, 2 * PI * (j + 0.5) / 64).z;
    benchmark::DoNotOptimize(sum);
  }
  state.counters["points/s"] = benchmark::Counter(64.0 * 64 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TorusSurfacePoints)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same points through a ParamSurface& the compiler cannot see through, as the library calls
// it: no sine or cosine of u hoisted out of the inner loop.
void BM_TorusSurfacePointsVirtual(benchmark::State& state) {
  UserTorus torus;
  torus.Def(Yellow, 40, 20, 0, 2 * PI, 0, 2 * PI);
  ParamSurface* s = &torus;
  benchmark::DoNotOptimize(s);
  for (auto _ : state) {
    Real sum = 0;
    for (int i = 0; i < 64; ++i)
      for (int j = 0; j < 64; ++j) sum += s->SurfacePoint(2 * PI * (i + 0.5) / 64, 2 * PI * (j + 0.5) / 64).z;
    benchmark::DoNotOptimize(sum);
  }
  state.counters["points/s"] = benchmark::Counter(64.0 * 64 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TorusSurfacePointsVirtual)->Unit(benchmark::kMillisecond)->UseRealTime();

// The curvature grid ShadeByCurvature colours by: 64 × 64 vertices, the user's torus (the compact
// stencil; the argument is SetThreads', 0 one thread a core) and Torus (its exact derivatives).
// Real time, since the threads' work does not show in the calling thread's CPU time.
template <class Surface>
void CurvatureGrid(benchmark::State& state, Surface& s) {
  for (auto _ : state) benchmark::DoNotOptimize(s.CurvatureGrid(CurvatureKind::Gaussian));
  state.counters["points/s"] = benchmark::Counter(64.0 * 64 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_CurvatureGridNumeric(benchmark::State& state) {
  UserTorus torus;
  torus.Def(Yellow, 64, 64, 0, 2 * PI, 0, 2 * PI);
  const int threads = static_cast<int>(state.range(0));
  torus.SetThreads(threads);
  CurvatureGrid(state, torus);
  state.counters["threads"] = threads > 0 ? threads : static_cast<double>(std::max(1u, std::thread::hardware_concurrency()));
}
BENCHMARK(BM_CurvatureGridNumeric)->ArgName("threads")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CurvatureGridExact(benchmark::State& state) {
  Torus torus;
  torus.Def(Yellow, Origin, 3, 1, 64, 64);
  CurvatureGrid(state, torus);
}
BENCHMARK(BM_CurvatureGridExact)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace og
