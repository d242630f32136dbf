// Uniforms: the per-frame values every pipeline reads (transform, viewport, camera, light), one
// definition for all backends — the CPU stages use them directly, the GL shaders as floats
// (gl::FrameUniforms).
#pragma once
#include "og/core/mat4.h"
#include "og/draw/frame.h"
#include "shadow_view.h"

namespace og::frontend {

struct Uniforms {
  Mat4 world_to_clip;
  double viewport[2] = {1, 1};
  V3d eye, toward_eye, light;
  bool ortho = true;
  bool clip_near = false;
  int samples = 1;
  bool central_light = false;  // the light comes from light_point, not along `light`
  V3d light_point;
  ShadowView shadow;           // on only when the frame casts shadows and `batches` were given

  static Uniforms For(const Frame& frame, int width, int height, int samples, const FrameBatches* batches = nullptr);

  // The shaders' TowardLight: the unit direction from p to the light.
  V3d TowardLight(const V3d& p) const {
    if (!central_light) return light;
    const V3d d = light_point - p;
    const Real length = d.Length();
    return length > 0 ? d / length : light;
  }

  // The shaders' TowardEye: the unit direction from p to the viewer.
  V3d TowardEye(const V3d& p) const {
    if (ortho) return toward_eye;
    const V3d d = eye - p;
    const Real length = d.Length();
    return length > 0 ? d / length : toward_eye;
  }
};

}  // namespace og::frontend
