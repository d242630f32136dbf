// SegmentStage: the CPU twin of the segment pipeline — every segment a screen-space quad around a
// capsule with round caps, cut where it meets its neighbours at gentle joints, its coverage an
// antialiased distance at the pixel centre.
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "../frontend/frame_batches.h"
#include "../frontend/uniforms.h"
#include "rasteriser.h"
#include "shader_math.h"

namespace og::cpu {

class SegmentStage {
 public:
  // Which fragments a draw call keeps, as the shader's u_coverage_pass and OG_TRANSLUCENT: all
  // (2D), the cores of opaque 3D lines (the pixels they cover wholly), their rims (antialiased),
  // the rims covered by half or more (for their depths), or translucent lines (coverage as a
  // sample mask when there are several samples).
  enum class Mode { All, Cores, Rims, RimDepths, Translucent };

  // The segment's ends in window pixels and its flat values: the vertex shader's outputs.
  struct Capsule {
    double ax, ay, bx, by;
    double half_width;
    float rgba[4];
    // SegmentInstance's cuts through a and b; an end that is not cut has the normal (0, 0).
    double cut0[2], cut1[2];
    bool cut_a, cut_b;
  };

  // The quads of segments [first, first + count), to be drawn by one or more Commands.
  struct Prepared {
    std::shared_ptr<const Geometry> geometry;
    std::shared_ptr<const std::vector<Capsule>> capsules;
  };
  static Prepared Prepare(const std::vector<frontend::SegmentInstance>& segments, std::size_t first, std::size_t count,
                          const frontend::Uniforms& u, const BandLayout& layout);
  static std::unique_ptr<DrawCommand> Command(const Prepared& prepared, Mode mode, int samples, const MergeState& state);
};

}  // namespace og::cpu
