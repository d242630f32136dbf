#include "og/geo2d/l2d.h"

#include <string>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo2d/str_l2d.h"

namespace og {

L2d& L2d::Def(const Color& col, int n) {
  if (n < 0) throw Error("L2d::Def: the number of points must not be negative, got " + std::to_string(n));
  color_ = col;
  points_.assign(static_cast<std::size_t>(n), P2d());
  return *this;
}

L2d& L2d::Def(const Color& col, int n, const P2d points[]) {
  Def(col, n);
  for (int i = 0; i < n; ++i) points_[static_cast<std::size_t>(i)] = points[i];
  return *this;
}

L2d& L2d::Def(const Color& col, std::vector<P2d> points) {
  color_ = col;
  points_ = std::move(points);
  return *this;
}

void L2d::Check(int i) const {
  if (i < 1 || i > Size())
    throw Error("L2d: index " + std::to_string(i) + " is out of range 1.." + std::to_string(Size()));
}

P2d& L2d::operator[](int i) {
  Check(i);
  return points_[static_cast<std::size_t>(i - 1)];
}

const P2d& L2d::operator[](int i) const {
  Check(i);
  return points_[static_cast<std::size_t>(i - 1)];
}

L2d& L2d::Translate(const V2d& v) {
  for (auto& p : points_) p.Translate(v);
  return *this;
}

L2d& L2d::Rotate(const P2d& center, Real degrees) {
  for (auto& p : points_) p.Rotate(center, degrees);
  return *this;
}

L2d& L2d::Reflect(const StrL2d& line) {
  for (auto& p : points_) p.Reflect(line);
  return *this;
}

Real L2d::Length() const {
  Real sum = 0;
  for (std::size_t i = 1; i < points_.size(); ++i) sum += points_[i - 1].Distance(points_[i]);
  return sum;
}

void L2d::Draw(ThinOrThick weight) const { Draw(color_, weight); }

void L2d::Draw(const Color& col, ThinOrThick weight) const {
  Frame& frame = CurrentFrame();
  std::vector<P3d> points = frame.NewPoints(points_.size());
  for (const auto& p : points_) points.emplace_back(p);
  frame.AddPolyline(std::move(points), false, Style{col, static_cast<float>(weight)});  // gaps where not finite
}

}  // namespace og
