// Loops of the vector writers' pixel points, for the tests that add up their areas.
#pragma once
#include <cstddef>
#include <span>

#include "../../src/render/vector/pixel_mapper.h"

namespace og::vector_tools {

// The loop's signed area in square pixels (the shoelace formula).
inline Real SignedArea(std::span<const vector::PixelPoint> loop) {
  Real twice = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const vector::PixelPoint &a = loop[i], &b = loop[(i + 1) % loop.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return twice / 2;
}

}  // namespace og::vector_tools
