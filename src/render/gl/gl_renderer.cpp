#include "og/render/gl_renderer.h"

#include <epoxy/gl.h>

#include <cstring>
#include <string>
#include <vector>

#include "../frontend/frame_batcher.h"
#include "../frontend/glyph_atlas.h"
#include "frame_uniforms.h"
#include "glyph_pipeline.h"
#include "image_pipeline.h"
#include "og/core/error.h"
#include "segment_pipeline.h"
#include "shadow_map.h"
#include "translucent_depth.h"
#include "triangle_pipeline.h"

namespace og {

namespace {

void RequireContext() {
  const int version = epoxy_gl_version();  // 0 without a current context
  if (version == 0) throw Error("GlRenderer: no current OpenGL context");
  if (!epoxy_is_desktop_gl() || version < 33)
    throw Error("GlRenderer: needs OpenGL 3.3, the context has " + std::to_string(version / 10) + "." +
                std::to_string(version % 10));
}

int CurrentSamples() {
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  return samples;
}

}  // namespace

struct GlRenderer::Impl {
  Impl()
      : atlas(OG_FONT_FILE),
        segments(epoxy_has_gl_extension("GL_ARB_sample_shading")) {}

  void Draw(const Frame& frame, int width, int height);
  void DrawShadowMap(const frontend::FrameBatches& batches, const gl::FrameUniforms& u);
  bool ShadowMapShows(const frontend::FrameBatches& batches, const gl::FrameUniforms& u) const;
  void DrawTranslucentDepth(const frontend::FrameBatches& batches, const gl::FrameUniforms& u, int width, int height);
  void Clear(const Color& background) const;
  void DrawOpaque(const gl::FrameUniforms& u, bool split);
  void DrawLines3d(const gl::FrameUniforms& u, int split);
  void DrawTranslucent(const frontend::FrameBatches& batches, const gl::FrameUniforms& u, bool split);
  void DrawRun(const frontend::BatchRun& run, const gl::FrameUniforms& u);

  frontend::GlyphAtlas atlas;
  frontend::FrameBatcher batcher;
  gl::SegmentPipeline segments;
  gl::TrianglePipeline triangles;
  gl::GlyphPipeline glyphs;
  gl::ImagePipeline images;
  gl::ShadowMap shadow_map;
  gl::TranslucentDepth translucent_depth;
  // What the map holds: the light's view and the opaque triangles it was drawn from.
  bool shadow_map_drawn = false;
  gl::FrameUniforms shadow_view;
  std::vector<frontend::TriangleVertex> shadow_triangles;
  GlStats stats;
};

GlRenderer::GlRenderer() {
  RequireContext();
  impl_ = std::make_unique<Impl>();
}

GlRenderer::~GlRenderer() = default;

const GlStats& GlRenderer::LastStats() const { return impl_->stats; }

void GlRenderer::Draw(const Frame& frame, int width, int height) {
  if (width <= 0 || height <= 0)
    throw Error("GlRenderer: image size " + std::to_string(width) + "x" + std::to_string(height) + " is invalid");
  impl_->Draw(frame, width, height);
}

void GlRenderer::Impl::Draw(const Frame& frame, int width, int height) {
  stats = {};
  const frontend::FrameBatches& batches = batcher.Build(frame, width, height, atlas);
  const gl::FrameUniforms u = gl::FrameUniforms::For(frame, width, height, CurrentSamples(), &batches);
  segments.Upload(batches);
  triangles.Upload(batches);
  glyphs.Upload(batches, atlas);
  images.Upload(batches);

  if (u.shadows) DrawShadowMap(batches, u);
  // Only frames with both lines in space and translucent surfaces pay for the split.
  const bool split = batches.SplitsLinesAtTranslucentSurfaces(u.clip_near);
  if (split) DrawTranslucentDepth(batches, u, width, height);
  glViewport(0, 0, width, height);
  Clear(frame.background);
  DrawOpaque(u, split);
  DrawTranslucent(batches, u, split);

  // Leave the state as a GL user would expect it (e.g. a GUI drawn over the frame).
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glBindVertexArray(0);
  glUseProgram(0);
}

// The depth pass from the light, into the map the triangle shader reads — only when the light's
// view or a triangle that may cast a shadow changed since the map was drawn: a camera that moves
// around still objects, or a still frame drawn again, reuses it.
void GlRenderer::Impl::DrawShadowMap(const frontend::FrameBatches& batches, const gl::FrameUniforms& u) {
  if (!ShadowMapShows(batches, u)) {
    shadow_map.Begin(u.shadow_size);
    triangles.DrawShadowCasters(u, stats);
    shadow_map.End();
    ++stats.shadow_passes;
    shadow_map_drawn = true;
    shadow_view = u;
    shadow_triangles = batches.opaque_triangles;
  }
  shadow_map.Bind(gl::FrameUniforms::kShadowMapUnit);
}

bool GlRenderer::Impl::ShadowMapShows(const frontend::FrameBatches& batches, const gl::FrameUniforms& u) const {
  const gl::FrameUniforms& s = shadow_view;
  const auto same = [](const auto& a, const auto& b) { return std::memcmp(a, b, sizeof a) == 0; };
  const std::vector<frontend::TriangleVertex>& t = batches.opaque_triangles;
  return shadow_map_drawn && s.shadow_size == u.shadow_size && same(s.world_to_light, u.world_to_light) &&
         same(s.light_origin, u.light_origin) && same(s.light_forward, u.light_forward) &&
         same(s.light_depth, u.light_depth) && t.size() == shadow_triangles.size() &&
         (t.empty() || std::memcmp(t.data(), shadow_triangles.data(), t.size() * sizeof t[0]) == 0);
}

// The nearest depth of the depth-tested translucent triangles at each pixel's centre, which the
// line shader reads to draw each part of a line before or after them.
void GlRenderer::Impl::DrawTranslucentDepth(const frontend::FrameBatches& batches, const gl::FrameUniforms& u,
                                            int width, int height) {
  translucent_depth.Begin(width, height);
  for (const frontend::BatchRun& run : batches.translucent_runs)
    if (run.kind == frontend::BatchKind::Triangles && !run.layered)
      triangles.DrawTranslucentDepth(u, run.first, run.count, stats);
  translucent_depth.End();
  translucent_depth.Bind(gl::FrameUniforms::kTranslucentDepthUnit);
}

void GlRenderer::Impl::Clear(const Color& background) const {
  const Color c = background.none ? PureWhite : background;
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glClearColor(c.r, c.g, c.b, c.a);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // Drawing never touches alpha: coverage and blending stay in the colour, the image stays opaque.
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
}

void GlRenderer::Impl::DrawOpaque(const gl::FrameUniforms& u, bool split) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  triangles.DrawOpaque(u, stats);
  images.DrawOpaque(u, stats);
  // Line rims are blended (alpha = coverage) and still write depth. That is exact because
  // nothing opaque is drawn after them that lies beneath: the triangles came first, and the
  // segment batch itself is in frame order. (An earlier translucent item is hidden under the
  // one-pixel rim, which is not noticeable.)
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  if (!u.clip_near) {  // 2D: one layer an item, the joins of a line share its depth
    segments.DrawOpaque(u, stats);
    return;
  }
  // 3D: along a line that recedes from the eye each segment lies a little deeper than the one
  // before, so a rim written first would punch holes into its neighbour: the cores (the pixels a
  // line covers wholly, solid), then the depths of the rim pixels covered by half or more (a
  // farther line does not show over them), then the rims, antialiased exactly over whatever lies
  // behind. With translucent surfaces in the frame only the parts behind the nearest of them are
  // drawn now (the surfaces tint them), the parts in front after the surfaces.
  DrawLines3d(u, split ? 1 : 0);
}

void GlRenderer::Impl::DrawLines3d(const gl::FrameUniforms& u, int split) {
  segments.DrawOpaque(u, stats, 1, split);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  segments.DrawOpaque(u, stats, 3, split);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  glDepthMask(GL_FALSE);
  segments.DrawOpaque(u, stats, 2, split);
  glDepthMask(GL_TRUE);
}

void GlRenderer::Impl::DrawTranslucent(const frontend::FrameBatches& batches, const gl::FrameUniforms& u, bool split) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  // Truly depth-tested parts first: items on top (layered) must blend over them, not hide them.
  // Between them the parts of opaque lines in space in front of the nearest translucent surface,
  // painted over it (and whatever lies behind it) at full strength, its tint around them.
  for (const bool layered : {false, true}) {
    if (layered && split) {
      glDepthFunc(GL_LEQUAL);
      glDepthMask(GL_TRUE);
      DrawLines3d(u, 2);
    }
    for (const frontend::BatchRun& run : batches.translucent_runs)
      if (run.layered == layered) DrawRun(run, u);
  }
}

void GlRenderer::Impl::DrawRun(const frontend::BatchRun& run, const gl::FrameUniforms& u) {
  // A layered item that writes its depth and tests with GL_LESS blends only once where its own
  // parts overlap (line joins), while later items (smaller depth) still pass.
  const bool segments_may = run.kind == frontend::BatchKind::Segments && segments.TranslucentWritesDepth(u.samples);
  const bool writes_depth =
      run.layered && (run.kind == frontend::BatchKind::Triangles || run.kind == frontend::BatchKind::Images || segments_may);
  glDepthMask(writes_depth ? GL_TRUE : GL_FALSE);
  glDepthFunc(writes_depth ? GL_LESS : GL_LEQUAL);
  switch (run.kind) {
    case frontend::BatchKind::Segments: segments.DrawTranslucent(u, run.first, run.count, stats); break;
    case frontend::BatchKind::Triangles: triangles.DrawTranslucent(u, run.first, run.count, stats); break;
    case frontend::BatchKind::Glyphs: glyphs.Draw(u, run.first, run.count, stats); break;
    case frontend::BatchKind::Images: images.DrawTranslucent(u, run.first, run.count, stats); break;
  }
}

}  // namespace og
