// ClipPolygon: a triangle in clip space cut by the planes GL clips against — the near plane as a
// user clip distance, the depth range −w ≤ z ≤ w, and a guard band of four times the view in x and
// y (far enough that no visible pixel changes, near enough that pixel coordinates stay small).
#pragma once
#include <array>

namespace og::cpu {

inline constexpr int kMaxAttributes = 10;

// A vertex after the vertex stage: its clip-space position, gl_ClipDistance[0], and attributes
// that are interpolated across the triangle.
struct ClipVertex {
  double c[4] = {0, 0, 0, 1};
  double clip_distance = 1;
  float attr[kMaxAttributes] = {};
};

// At most 3 + 7 corners: each plane adds at most one.
struct ClipPolygon {
  std::array<ClipVertex, 10> corners;
  int count = 0;
};

// Clips a triangle; `use_clip_distance` as GL_CLIP_DISTANCE0. The result may be empty.
ClipPolygon Clip(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, bool use_clip_distance);

}  // namespace og::cpu
