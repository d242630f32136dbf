/// CubicSpline3d: a smooth curve through given space points (Catmull–Rom), u from 0 to 1.
#pragma once
#include <vector>

#include "og/core/color.h"
#include "og/core/p3d.h"
#include "og/geo2d/fill.h"

namespace og {

class CubicSpline3d {
 public:
  // Throws og::Error for fewer than 2 points.
  CubicSpline3d& Def(const Color& col, const std::vector<P3d>& points);
  P3d CurvePoint(Real u) const;  // u in [0, 1] runs through the points in order
  int Size() const { return static_cast<int>(points_.size()); }
  const std::vector<P3d>& Points() const { return points_; }
  void Draw(ThinOrThick weight = THIN, int n = 200) const;

 private:
  Color color_ = Black;
  std::vector<P3d> points_;
};

}  // namespace og
