#include "glyph_pipeline.h"

#include <cstddef>
#include <string>

#include "shaders.h"

namespace og::gl {

namespace {

std::string Source(const char* body) { return std::string(shaders::kVersion) + shaders::kCommon + body; }

}  // namespace

GlyphPipeline::GlyphPipeline()
    : program_("glyph", Source(shaders::kGlyphVertex), Source(shaders::kGlyphFragment)) {
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  buffer_.Bind();
  using V = frontend::GlyphVertex;
  SetAttributes({{0, 2, GL_FLOAT, offsetof(V, pixel)},
                 {1, 1, GL_FLOAT, offsetof(V, depth)},
                 {2, 2, GL_FLOAT, offsetof(V, texel)},
                 {3, 4, GL_UNSIGNED_BYTE, offsetof(V, color)}},
                sizeof(V), 0, 0);
  glBindVertexArray(0);
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

GlyphPipeline::~GlyphPipeline() {
  glDeleteTextures(1, &texture_);
  glDeleteVertexArrays(1, &vao_);
}

void GlyphPipeline::Upload(const frontend::FrameBatches& batches, const frontend::GlyphAtlas& atlas) {
  buffer_.Upload(batches.glyphs);
  if (atlas.Revision() == revision_) return;
  revision_ = atlas.Revision();
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (atlas.Width() != texture_width_ || atlas.Height() != texture_height_) {
    texture_width_ = atlas.Width();
    texture_height_ = atlas.Height();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, texture_width_, texture_height_, 0, GL_RED, GL_UNSIGNED_BYTE,
                 atlas.Pixels().data());
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, texture_width_, texture_height_, GL_RED, GL_UNSIGNED_BYTE,
                    atlas.Pixels().data());
  }
}

void GlyphPipeline::Draw(const FrameUniforms& u, std::size_t first, std::size_t count, GlStats& stats) {
  if (count == 0) return;
  u.ApplyTo(program_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glUniform1i(program_.Uniform("u_atlas"), 0);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, static_cast<GLint>(first), static_cast<GLsizei>(count));
  ++stats.draw_calls;
  stats.vertices += static_cast<long long>(count);
}

}  // namespace og::gl
