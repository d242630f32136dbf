#include "og/render/cpu_renderer.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#include "../frontend/frame_batcher.h"
#include "glyph_stage.h"
#include "image_stage.h"
#include "sample_buffer.h"
#include "segment_stage.h"
#include "triangle_stage.h"

namespace og {

namespace {

constexpr int kMaxThreads = 8;

int ThreadsFor(int bands) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::clamp(std::min(cores, bands), 1, kMaxThreads);
}

}  // namespace

struct CpuRenderer::Impl {
  explicit Impl(int s) : samples(s >= 4 ? 4 : 1), atlas(OG_FONT_FILE) {}

  Image Render(const Frame& frame, int width, int height);
  // Everything GlRenderer draws, as draw calls in its order and with its GL state.
  void PrepareCommands(const frontend::FrameBatches& batches, const frontend::Uniforms& u, const cpu::BandLayout& layout);
  // The nearest depth of the depth-tested translucent triangles (GlRenderer's TranslucentDepth).
  void PrepareTranslucentDepth(const frontend::FrameBatches& batches, const frontend::Uniforms& u, const cpu::BandLayout& layout);
  // The opaque lines in space: cores, rim depths, rims (of the parts in `split`).
  void PrepareLines3d(const cpu::SegmentStage::Prepared& lines, cpu::TranslucentSplit split);
  void PrepareTranslucentRun(const frontend::FrameBatches& batches, const frontend::BatchRun& run, const frontend::Uniforms& u,
                             const cpu::BandLayout& layout);

  int samples;
  frontend::GlyphAtlas atlas;
  frontend::FrameBatcher batcher;
  cpu::ImageStage images;
  std::vector<std::unique_ptr<cpu::DrawCommand>> commands;
  std::shared_ptr<const cpu::ShadowMap> shadow;  // this frame's, when it casts shadows
};

CpuRenderer::CpuRenderer(int samples) : impl_(std::make_unique<Impl>(samples)) {}

CpuRenderer::~CpuRenderer() = default;

Image CpuRenderer::Render(const Frame& frame, int width, int height) {
  RequireImageSize("CpuRenderer: ", width, height);
  return impl_->Render(frame, width, height);
}

Image CpuRenderer::Impl::Render(const Frame& frame, int width, int height) {
  const frontend::FrameBatches& batches = batcher.Build(frame, width, height, atlas);
  const frontend::Uniforms u = frontend::Uniforms::For(frame, width, height, samples, &batches);
  shadow = cpu::ShadowMap::Render(batches.opaque_triangles, u);
  const cpu::BandLayout layout = cpu::BandLayout::For(width, height, samples);
  images.Prepare(batches);
  PrepareCommands(batches, u, layout);

  // Bands are taken by the threads one after the other; each fills its band with every draw
  // call in order, so the picture does not depend on the number of threads.
  Image image(width, height);
  const Color background = frame.background.none ? PureWhite : frame.background;
  std::atomic<int> next{0};
  const auto work = [&] {
    cpu::SampleBuffer target(width, layout.rows, samples);
    for (int b = next++; b < layout.Count(); b = next++) {
      const cpu::Band band{b, b * layout.rows, std::min(height, (b + 1) * layout.rows)};
      target.Begin(band.y0, band.y1 - band.y0, background, 1.0f);
      for (const auto& command : commands) command->Draw(band, target);
      target.Resolve(image);
    }
  };
  {
    std::vector<std::jthread> workers;
    for (int k = 1; k < ThreadsFor(layout.Count()); ++k) workers.emplace_back(work);
    work();
  }
  commands.clear();
  shadow.reset();
  return image;
}

void CpuRenderer::Impl::PrepareCommands(const frontend::FrameBatches& b, const frontend::Uniforms& u,
                                        const cpu::BandLayout& layout) {
  using cpu::Blend;
  using cpu::DepthFunc;
  using Mode = cpu::SegmentStage::Mode;
  commands.clear();
  const cpu::MergeState opaque{DepthFunc::LessEqual, true, Blend::None};
  cpu::MergeState surfaces = opaque;
  surfaces.polygon_offset = b.polygon_offset;
  commands.push_back(cpu::TriangleStage::Prepare(b.opaque_triangles, 0, b.opaque_triangles.size(), u, layout, surfaces, shadow));
  commands.push_back(images.Prepare(b.opaque_images, 0, b.opaque_images.size(), u, layout, opaque));
  // Line rims are blended (alpha = coverage); in 3D cores first, then the depths of the rim pixels
  // covered by half or more, then rims without depth writes (see GlRenderer::Impl::DrawOpaque).
  const auto lines = cpu::SegmentStage::Prepare(b.opaque_segments, 0, b.opaque_segments.size(), u, layout);
  const bool split = b.SplitsLinesAtTranslucentSurfaces(u.clip_near);
  if (split) PrepareTranslucentDepth(b, u, layout);
  if (!u.clip_near)
    commands.push_back(cpu::SegmentStage::Command(lines, Mode::All, samples, {DepthFunc::LessEqual, true, Blend::Alpha}));
  else
    PrepareLines3d(lines, split ? cpu::TranslucentSplit::Behind : cpu::TranslucentSplit::All);
  // Truly depth-tested translucent parts first: items on top must blend over them; between them
  // the parts of the lines in space in front of the nearest translucent surface.
  for (const bool layered : {false, true}) {
    if (layered && split) PrepareLines3d(lines, cpu::TranslucentSplit::InFront);
    for (const frontend::BatchRun& run : b.translucent_runs)
      if (run.layered == layered) PrepareTranslucentRun(b, run, u, layout);
  }
}

void CpuRenderer::Impl::PrepareTranslucentDepth(const frontend::FrameBatches& b, const frontend::Uniforms& u,
                                                const cpu::BandLayout& layout) {
  cpu::MergeState state{cpu::DepthFunc::Less, false, cpu::Blend::NearestTranslucent};
  state.polygon_offset = b.polygon_offset;
  for (const frontend::BatchRun& run : b.translucent_runs)
    if (run.kind == frontend::BatchKind::Triangles && !run.layered)
      commands.push_back(cpu::TriangleStage::Prepare(b.translucent_triangles, run.first, run.count, u, layout, state, nullptr));
}

void CpuRenderer::Impl::PrepareLines3d(const cpu::SegmentStage::Prepared& lines, cpu::TranslucentSplit split) {
  using cpu::Blend;
  using cpu::DepthFunc;
  using Mode = cpu::SegmentStage::Mode;
  const auto command = [&](Mode mode, bool depth_write, Blend blend) {
    cpu::MergeState state{DepthFunc::LessEqual, depth_write, blend};
    state.translucent_split = split;
    commands.push_back(cpu::SegmentStage::Command(lines, mode, samples, state));
  };
  command(Mode::Cores, true, Blend::Alpha);
  command(Mode::RimDepths, true, Blend::DepthOnly);
  command(Mode::Rims, false, Blend::Alpha);
}

void CpuRenderer::Impl::PrepareTranslucentRun(const frontend::FrameBatches& b, const frontend::BatchRun& run,
                                              const frontend::Uniforms& u, const cpu::BandLayout& layout) {
  // A layered item writes its depth and tests with "less", so it blends only once where its own
  // parts overlap; segments can do so only when their coverage is a sample mask.
  const bool segments_may = run.kind == frontend::BatchKind::Segments && u.samples > 1;
  const bool writes =
      run.layered && (run.kind == frontend::BatchKind::Triangles || run.kind == frontend::BatchKind::Images || segments_may);
  cpu::MergeState state{writes ? cpu::DepthFunc::Less : cpu::DepthFunc::LessEqual, writes, cpu::Blend::Alpha};
  switch (run.kind) {
    case frontend::BatchKind::Segments: {
      const auto prepared = cpu::SegmentStage::Prepare(b.translucent_segments, run.first, run.count, u, layout);
      commands.push_back(cpu::SegmentStage::Command(prepared, cpu::SegmentStage::Mode::Translucent, samples, state));
      break;
    }
    case frontend::BatchKind::Triangles:
      state.polygon_offset = b.polygon_offset;
      commands.push_back(cpu::TriangleStage::Prepare(b.translucent_triangles, run.first, run.count, u, layout, state, shadow));
      break;
    case frontend::BatchKind::Glyphs:
      commands.push_back(cpu::GlyphStage::Prepare(b.glyphs, run.first, run.count, atlas, u, layout, state));
      break;
    case frontend::BatchKind::Images:
      state.blend = cpu::Blend::Premultiplied;
      commands.push_back(images.Prepare(b.translucent_images, run.first, run.count, u, layout, state));
      break;
  }
}

}  // namespace og
