// How compact the 3D vector files are: a frame written to SVG and PDF at 1280 × 720, with its
// bytes, the visible input triangles (the shapes of the depth-tested items that keep a visible
// piece after the visibility order), the bytes a visible input triangle, and the filled subpaths
// under 0.01 square pixels that the painter hands the sinks (slivers). Scenes: torus_as_locus2,
// some_objects, tube_knot, sweep_frames, and the two interlocking tori of bench/scenes/tori_100.cpp.
// Results: bench/README.md.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <string>
#include <set>
#include <variant>
#include <vector>

#include "gallery_scene.h"
#include "../src/render/vector/depth_list.h"
#include "depth_tested_items.h"
#include "../src/render/vector/fragment_merge.h"
#include "../src/render/vector/frame_painter.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/geo3d/surf_of_revol.h"
#include "og/render/vector_writer.h"

namespace og {
namespace {

constexpr int kWidth = 1280, kHeight = 720;

Frame SceneFrame(const char* name) {
  SceneRunner runner(bench::GalleryScene(name));
  runner.Start();
  return runner.DrawFrame(1);
}

// bench/scenes/tori_100.cpp.
Frame ToriFrame() {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = {7, 9, 6};  // DefaultCamera( 7, 9, 6 )
  SetCurrentFrame(&frame);
  Torus a, b;
  a.Def(Orange, Origin, 2, 0.6, 101, 101);
  b.Def(LightBlue, Origin, 2, 0.6, 101, 101);
  b.Rotate(Xaxis, 90);
  b.Translate(2, 0, 0);
  a.Shade(SMOOTH);
  b.Shade(SMOOTH);
  SetCurrentFrame(nullptr);
  return frame;
}

const Frame& FrameNamed(const char* name) {
  static std::map<std::string, Frame> frames;
  auto it = frames.find(name);
  if (it == frames.end()) it = frames.emplace(name, std::string(name) == "tori_100" ? ToriFrame() : SceneFrame(name)).first;
  return it->second;
}

// The input shapes of the depth-tested filled items that keep a visible piece, as FramePainter
// orders them (its `order` is shared by the pieces of one input shape), and the pieces among
// them under kSliverArea (which the painter wrote as they were before it merged fragments).
std::size_t VisibleTriangles(const Frame& frame, std::size_t& sliver_pieces) {
  const vector::PixelMapper mapper(frame.view, kWidth, kHeight);
  vector::DepthList list(mapper, frame.light);
  bench::AddDepthTestedItems(frame, list);
  list.OrderBackToFront();
  std::set<std::uint32_t> visible;
  sliver_pieces = 0;
  for (const vector::DepthShape& s : list.Shapes()) {
    if (list.PaintOf(s).op == vector::PathPaint::Stroke) continue;
    visible.insert(s.order);
    Real area = 0;
    for (const vector::PointRange& range : list.LoopsOf(s)) area += vector::LoopArea(list.PointsOf(range));
    sliver_pieces += area < vector::kSliverArea;
  }
  return visible.size();
}

// Counts what the painter sends: filled subpaths and shaded pieces, and those under kSliverArea.
class CountingSink final : public vector::VectorSink {
 public:
  std::size_t subpaths = 0, slivers = 0;
  void Begin(int, int, const Color&) override {}
  void MoveTo(Real x, Real y) override {
    Close();
    loop_.push_back({x, y});
  }
  void LineTo(Real x, Real y) override { loop_.push_back({x, y}); }
  void Arc(Real, Real, Real, Real, Real, bool) override { loop_.clear(); }
  void Circle(Real, Real, Real) override { loop_.clear(); }
  void ClosePath() override { Close(); }
  void Paint(const vector::PathPaint& paint) override {
    Close();
    if (paint.op != vector::PathPaint::Stroke)
      for (const Real area : pending_) Count(area);
    pending_.clear();
  }
  void Text(const vector::TextRun&) override {}
  void Image(const vector::ImageRun&) override {}
  void Shaded(std::span<const vector::ShadedPiece> pieces) override {
    for (const vector::ShadedPiece& piece : pieces) Count(vector::LoopArea(piece.corners));
  }
  void End() override {}

 private:
  void Close() {
    if (loop_.size() >= 3) pending_.push_back(vector::LoopArea(loop_));
    loop_.clear();
  }
  void Count(Real area) {
    ++subpaths;
    slivers += area < vector::kSliverArea;
  }
  std::vector<vector::PixelPoint> loop_;
  std::vector<Real> pending_;
};

void BM_VectorBytes(benchmark::State& state, const char* scene, VectorFormat format, const char* file) {
  const Frame& frame = FrameNamed(scene);
  const std::filesystem::path path = std::filesystem::temp_directory_path() / file;
  for (auto _ : state) WriteVector(frame, kWidth, kHeight, format, path.string());
  const auto bytes = static_cast<double>(std::filesystem::file_size(path));
  std::size_t sliver_pieces = 0;
  const auto triangles = static_cast<double>(VisibleTriangles(frame, sliver_pieces));
  CountingSink counter;
  vector::FramePainter(counter, frame, kWidth, kHeight).Paint();
  state.counters["bytes"] = bytes;
  state.counters["visible_triangles"] = triangles;
  state.counters["bytes_per_triangle"] = bytes / triangles;
  state.counters["filled_subpaths"] = static_cast<double>(counter.subpaths);
  state.counters["slivers"] = static_cast<double>(counter.slivers);
  state.counters["sliver_pieces"] = static_cast<double>(sliver_pieces);
}

#define OG_VECTOR_BYTES(scene)                                                                                        \
  BENCHMARK_CAPTURE(BM_VectorBytes, scene##_svg, #scene, VectorFormat::Svg, "og_bytes.svg")->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(BM_VectorBytes, scene##_pdf, #scene, VectorFormat::Pdf, "og_bytes.pdf")->Unit(benchmark::kMillisecond);

OG_VECTOR_BYTES(torus_as_locus2)
OG_VECTOR_BYTES(some_objects)
OG_VECTOR_BYTES(tube_knot)
OG_VECTOR_BYTES(sweep_frames)
OG_VECTOR_BYTES(tori_100)

}  // namespace
}  // namespace og
