// ImageStage: the CPU twin of the image pipeline — a pixel image as a textured quad: nearest
// texels when enlarged (or at 1:1), trilinear from box-filtered mipmaps when reduced,
// premultiplied colours for images with transparent pixels.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "../frontend/frame_batches.h"
#include "../frontend/uniforms.h"
#include "rasteriser.h"
#include "shader_math.h"

namespace og::cpu {

class ImageStage {
 public:
  // Prepares the textures of this frame's images (kept from the last frame when unchanged).
  void Prepare(const frontend::FrameBatches& batches);
  // The draw call of quads [first, first + count); the textures must stay until it is drawn.
  // Makes the mipmaps of a reduced image the first time they are needed.
  std::unique_ptr<DrawCommand> Prepare(const std::vector<frontend::ImageQuad>& quads, std::size_t first, std::size_t count,
                                       const frontend::Uniforms& u, const BandLayout& layout, const MergeState& state);

  // One image with its mipmap levels, RGBA bytes (premultiplied where the image has transparency).
  struct Texture {
    std::shared_ptr<const std::vector<std::uint8_t>> source;  // keeps the key's address unique
    std::vector<std::vector<std::uint8_t>> levels;  // level 0 empty when it is the source itself
    std::vector<int> widths, heights;
    std::uint64_t frame = 0;
  };

 private:
  std::unordered_map<const void*, Texture> textures_;
  std::uint64_t frame_ = 0;
};

}  // namespace og::cpu
