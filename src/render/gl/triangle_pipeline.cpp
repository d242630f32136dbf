#include "triangle_pipeline.h"

#include <cstddef>
#include <string>

#include "shaders.h"

namespace og::gl {

namespace {

std::string Source(const char* body, const char* before = "", bool shadows = false) {
  return std::string(shaders::kVersion) + "#define OG_SHADOWS " + (shadows ? "1" : "0") + "\n" + shaders::kCommon + before +
         body;
}

}  // namespace

TrianglePipeline::TrianglePipeline()
    : program_("triangle", Source(shaders::kTriangleVertex), Source(shaders::kTriangleFragment, shaders::kShadowLookup)),
      shadow_program_("shadowed triangle", Source(shaders::kTriangleVertex),
                      Source(shaders::kTriangleFragment, shaders::kShadowLookup, true)),
      depth_program_("translucent depth", Source(shaders::kTriangleVertex), Source(shaders::kDepthOnlyFragment)),
      caster_program_("shadow", Source(shaders::kShadowVertex), Source(shaders::kShadowFragment)) {
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  buffer_.Bind();
  using V = frontend::TriangleVertex;
  SetAttributes({{0, 3, GL_FLOAT, offsetof(V, position)},
                 {1, 3, GL_FLOAT, offsetof(V, normal)},
                 {2, 4, GL_UNSIGNED_BYTE, offsetof(V, color)},
                 {3, 1, GL_FLOAT, offsetof(V, layer)},
                 {4, 1, GL_FLOAT, offsetof(V, offset)},
                 {5, 1, GL_FLOAT, offsetof(V, shading)}},
                sizeof(V), 0, 0);
  glBindVertexArray(0);
}

TrianglePipeline::~TrianglePipeline() { glDeleteVertexArrays(1, &vao_); }

void TrianglePipeline::Upload(const frontend::FrameBatches& batches) {
  opaque_count_ = batches.opaque_triangles.size();
  polygon_offset_ = batches.polygon_offset;
  buffer_.Upload(batches.opaque_triangles, batches.translucent_triangles);
}

void TrianglePipeline::DrawShadowCasters(const FrameUniforms& u, GlStats& stats) {
  if (opaque_count_ == 0) return;
  u.ApplyShadowTo(caster_program_);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(opaque_count_));
  ++stats.draw_calls;
  stats.vertices += static_cast<long long>(opaque_count_);
}

void TrianglePipeline::DrawOpaque(const FrameUniforms& u, GlStats& stats) { Draw(Lit(u), u, 0, opaque_count_, stats); }

void TrianglePipeline::DrawTranslucent(const FrameUniforms& u, std::size_t first, std::size_t count, GlStats& stats) {
  Draw(Lit(u), u, opaque_count_ + first, count, stats);
}

void TrianglePipeline::DrawTranslucentDepth(const FrameUniforms& u, std::size_t first, std::size_t count,
                                            GlStats& stats) {
  Draw(depth_program_, u, opaque_count_ + first, count, stats);
}

void TrianglePipeline::Draw(ShaderProgram& program, const FrameUniforms& u, std::size_t first, std::size_t count,
                            GlStats& stats) {
  if (count == 0) return;
  u.ApplyTo(program);
  glBindVertexArray(vao_);
  glEnable(GL_CLIP_DISTANCE0);  // the near plane, since the shader rewrites clip-space depth
  // Slope-scaled only: layered triangles have one depth each, so their places are kept.
  if (polygon_offset_ > 0) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(polygon_offset_, 0.0f);
  }
  glDrawArrays(GL_TRIANGLES, static_cast<GLint>(first), static_cast<GLsizei>(count));
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_CLIP_DISTANCE0);
  ++stats.draw_calls;
  stats.vertices += static_cast<long long>(count);
}

}  // namespace og::gl
