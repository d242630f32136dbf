/// PathCurve3d: the path of a moving point in space — points added one by one, at most n kept.
#pragma once
#include <vector>

#include "og/core/color.h"
#include "og/core/p3d.h"
#include "og/geo2d/fill.h"
#include "og/geo3d/drawing3d.h"  // STD_OFFSET

namespace og {

class PathCurve3d {
 public:
  // Room for `capacity` points (at least 2; og::Error otherwise); when full, the oldest goes.
  PathCurve3d& Def(const Color& col, int capacity);
  // Appends p unless it is closer than min_dist to the last point; non-finite points are refused
  // (og::Error), so that nothing undefined reaches a renderer.
  void AddPoint(const P3d& p, Real min_dist = 0);
  int Size() const { return static_cast<int>(points_.size()); }
  const std::vector<P3d>& Points() const { return points_; }
  // The polyline; `offset` moves it toward the eye (world units), as the handbook's STD_OFFSET.
  // `n` (the handbook's number of points between redraws) is accepted for compatibility.
  void Draw(ThinOrThick weight, Real offset = 0, int n = 0) const;

 private:
  Color color_ = Black;
  int capacity_ = 1000;
  std::vector<P3d> points_;
};

}  // namespace og
