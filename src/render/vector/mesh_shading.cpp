#include "mesh_shading.h"

#include <algorithm>
#include <cmath>

namespace og::vector {

namespace {

std::uint8_t Byte(float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); }

// The value in [low, high] as a 16-bit fraction of the range.
unsigned Coordinate(Real v, Real low, Real high) {
  return static_cast<unsigned>(std::lround(std::clamp((v - low) / (high - low), 0.0, 1.0) * 65535));
}

}  // namespace

MeshShading::MeshShading(std::span<const ShadedPiece> pieces, const Color* paper) {
  x0 = y0 = HUGE_VAL;
  x1 = y1 = -HUGE_VAL;
  for (const ShadedPiece& piece : pieces) {
    for (const PixelPoint& p : piece.corners) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    triangles += piece.corners.size() - 2;
  }
  if (!(x1 > x0)) x1 = x0 + 1;  // an empty or degenerate range: any will do
  if (!(y1 > y0)) y1 = y0 + 1;
  data.reserve(triangles * 3 * kVertexBytes);
  const auto vertex = [&](const PixelPoint& p, Color c) {
    if (paper && c.a < 1) {
      const float a = std::clamp(c.a, 0.0f, 1.0f);
      c = {c.r * a + paper->r * (1 - a), c.g * a + paper->g * (1 - a), c.b * a + paper->b * (1 - a)};
    }
    const unsigned x = Coordinate(p.x, x0, x1), y = Coordinate(p.y, y0, y1);
    const char bytes[kVertexBytes] = {0,
                                      static_cast<char>(x >> 8), static_cast<char>(x & 255),
                                      static_cast<char>(y >> 8), static_cast<char>(y & 255),
                                      static_cast<char>(Byte(c.r)), static_cast<char>(Byte(c.g)), static_cast<char>(Byte(c.b))};
    data.append(bytes, kVertexBytes);
  };
  for (const ShadedPiece& piece : pieces)
    for (std::size_t i = 1; i + 1 < piece.corners.size(); ++i) {
      vertex(piece.corners[0], piece.colors[0]);
      vertex(piece.corners[i], piece.colors[i]);
      vertex(piece.corners[i + 1], piece.colors[i + 1]);
    }
}

}  // namespace og::vector
