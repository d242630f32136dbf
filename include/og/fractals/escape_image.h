// EscapeImage: per-pixel escape-time counts of a fractal, and their colouring to RGBA8.
#pragma once
#include <cstdint>
#include <vector>

namespace og {

/// counts[j * width + i] is pixel (i, j); row 0 is the top row.
struct EscapeImage {
  int width = 0, height = 0;
  std::vector<std::uint16_t> counts;
};

// RGBA8 pixels (4 · width · height bytes, top row first, opaque): a smooth palette from deep blue
// through white and gold for escaping points, black for points inside (count == max_iterations).
std::vector<std::uint8_t> EscapeImageRgba(const EscapeImage& image, int max_iterations);

}  // namespace og
