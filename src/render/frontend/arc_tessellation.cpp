#include "arc_tessellation.h"

#include <algorithm>
#include <cmath>

namespace og::frontend {

namespace {
constexpr int kMinSegments = 8;
constexpr int kMaxSegments = 65536;
}  // namespace

int ArcSegmentCount(Real sweep, Real radius_pixels, Real tolerance_pixels) {
  if (!std::isfinite(sweep)) return kMinSegments;
  const Real angle = std::min(std::abs(sweep), 2 * PI);
  if (!(radius_pixels > tolerance_pixels) || !std::isfinite(radius_pixels)) return kMinSegments;
  // A chord spanning angle θ deviates r (1 - cos(θ/2)) from the arc.
  const Real step = 2 * std::acos(1 - tolerance_pixels / radius_pixels);
  const Real n = std::ceil(angle / step);
  return static_cast<int>(std::clamp<Real>(n, kMinSegments, kMaxSegments));
}

void ArcPoints(const CircleArc& arc, int segments, std::vector<P3d>& points) {
  points.clear();
  const Real sweep = arc.IsFullCircle() ? 2 * PI : arc.sweep;
  const Real r = std::abs(arc.radius);
  for (int i = 0; i <= segments; ++i) {
    const Real t = arc.start + sweep * i / segments;
    points.emplace_back(arc.center.x + r * std::cos(t), arc.center.y + r * std::sin(t), 0.0);
  }
}

std::vector<P3d> ArcPoints(const CircleArc& arc, int segments) {
  std::vector<P3d> points;
  points.reserve(static_cast<std::size_t>(segments) + 1);
  ArcPoints(arc, segments, points);
  return points;
}

}  // namespace og::frontend
