#include "og/geo3d/path_curve3d.h"

#include <cmath>
#include <string>

#include "og/core/error.h"
#include "og/draw/frame.h"

namespace og {

PathCurve3d& PathCurve3d::Def(const Color& col, int capacity) {
  if (capacity < 2) throw Error("PathCurve3d::Def: room for at least 2 points is needed, got " + std::to_string(capacity));
  color_ = col;
  capacity_ = capacity;
  points_.clear();
  points_.reserve(static_cast<std::size_t>(capacity));
  return *this;
}

void PathCurve3d::AddPoint(const P3d& p, Real min_dist) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    throw Error("PathCurve3d::AddPoint: the point is not finite");
  if (!points_.empty() && points_.back().Distance(p) < min_dist) return;
  if (static_cast<int>(points_.size()) >= capacity_) points_.erase(points_.begin());
  points_.push_back(p);
}

void PathCurve3d::Draw(ThinOrThick weight, Real offset, int /*n*/) const {
  if (points_.size() < 2) return;
  Style style{color_, static_cast<float>(weight)};
  style.offset = static_cast<float>(offset);
  CurrentFrame().AddPolyline(points_, false, style);
}

}  // namespace og
