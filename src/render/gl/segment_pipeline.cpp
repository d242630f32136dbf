#include "segment_pipeline.h"

#include <cstddef>
#include <string>

#include "shaders.h"

namespace og::gl {

namespace {

std::string VertexSource() { return std::string(shaders::kVersion) + shaders::kCommon + shaders::kSegmentVertex; }

std::string FragmentSource(bool translucent, bool sample_mask) {
  std::string s = shaders::kVersion;
  if (sample_mask) s += "#extension GL_ARB_sample_shading : enable\n";
  s += "#define OG_TRANSLUCENT " + std::to_string(translucent ? 1 : 0) + "\n";
  s += "#define OG_SAMPLE_MASK " + std::to_string(sample_mask ? 1 : 0) + "\n";
  return s + shaders::kSegmentFragment;
}

}  // namespace

SegmentPipeline::SegmentPipeline(bool sample_mask)
    : sample_mask_(sample_mask),
      opaque_("segment", VertexSource(), FragmentSource(false, sample_mask)),
      translucent_("translucent segment", VertexSource(), FragmentSource(true, sample_mask)) {
  glGenVertexArrays(1, &vao_);
}

SegmentPipeline::~SegmentPipeline() { glDeleteVertexArrays(1, &vao_); }

void SegmentPipeline::Upload(const frontend::FrameBatches& batches) {
  opaque_count_ = batches.opaque_segments.size();
  buffer_.Upload(batches.opaque_segments, batches.translucent_segments);
}

void SegmentPipeline::DrawOpaque(const FrameUniforms& u, GlStats& stats, int pass, int split) {
  Draw(opaque_, u, 0, opaque_count_, stats, pass, split);
}

void SegmentPipeline::DrawTranslucent(const FrameUniforms& u, std::size_t first, std::size_t count, GlStats& stats) {
  Draw(translucent_, u, opaque_count_ + first, count, stats);
}

void SegmentPipeline::Draw(ShaderProgram& program, const FrameUniforms& u, std::size_t first, std::size_t count,
                           GlStats& stats, int pass, int split) {
  if (count == 0) return;
  u.ApplyTo(program);
  glUniform1i(program.Uniform("u_coverage_pass"), pass);
  glUniform1i(program.Uniform("u_translucent_split"), split);
  glUniform1i(program.Uniform("u_translucent_depth"), FrameUniforms::kTranslucentDepthUnit);
  glBindVertexArray(vao_);
  buffer_.Bind();
  // GL 3.3 has no base instance, so a range of instances is selected by where the attributes point.
  using S = frontend::SegmentInstance;
  SetAttributes({{0, 3, GL_FLOAT, offsetof(S, p0)},
                 {1, 3, GL_FLOAT, offsetof(S, p1)},
                 {2, 4, GL_UNSIGNED_BYTE, offsetof(S, color)},
                 {3, 1, GL_FLOAT, offsetof(S, half_width)},
                 {4, 1, GL_FLOAT, offsetof(S, layer)},
                 {5, 1, GL_FLOAT, offsetof(S, offset)},
                 {6, 2, GL_FLOAT, offsetof(S, cut0)},
                 {7, 2, GL_FLOAT, offsetof(S, cut1)}},
                sizeof(S), first * sizeof(S), 1);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(count));
  ++stats.draw_calls;
  stats.vertices += 4 * static_cast<long long>(count);
}

}  // namespace og::gl
