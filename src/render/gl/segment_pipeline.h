// SegmentPipeline: draws line segments as instanced, antialiased screen-space capsules.
#pragma once
#include "../frontend/frame_batches.h"
#include "frame_uniforms.h"
#include "og/render/gl_renderer.h"
#include "shader_program.h"
#include "stream_buffer.h"

namespace og::gl {

class SegmentPipeline {
 public:
  // With `sample_mask` (GL_ARB_sample_shading) translucent lines blend once per sample even where
  // their segments overlap; see TranslucentWritesDepth().
  explicit SegmentPipeline(bool sample_mask);
  ~SegmentPipeline();
  SegmentPipeline(const SegmentPipeline&) = delete;
  SegmentPipeline& operator=(const SegmentPipeline&) = delete;

  void Upload(const frontend::FrameBatches& batches);
  // pass: 0 all of each line; in 3D 1 the cores, then 2 the rims, 3 the rims' depths (see the
  // fragment shader). split: 0 everything, 1 what lies behind the nearest translucent surface,
  // 2 what lies in front of it (the TranslucentDepth bound to its unit).
  void DrawOpaque(const FrameUniforms& u, GlStats& stats, int pass = 0, int split = 0);
  void DrawTranslucent(const FrameUniforms& u, std::size_t first, std::size_t count, GlStats& stats);
  // Whether layered translucent lines may write depth (and test with GL_LESS) without seams.
  bool TranslucentWritesDepth(int samples) const { return sample_mask_ && samples > 1; }

 private:
  void Draw(ShaderProgram& program, const FrameUniforms& u, std::size_t first, std::size_t count, GlStats& stats,
            int pass = 0, int split = 0);

  bool sample_mask_;
  ShaderProgram opaque_, translucent_;
  StreamBuffer buffer_;
  GLuint vao_ = 0;
  std::size_t opaque_count_ = 0;
};

}  // namespace og::gl
