// TriangleStage: the CPU twin of the triangle pipeline — filled 2D areas and lit meshes
// (ambient, diffuse, and the specular term of REFLECTING surfaces, two-sided; darkened where the
// shadow map says the light does not reach).
#pragma once
#include <cstddef>
#include <vector>

#include "../frontend/frame_batches.h"
#include "../frontend/uniforms.h"
#include "rasteriser.h"
#include "shader_math.h"
#include "shadow_map.h"

namespace og::cpu {

class TriangleStage {
 public:
  // The draw call of vertices [first, first + count) of `vertices`, three a triangle.
  static std::unique_ptr<DrawCommand> Prepare(const std::vector<frontend::TriangleVertex>& vertices, std::size_t first,
                                              std::size_t count, const frontend::Uniforms& u, const BandLayout& layout,
                                              const MergeState& state, std::shared_ptr<const ShadowMap> shadow = nullptr);
};

}  // namespace og::cpu
