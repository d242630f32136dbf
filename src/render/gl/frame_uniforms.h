// FrameUniforms: the per-frame values every shader reads (transform, viewport, camera, light).
#pragma once
#include "../frontend/frame_batches.h"
#include "og/draw/frame.h"
#include "shader_program.h"

namespace og::gl {

struct FrameUniforms {
  float world_to_clip[16];  // column-major, as GL expects
  float viewport[2];
  float eye[3];
  float toward_eye[3];
  float light[3];
  bool ortho = true;
  bool clip_near = false;
  int samples = 1;
  bool central_light = false;
  float light_point[3];
  // The shadow map's view (frontend::ShadowView as floats); shadows only when `shadows`.
  bool shadows = false;
  float world_to_light[16];
  float light_origin[3], light_forward[3];
  float light_depth[2];  // scale, offset
  float light_texel = 0;
  int shadow_size = 0;

  // With `batches`, the shadow map's view too (frames that cast shadows).
  static FrameUniforms For(const Frame& frame, int width, int height, int samples,
                           const frontend::FrameBatches* batches = nullptr);
  void ApplyTo(ShaderProgram& program) const;
  void ApplyShadowTo(ShaderProgram& program) const;  // the shadow map's uniforms only

  static constexpr int kShadowMapUnit = 1;  // the texture unit of the shadow map
  static constexpr int kTranslucentDepthUnit = 2;  // of the translucent surfaces' depth (TranslucentDepth)
};

}  // namespace og::gl
