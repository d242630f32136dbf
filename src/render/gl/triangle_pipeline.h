// TrianglePipeline: draws filled areas (flat colour) and meshes (Lambert and specular shading).
#pragma once
#include "../frontend/frame_batches.h"
#include "frame_uniforms.h"
#include "og/render/gl_renderer.h"
#include "shader_program.h"
#include "stream_buffer.h"

namespace og::gl {

class TrianglePipeline {
 public:
  TrianglePipeline();
  ~TrianglePipeline();
  TrianglePipeline(const TrianglePipeline&) = delete;
  TrianglePipeline& operator=(const TrianglePipeline&) = delete;

  void Upload(const frontend::FrameBatches& batches);
  void DrawOpaque(const FrameUniforms& u, GlStats& stats);
  // The depth pass from the light: the opaque triangles that cast shadows, into the bound map.
  void DrawShadowCasters(const FrameUniforms& u, GlStats& stats);
  void DrawTranslucent(const FrameUniforms& u, std::size_t first, std::size_t count, GlStats& stats);
  // The same translucent triangles' depths only (their TranslucentDepth), with the same offset.
  void DrawTranslucentDepth(const FrameUniforms& u, std::size_t first, std::size_t count, GlStats& stats);

 private:
  void Draw(ShaderProgram& program, const FrameUniforms& u, std::size_t first, std::size_t count, GlStats& stats);

  // The lit triangles' program for the frame: with the shadow map's look-ups only when it casts shadows.
  ShaderProgram& Lit(const FrameUniforms& u) { return u.shadows ? shadow_program_ : program_; }

  ShaderProgram program_;         // without shadows
  ShaderProgram shadow_program_;  // with them
  ShaderProgram depth_program_;   // the translucent triangles' depths
  ShaderProgram caster_program_;  // the casters' depths from the light
  StreamBuffer buffer_;
  GLuint vao_ = 0;
  std::size_t opaque_count_ = 0;
  float polygon_offset_ = 0;  // FrameBatches::polygon_offset of the frame uploaded
};

}  // namespace og::gl
