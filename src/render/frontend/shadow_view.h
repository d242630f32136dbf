// ShadowView: how the light sees the frame, for shadow mapping — one definition for every raster
// backend. The map is a square of linear depths (0 at the light's side of the scene, 1 beyond)
// drawn from the light: an orthographic view along a parallel light, a perspective from a central
// one, fitted to the bounding sphere of the triangles that cast shadows (opaque, lit, depth
// tested). A fragment is lit where its depth, less a slope-scaled bias, is not behind the map's.
#pragma once
#include "frame_batches.h"
#include "og/core/mat4.h"

namespace og::frontend {

struct ShadowView {
  bool on = false;
  bool central = false;
  Mat4 world_to_light;  // world → the light's clip space (the map spans x, y ∈ [−1, 1])
  V3d origin;           // the light point (central) or the centre of the scene (parallel)
  V3d forward;          // the light's viewing direction, unit
  Real depth_offset = 0, depth_scale = 1;  // linear depth = forward · (p − origin) · scale + offset
  Real texel = 0;       // a texel's size in world units: at unit distance (central) or anywhere (parallel)
  int size = 0;         // texels a side

  static constexpr int kSize = 1024;
  static constexpr int kFilter = 1;  // percentage-closer filtering over (2·kFilter + 1)² texels

  // Shadows only for a 3D frame that asks for them and has triangles to cast them.
  static ShadowView For(const Frame& frame, const FrameBatches& batches);
  // Whether a triangle (its last corner's flat values, as the pipelines read them) casts a shadow.
  static bool Casts(const TriangleVertex& last_corner) { return last_corner.shading > 0.5f && last_corner.layer > 1.5f; }

  Real LinearDepth(const V3d& p) const { return forward * (p - origin) * depth_scale + depth_offset; }
};

}  // namespace og::frontend
