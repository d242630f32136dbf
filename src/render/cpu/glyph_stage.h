// GlyphStage: the CPU twin of the text pipeline — glyph quads placed in pixels, their coverage
// read from the glyph atlas with bilinear filtering, always blended.
#pragma once
#include <cstddef>
#include <vector>

#include "../gl/frame_batches.h"
#include "../gl/glyph_atlas.h"
#include "rasteriser.h"
#include "uniforms.h"

namespace og::cpu {

class GlyphStage {
 public:
  // The draw call of glyph vertices [first, first + count), six a glyph.
  static std::unique_ptr<DrawCommand> Prepare(const std::vector<gl::GlyphVertex>& vertices, std::size_t first,
                                              std::size_t count, const gl::GlyphAtlas& atlas, const Uniforms& u,
                                              const BandLayout& layout, const MergeState& state);
};

}  // namespace og::cpu
