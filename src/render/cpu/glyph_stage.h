// GlyphStage: the CPU twin of the text pipeline — glyph quads placed in pixels, their coverage
// read from the glyph atlas with bilinear filtering, always blended.
#pragma once
#include <cstddef>
#include <vector>

#include "../frontend/frame_batches.h"
#include "../frontend/glyph_atlas.h"
#include "../frontend/uniforms.h"
#include "rasteriser.h"
#include "shader_math.h"

namespace og::cpu {

class GlyphStage {
 public:
  // The draw call of glyph vertices [first, first + count), six a glyph.
  static std::unique_ptr<DrawCommand> Prepare(const std::vector<frontend::GlyphVertex>& vertices, std::size_t first,
                                              std::size_t count, const frontend::GlyphAtlas& atlas, const frontend::Uniforms& u,
                                              const BandLayout& layout, const MergeState& state);
};

}  // namespace og::cpu
