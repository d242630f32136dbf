#include "frame_uniforms.h"

#include "../frontend/uniforms.h"

namespace og::gl {

namespace {

void Store(const V3d& v, float (&out)[3]) {
  out[0] = static_cast<float>(v.x);
  out[1] = static_cast<float>(v.y);
  out[2] = static_cast<float>(v.z);
}

}  // namespace

// The values are those of the CPU pipelines (one definition), as floats in GL's layout.
FrameUniforms FrameUniforms::For(const Frame& frame, int width, int height, int samples) {
  const frontend::Uniforms v = frontend::Uniforms::For(frame, width, height, samples > 0 ? samples : 1);
  FrameUniforms u;
  for (int row = 0; row < 4; ++row)
    for (int column = 0; column < 4; ++column)
      u.world_to_clip[column * 4 + row] = static_cast<float>(v.world_to_clip.m[row][column]);  // row-major → column-major
  u.viewport[0] = static_cast<float>(width);
  u.viewport[1] = static_cast<float>(height);
  Store(v.eye, u.eye);
  Store(v.toward_eye, u.toward_eye);
  Store(v.light, u.light);
  u.ortho = v.ortho;
  u.clip_near = v.clip_near;
  u.samples = v.samples;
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
}

}  // namespace og::gl
