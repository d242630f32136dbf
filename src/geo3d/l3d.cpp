#include "og/geo3d/l3d.h"

#include <cmath>
#include <string>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/drawing3d.h"
#include "og/geo3d/rot_matrix.h"
#include "og/geo3d/str_l3d.h"

namespace og {

L3d& L3d::Def(const Color& col, int n) {
  if (n < 0) throw Error("L3d::Def: the number of points must not be negative, got " + std::to_string(n));
  color_ = col;
  points_.assign(static_cast<std::size_t>(n), P3d());
  return *this;
}

L3d& L3d::Def(const Color& col, int n, const P3d points[]) {
  Def(col, n);
  for (int i = 0; i < n; ++i) points_[static_cast<std::size_t>(i)] = points[i];
  return *this;
}

L3d& L3d::Def(const Color& col, std::vector<P3d> points) {
  color_ = col;
  points_ = std::move(points);
  return *this;
}

void L3d::Check(int i) const {
  if (i < 1 || i > Size())
    throw Error("L3d: index " + std::to_string(i) + " is out of range 1.." + std::to_string(Size()));
}

P3d& L3d::operator[](int i) {
  Check(i);
  return points_[static_cast<std::size_t>(i - 1)];
}

const P3d& L3d::operator[](int i) const {
  Check(i);
  return points_[static_cast<std::size_t>(i - 1)];
}

L3d& L3d::Translate(const V3d& v) {
  for (auto& p : points_) p.Translate(v);
  return *this;
}

L3d& L3d::Rotate(const StrL3d& axis, Real degrees) {
  for (auto& p : points_) p = Rotated(p, axis, degrees);
  return *this;
}

L3d& L3d::MatrixMult(const RotMatrix& m) {
  for (auto& p : points_) p = m * p;
  return *this;
}

Real L3d::Length() const {
  Real sum = 0;
  for (std::size_t i = 1; i < points_.size(); ++i) sum += (points_[i] - points_[i - 1]).Length();
  return sum;
}

void L3d::Draw(ThinOrThick weight, Real offset) const { Draw(color_, weight, offset); }

void L3d::Draw(const Color& col, ThinOrThick weight, Real offset) const {
  Style style{col, static_cast<float>(weight)};
  style.offset = static_cast<float>(offset < 0 ? DefaultOffset() : offset);
  std::vector<P3d> run = CurrentFrame().NewPoints(points_.size());
  auto flush = [&] {
    if (!run.empty()) CurrentFrame().AddPolyline(std::move(run), false, style);
    run.clear();
  };
  for (const auto& p : points_) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      run.emplace_back(p);
    } else {
      flush();
    }
  }
  flush();
}

}  // namespace og
