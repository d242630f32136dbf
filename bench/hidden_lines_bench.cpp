// The hidden-line drawing of a 10,000-edge polyhedral scene — 29 × 29 boxes of random heights and
// turns on a plane, 10,092 edges, seen in perspective — against the depth-buffer picture of the
// same boxes (shaded, their edges depth-tested) by the CPU rasteriser at 1280 × 720; and a
// torus's silhouette with a few polyhedra.
// Results: bench/README.md.
#include <benchmark/benchmark.h>

#include <random>

#include "og/descriptive/hidden_lines.h"
#include "og/draw/frame.h"
#include "og/geo3d/box.h"
#include "og/geo3d/polyhedron.h"
#include "og/geo3d/surf_of_revol.h"
#include "og/render/cpu_renderer.h"

namespace og {
namespace {

std::vector<Polyhedron> Boxes(int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<Real> u(0, 1);
  std::vector<Polyhedron> boxes;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      Box b;
      b.Def(PureWhite, 1.4, 1.0, 0.6 + 1.5 * u(rng));
      b.Rotate(Zaxis, 360 * u(rng));
      b.Translate(2.0 * i - n, 2.0 * j - n, 0);
      boxes.emplace_back().Def(PureWhite, b);
    }
  return boxes;
}

Camera View() {
  Camera c;
  c.eye = P3d(30, -36, 28);
  c.target = P3d(0, 0, 0);
  return c;
}

void BM_HiddenLines_10kEdges(benchmark::State& state) {
  const std::vector<Polyhedron> boxes = Boxes(29);
  std::size_t edges = 0, pieces = 0;
  for (auto _ : state) {
    HiddenLines h;
    for (const Polyhedron& b : boxes) h.Add(b, Black, THIN);
    pieces = h.Compute(View()).size();
    edges = h.NumberOfSegments();
  }
  state.counters["edges"] = static_cast<double>(edges);
  state.counters["pieces"] = static_cast<double>(pieces);
}
BENCHMARK(BM_HiddenLines_10kEdges)->Unit(benchmark::kMillisecond);

// The drawing into a frame (dashes included), as a scene's Draw makes it.
void BM_HiddenLines_10kEdgesDrawn(benchmark::State& state) {
  const std::vector<Polyhedron> boxes = Boxes(29);
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera = View();
  for (auto _ : state) {
    frame.Clear();
    ScopedFrame scope(frame);
    HiddenLines h;
    for (const Polyhedron& b : boxes) h.Add(b, Black, THIN);
    h.Draw(HIDDEN_DASHED);
  }
  state.counters["polylines"] = static_cast<double>(frame.Size());
}
BENCHMARK(BM_HiddenLines_10kEdgesDrawn)->Unit(benchmark::kMillisecond);

// The peer: the depth-buffer picture of the same boxes, shaded with their edges on top.
void BM_DepthBufferPicture_10kEdges(benchmark::State& state) {
  const std::vector<Polyhedron> boxes = Boxes(29);
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera = View();
  {
    ScopedFrame scope(frame);
    for (const Polyhedron& b : boxes) {
      b.Shade(FLAT);
      b.Contour(Black, THIN);
    }
  }
  CpuRenderer cpu;
  for (auto _ : state) benchmark::DoNotOptimize(cpu.Render(frame, 1280, 720));
}
BENCHMARK(BM_DepthBufferPicture_10kEdges)->Unit(benchmark::kMillisecond);

void BM_HiddenLines_TorusSilhouette(benchmark::State& state) {
  Torus t;
  t.Def(PureWhite, Origin, 4, 1.3, 80, 40);
  t.Rotate(Xaxis, 60);
  std::size_t pieces = 0;
  for (auto _ : state) {
    HiddenLines h;
    h.Add(t, Black, THIN, 160, 80);
    pieces = h.Compute(View()).size();
  }
  state.counters["pieces"] = static_cast<double>(pieces);
}
BENCHMARK(BM_HiddenLines_TorusSilhouette)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace og
