// A frame of torus_as_locus2 (and some_objects) at 1280 × 720 to SVG, PDF and EPS with its smooth
// surfaces shaded across (Gouraud shadings in PDF and EPS, linear gradients in SVG), beside the
// same frame with the meshes' normals dropped, which writes them flat, one colour a triangle, as
// every smooth surface was written before. Results: bench/README.md.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <variant>

#include "gallery_scene.h"
#include "../src/render/vector/depth_list.h"
#include "depth_tested_items.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/render/vector_writer.h"

namespace og {
namespace {

Frame SceneFrame(const char* name, bool smooth) {
  SceneRunner runner(bench::GalleryScene(name));
  runner.Start();
  Frame frame = runner.DrawFrame(1);
  if (!smooth)
    for (Primitive& item : frame.items)
      if (Mesh* mesh = std::get_if<Mesh>(&item)) mesh->normals.clear();
  return frame;
}

// The filled shapes of the ordered frame (visible triangles and their pieces), as FramePainter
// paints them: the unit of the bytes a triangle.
std::size_t VisibleAreas(const Frame& frame, int width, int height) {
  const vector::PixelMapper mapper(frame.view, width, height);
  vector::DepthList list(mapper, frame.light);
  bench::AddDepthTestedItems(frame, list);
  list.OrderBackToFront();
  std::size_t areas = 0;
  for (const vector::DepthShape& s : list.Shapes()) areas += list.PaintOf(s).op != vector::PathPaint::Stroke;
  return areas;
}

void BM_SmoothVector(benchmark::State& state, const char* scene, bool smooth, VectorFormat format, const char* file) {
  const Frame frame = SceneFrame(scene, smooth);
  const std::filesystem::path path = std::filesystem::temp_directory_path() / file;
  for (auto _ : state) WriteVector(frame, 1280, 720, format, path.string());
  const auto bytes = static_cast<double>(std::filesystem::file_size(path));
  state.counters["bytes"] = bytes;
  state.counters["bytes_per_area"] = bytes / static_cast<double>(VisibleAreas(frame, 1280, 720));
}

#define OG_SMOOTH_VECTOR(scene, format, ext)                                                                       \
  BENCHMARK_CAPTURE(BM_SmoothVector, scene##_##ext##_smooth, #scene, true, VectorFormat::format, "og_smooth." #ext) \
      ->Unit(benchmark::kMillisecond);                                                                              \
  BENCHMARK_CAPTURE(BM_SmoothVector, scene##_##ext##_flat, #scene, false, VectorFormat::format, "og_flat." #ext)    \
      ->Unit(benchmark::kMillisecond);

OG_SMOOTH_VECTOR(torus_as_locus2, Svg, svg)
OG_SMOOTH_VECTOR(torus_as_locus2, Pdf, pdf)
OG_SMOOTH_VECTOR(torus_as_locus2, Eps, eps)
OG_SMOOTH_VECTOR(some_objects, Svg, svg)
OG_SMOOTH_VECTOR(some_objects, Pdf, pdf)
OG_SMOOTH_VECTOR(tube_knot, Svg, svg)
OG_SMOOTH_VECTOR(tube_knot, Pdf, pdf)
OG_SMOOTH_VECTOR(sweep_frames, Svg, svg)
OG_SMOOTH_VECTOR(sweep_frames, Pdf, pdf)

}  // namespace
}  // namespace og
