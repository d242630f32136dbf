#include "color_bands.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace og::vector {

namespace {

// Cells smaller than this (square pixels) are the slivers a level line leaves where it passes a
// corner within rounding: left out (a millionth of a pixel; the seam stroke covers them).
constexpr Real kDustArea = 1e-6;

int LevelOf(Real level) { return std::clamp(static_cast<int>(std::floor(level + 0.5)), 0, 255); }

// Twice the signed area of the loop points[first…].
Real TwiceCellArea(const std::vector<PixelPoint>& points, std::size_t first) {
  Real twice = 0;
  const std::size_t n = points.size() - first;
  for (std::size_t i = 0; i < n; ++i) {
    const PixelPoint &a = points[first + i], &b = points[first + (i + 1) % n];
    twice += a.x * b.y - b.x * a.y;
  }
  return twice;
}

}  // namespace

Color ColorBands::ColorOf(std::uint32_t rgb) {
  return {static_cast<float>(rgb >> 16) / 255, static_cast<float>(rgb >> 8 & 255) / 255, static_cast<float>(rgb & 255) / 255};
}

void ColorBands::Clear() {
  points_.clear();
  cells_.clear();
}

int ColorBands::Levels(const ShadedPiece& piece) {
  int levels = 0;
  for (int k = 0; k < 3; ++k) {
    int lo = 255, hi = 0;
    for (const Color& c : piece.colors) {
      const int level = LevelOf(255.0 * (k == 0 ? c.r : k == 1 ? c.g : c.b));
      lo = std::min(lo, level), hi = std::max(hi, level);
    }
    levels = std::max(levels, hi - lo);
  }
  return levels;
}

int ColorBands::Primary(std::span<const ShadedPiece> pieces) {
  float low[3] = {1, 1, 1}, high[3] = {0, 0, 0};
  for (const ShadedPiece& piece : pieces)
    for (const Color& c : piece.colors) {
      const float v[3] = {c.r, c.g, c.b};
      for (int k = 0; k < 3; ++k) low[k] = std::min(low[k], v[k]), high[k] = std::max(high[k], v[k]);
    }
  int primary = 0;
  for (int k = 1; k < 3; ++k)
    if (high[k] - low[k] > high[primary] - low[primary]) primary = k;
  return primary;
}

void ColorBands::Split(const ShadedPiece& piece, int primary) {
  primary_ = primary;
  const auto vertex = [&](std::size_t i) {
    const Color& c = piece.colors[i];
    return Vertex{piece.corners[i].x, piece.corners[i].y, {255.0 * c.r, 255.0 * c.g, 255.0 * c.b}};
  };
  Polygon triangle(3);
  for (std::size_t i = 1; i + 1 < piece.corners.size(); ++i) {
    triangle[0] = vertex(0);
    triangle[1] = vertex(i);
    triangle[2] = vertex(i + 1);
    Cut(triangle, 0, {0, 0, 0}, 0);
  }
}

void ColorBands::Cut(const Polygon& polygon, unsigned fixed, std::array<int, 3> levels, int depth) {
  if (polygon.size() < 3) return;
  int lo[3], hi[3];
  Real middle[3];
  for (int k = 0; k < 3; ++k) {
    Real a = HUGE_VAL, b = -HUGE_VAL;
    for (const Vertex& v : polygon) a = std::min(a, v.level[k]), b = std::max(b, v.level[k]);
    lo[k] = LevelOf(a), hi[k] = LevelOf(b), middle[k] = (a + b) / 2;
  }
  if (!(fixed & 1u << primary_)) {
    Slice(polygon, primary_, lo[primary_], hi[primary_], fixed, levels, depth);
    return;
  }
  // Another free channel whose corners span more than one level, the widest first.
  int channel = -1;
  for (int k = 0; k < 3; ++k)
    if (!(fixed & 1u << k) && hi[k] - lo[k] >= 2 && (channel < 0 || hi[k] - lo[k] > hi[channel] - lo[channel])) channel = k;
  if (channel >= 0) {
    Slice(polygon, channel, lo[channel], hi[channel], fixed, levels, depth);
    return;
  }
  for (int k = 0; k < 3; ++k)
    if (!(fixed & 1u << k)) levels[k] = LevelOf(middle[k]);
  Emit(polygon, levels);
}

void ColorBands::Slice(const Polygon& polygon, int channel, int low, int high, unsigned fixed, std::array<int, 3> levels,
                       int depth) {
  fixed |= 1u << channel;
  // Slabs k − ½ ≤ 255 v < k + ½ sliced off from below, each cut further along the others.
  Polygon& below = below_[depth];
  Polygon& above = above_[depth];
  Polygon& rest = rest_[depth];
  rest.assign(polygon.begin(), polygon.end());
  for (int k = low; k < high && rest.size() >= 3; ++k) {
    const Real t = k + 0.5;
    below.clear();
    above.clear();
    for (std::size_t i = 0; i < rest.size(); ++i) {
      const Vertex &a = rest[i], &b = rest[(i + 1) % rest.size()];
      const bool a_below = a.level[channel] < t, b_below = b.level[channel] < t;
      (a_below ? below : above).push_back(a);
      if (a_below == b_below) continue;
      // From the end that comes first by (x, y), so that both sides of a shared edge agree.
      const bool swap = b.x < a.x || (b.x == a.x && b.y < a.y);
      const Vertex &p = swap ? b : a, &q = swap ? a : b;
      const Real s = (t - p.level[channel]) / (q.level[channel] - p.level[channel]);
      Vertex cut{p.x + s * (q.x - p.x), p.y + s * (q.y - p.y), {}};
      for (int c = 0; c < 3; ++c) cut.level[c] = p.level[c] + s * (q.level[c] - p.level[c]);
      cut.level[channel] = t;
      below.push_back(cut);
      above.push_back(cut);
    }
    levels[channel] = k;
    Cut(below, fixed, levels, depth + 1);  // which uses the next depth's buffers
    std::swap(rest, above);
  }
  levels[channel] = high;
  Cut(rest, fixed, levels, depth + 1);
}

void ColorBands::Emit(const Polygon& polygon, const std::array<int, 3>& levels) {
  const std::size_t first = points_.size();
  for (const Vertex& v : polygon) points_.push_back({v.x, v.y});
  const Real twice = TwiceCellArea(points_, first);
  if (!(std::abs(twice) >= 2 * kDustArea)) {
    points_.resize(first);
    return;
  }
  // Counter-clockwise on the page (y down: negative signed area in these coordinates).
  if (twice > 0) std::reverse(points_.begin() + static_cast<std::ptrdiff_t>(first), points_.end());
  const auto rgb = static_cast<std::uint32_t>(levels[0] << 16 | levels[1] << 8 | levels[2]);
  cells_.push_back({rgb, {static_cast<std::uint32_t>(first), static_cast<std::uint32_t>(polygon.size())}});
}

}  // namespace og::vector
