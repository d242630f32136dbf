// GlyphPipeline: draws text as textured quads from the glyph atlas, which it keeps on the GPU.
#pragma once
#include <cstdint>

#include "../frontend/frame_batches.h"
#include "../frontend/glyph_atlas.h"
#include "frame_uniforms.h"
#include "og/render/gl_renderer.h"
#include "shader_program.h"
#include "stream_buffer.h"

namespace og::gl {

class GlyphPipeline {
 public:
  GlyphPipeline();
  ~GlyphPipeline();
  GlyphPipeline(const GlyphPipeline&) = delete;
  GlyphPipeline& operator=(const GlyphPipeline&) = delete;

  // Uploads the glyph quads, and the atlas image when it changed since the last upload.
  void Upload(const frontend::FrameBatches& batches, const frontend::GlyphAtlas& atlas);
  void Draw(const FrameUniforms& u, std::size_t first, std::size_t count, GlStats& stats);

 private:
  ShaderProgram program_;
  StreamBuffer buffer_;
  GLuint vao_ = 0, texture_ = 0;
  int texture_width_ = 0, texture_height_ = 0;
  std::uint64_t revision_ = 0;
};

}  // namespace og::gl
