#include "frame_uniforms.h"

#include "../frontend/uniforms.h"

namespace og::gl {

namespace {

void Store(const V3d& v, float (&out)[3]) {
  out[0] = static_cast<float>(v.x);
  out[1] = static_cast<float>(v.y);
  out[2] = static_cast<float>(v.z);
}

void Store(const Mat4& m, float (&out)[16]) {
  for (int row = 0; row < 4; ++row)
    for (int column = 0; column < 4; ++column)
      out[column * 4 + row] = static_cast<float>(m.m[row][column]);  // row-major → column-major
}

}  // namespace

// The values are those of the CPU pipelines (one definition), as floats in GL's layout.
FrameUniforms FrameUniforms::For(const Frame& frame, int width, int height, int samples,
                                 const frontend::FrameBatches* batches) {
  const frontend::Uniforms v = frontend::Uniforms::For(frame, width, height, samples > 0 ? samples : 1, batches);
  FrameUniforms u;
  Store(v.world_to_clip, u.world_to_clip);
  u.viewport[0] = static_cast<float>(width);
  u.viewport[1] = static_cast<float>(height);
  Store(v.eye, u.eye);
  Store(v.toward_eye, u.toward_eye);
  Store(v.light, u.light);
  u.ortho = v.ortho;
  u.clip_near = v.clip_near;
  u.samples = v.samples;
  u.central_light = v.central_light;
  Store(v.light_point, u.light_point);
  const frontend::ShadowView& s = v.shadow;
  u.shadows = s.on;
  Store(s.world_to_light, u.world_to_light);
  Store(s.origin, u.light_origin);
  Store(s.forward, u.light_forward);
  u.light_depth[0] = static_cast<float>(s.depth_scale);
  u.light_depth[1] = static_cast<float>(s.depth_offset);
  u.light_texel = static_cast<float>(s.texel);
  u.shadow_size = s.size;
  return u;
}
void FrameUniforms::ApplyTo(ShaderProgram& program) const {
  program.Use();
  glUniformMatrix4fv(program.Uniform("u_world_to_clip"), 1, GL_FALSE, world_to_clip);
  glUniform2fv(program.Uniform("u_viewport"), 1, viewport);
  glUniform3fv(program.Uniform("u_eye"), 1, eye);
  glUniform3fv(program.Uniform("u_toward_eye"), 1, toward_eye);
  glUniform3fv(program.Uniform("u_light"), 1, light);
  glUniform1i(program.Uniform("u_ortho"), ortho);
  glUniform1i(program.Uniform("u_clip_near"), clip_near);
  glUniform1i(program.Uniform("u_samples"), samples);
  glUniform1i(program.Uniform("u_central_light"), central_light);
  glUniform3fv(program.Uniform("u_light_point"), 1, light_point);
  ApplyShadowTo(program);
}

void FrameUniforms::ApplyShadowTo(ShaderProgram& program) const {
  program.Use();
  glUniform1i(program.Uniform("u_shadows"), shadows);
  glUniformMatrix4fv(program.Uniform("u_world_to_light"), 1, GL_FALSE, world_to_light);
  glUniform3fv(program.Uniform("u_light_origin"), 1, light_origin);
  glUniform3fv(program.Uniform("u_light_forward"), 1, light_forward);
  glUniform2fv(program.Uniform("u_light_depth"), 1, light_depth);
  glUniform1f(program.Uniform("u_light_texel"), light_texel);
  glUniform1i(program.Uniform("u_shadow_size"), shadow_size);
  glUniform1i(program.Uniform("u_shadow_map"), kShadowMapUnit);
}

}  // namespace og::gl
