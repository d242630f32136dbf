// ShadowMap: the CPU twin of gl::ShadowMap and of the shadow shaders — the light's picture of
// linear depths, rasterised at texel centres as GL does (corners snapped to 1/256 texel, the
// top-left rule, perspective-correct depth), and the shadow test of kShadowLookup, in floats.
#pragma once
#include <memory>
#include <vector>

#include "../frontend/frame_batches.h"
#include "../frontend/uniforms.h"

namespace og::cpu {

class ShadowMap {
 public:
  // The depth pass over the opaque triangles that cast shadows; nothing when shadows are off.
  static std::shared_ptr<const ShadowMap> Render(const std::vector<frontend::TriangleVertex>& triangles,
                                                 const frontend::Uniforms& u);

  // How much of the light reaches the point p with unit normal n and unit direction l toward the
  // light: the fraction of the (2·kFilter + 1)² texels around it that do not lie in front of it.
  float LitFraction(const float (&p)[3], const float (&n)[3], const float (&l)[3]) const;

  float Depth(int i, int j) const { return depth_[static_cast<std::size_t>(j) * size_ + i]; }

 private:
  void Fill(const frontend::TriangleVertex* const (&corners)[3]);

  int size_ = 0;
  bool central_ = false;
  float world_to_light_[4][4];
  float origin_[3], forward_[3], depth_scale_ = 1, depth_offset_ = 0, texel_ = 0;
  std::vector<float> depth_;
};

}  // namespace og::cpu
