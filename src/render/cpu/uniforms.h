// Uniforms: the per-frame values every pipeline reads — the CPU ones directly, the GL shaders as
// floats (gl::FrameUniforms) — with the shaders' small helper functions.
#pragma once
#include <cmath>

#include "og/core/mat4.h"
#include "og/draw/frame.h"

namespace og::cpu {

struct Uniforms {
  Mat4 world_to_clip;
  double viewport[2] = {1, 1};
  V3d eye, toward_eye, light;
  bool ortho = true;
  bool clip_near = false;
  int samples = 1;

  static Uniforms For(const Frame& frame, int width, int height, int samples);

  // The shaders' TowardEye: the unit direction from p to the viewer.
  V3d TowardEye(const V3d& p) const {
    if (ortho) return toward_eye;
    const V3d d = eye - p;
    const Real length = d.Length();
    return length > 0 ? d / length : toward_eye;
  }
};

// The shaders' LayerDepth: an item's place in the frame, or true depth squeezed into [0, 1].
inline double LayerDepth(double ndc_z, double layer) { return layer > 1.5 ? 0.5 * (ndc_z + 1.0) : layer; }

// The clip-space z the vertex shaders write: LayerDepth( z / w, layer ) · w, without dividing.
inline double LayerClipZ(double z, double w, float layer) { return layer > 1.5f ? 0.5 * (z + w) : layer * w; }

inline V3d ToV3d(const float (&f)[3]) { return V3d(f[0], f[1], f[2]); }

// Colour bytes as the shaders see them.
inline float Unorm(std::uint8_t c) { return static_cast<float>(c) / 255.0f; }

}  // namespace og::cpu
