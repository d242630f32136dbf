#include "mesh_shading.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace og::vector {

namespace {

std::uint8_t Byte(float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); }

// The value in [low, high] as a 16-bit fraction of the range.
unsigned Coordinate(Real v, Real low, Real high) {
  return static_cast<unsigned>(std::lround(std::clamp((v - low) / (high - low), 0.0, 1.0) * 65535));
}

}  // namespace

MeshShading::MeshShading(std::span<const ShadedPiece> pieces, const Color* paper, Real grow) {
  x0 = y0 = HUGE_VAL;
  x1 = y1 = -HUGE_VAL;
  for (const ShadedPiece& piece : pieces) {
    for (const PixelPoint& p : piece.corners) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    triangles += piece.corners.size() - 2;
  }
  if (grow > 0) x0 -= 2 * grow, y0 -= 2 * grow, x1 += 2 * grow, y1 += 2 * grow;  // see below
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
  const auto triangle = [&](std::array<PixelPoint, 3> p, std::array<Color, 3> c) {
    if (grow > 0) {
      // Scaled about the centre by 1 + s: the corner nearest to it moves by `grow`, and none by
      // more than twice that (a sliver grows less); a colour is extrapolated by the same factor,
      // which keeps the linear shading as it was.
      const PixelPoint m{(p[0].x + p[1].x + p[2].x) / 3, (p[0].y + p[1].y + p[2].y) / 3};
      const Color cm{(c[0].r + c[1].r + c[2].r) / 3, (c[0].g + c[1].g + c[2].g) / 3, (c[0].b + c[1].b + c[2].b) / 3, c[0].a};
      Real nearest = HUGE_VAL, farthest = 0;
      for (const PixelPoint& q : p) {
        const Real r = std::hypot(q.x - m.x, q.y - m.y);
        nearest = std::min(nearest, r), farthest = std::max(farthest, r);
      }
      if (nearest > 0) {
        const Real s = std::min(grow / nearest, 2 * grow / farthest);
        const auto f = static_cast<float>(s);
        for (int k = 0; k < 3; ++k) {
          p[k] = {p[k].x + (p[k].x - m.x) * s, p[k].y + (p[k].y - m.y) * s};
          c[k] = {c[k].r + (c[k].r - cm.r) * f, c[k].g + (c[k].g - cm.g) * f, c[k].b + (c[k].b - cm.b) * f, c[k].a};
        }
      }
    }
    for (int k = 0; k < 3; ++k) vertex(p[k], c[k]);
  };
  for (const ShadedPiece& piece : pieces)
    for (std::size_t i = 1; i + 1 < piece.corners.size(); ++i)
      triangle({piece.corners[0], piece.corners[i], piece.corners[i + 1]}, {piece.colors[0], piece.colors[i], piece.colors[i + 1]});
}

}  // namespace og::vector
