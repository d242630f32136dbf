#include "uniforms.h"

#include <cmath>

namespace og::frontend {

namespace {

// A unit vector, or `fallback` for the zero vector (or garbage), as GlRenderer's uniforms.
V3d UnitOr(const V3d& v, const V3d& fallback) {
  const Real length = v.Length();
  return length > 0 && std::isfinite(length) ? v / length : fallback;
}

}  // namespace

Uniforms Uniforms::For(const Frame& frame, int width, int height, int samples, const FrameBatches* batches) {
  Uniforms u;
  u.world_to_clip = frame.view.WorldToClip(width, height);
  u.viewport[0] = width;
  u.viewport[1] = height;
  const Camera& camera = frame.view.camera;
  const bool is_2d = frame.view.Is2d();
  u.eye = is_2d ? V3d(0, 0, 0) : camera.eye.ToVector();
  u.toward_eye = is_2d ? V3d(0, 0, 1) : UnitOr(camera.eye - camera.target, V3d(0, 0, 1));
  u.light = UnitOr(frame.light, V3d(0, 0, 1));
  u.ortho = is_2d || camera.ortho;
  u.clip_near = !is_2d;
  u.samples = samples;
  u.central_light = !is_2d && frame.central_light;
  u.light_point = frame.light_point.ToVector();
  if (batches) u.shadow = ShadowView::For(frame, *batches);
  return u;
}

}  // namespace og::frontend
