/// ImplicitCurve2d: the curve F(x, y) = 0 in a rectangle, by contouring (marching squares on a
/// grid, each crossing refined on its cell edge).

#pragma once
#include <functional>
#include <vector>

#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/geo2d/fill.h"

namespace og {

class ImplicitCurve2d {
 public:
  // F on [x1, x2] × [y1, y2] sampled at nx × ny cells; throws og::Error for an empty rectangle
  // or fewer than 2 cells a side.
  ImplicitCurve2d& Def(const Color& col, std::function<Real(Real, Real)> F, Real x1, Real x2, Real y1, Real y2,
                       int nx = 200, int ny = 200);
  // The pieces of the curve: segments, each a pair of points on cell edges.
  const std::vector<std::pair<P2d, P2d>>& Segments() const { return segments_; }
  void Draw(ThinOrThick weight = THIN) const;

 private:
  Color color_ = Black;
  std::vector<std::pair<P2d, P2d>> segments_;
};

}  // namespace og
