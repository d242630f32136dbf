#include "og/geo2d/o2d.h"

#include <string>

#include "og/core/error.h"
#include "og/draw/frame.h"

namespace og {

O2d::O2d(const O2d& other) : color_(other.color_), points_(other.points_) { pPoints = points_.data(); }

O2d& O2d::operator=(const O2d& other) {
  color_ = other.color_;
  points_ = other.points_;
  pPoints = points_.data();
  return *this;
}

O2d& O2d::Def(const Color& col, int n) {
  if (n < 0) throw Error("O2d::Def: the number of points must not be negative, got " + std::to_string(n));
  color_ = col;
  points_.assign(static_cast<std::size_t>(n), P2d());
  pPoints = points_.data();
  return *this;
}

const P2d& O2d::GetPoint(int i) const {
  if (i < 0 || i >= Size())
    throw Error("O2d::GetPoint: index " + std::to_string(i) + " is out of range 0.." + std::to_string(Size() - 1));
  return points_[static_cast<std::size_t>(i)];
}

void O2d::Translate(const V2d& v) {
  for (auto& p : points_) p.Translate(v);
}

void O2d::Rotate(const P2d& center, Real degrees) {
  for (auto& p : points_) p.Rotate(center, degrees);
}

void O2d::Draw(const Color& col, ThinOrThick weight) const {
  Frame& frame = CurrentFrame();
  std::vector<P3d> points = frame.NewPoints(points_.size());
  for (const auto& p : points_) points.emplace_back(p);
  frame.AddPolyline(std::move(points), false, Style{col, static_cast<float>(weight)});  // gaps where not finite
}

}  // namespace og
