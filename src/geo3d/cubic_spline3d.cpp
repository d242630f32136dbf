#include "og/geo3d/cubic_spline3d.h"

#include <algorithm>
#include <cmath>

#include "og/core/error.h"
#include "og/draw/frame.h"

namespace og {

CubicSpline3d& CubicSpline3d::Def(const Color& col, const std::vector<P3d>& points) {
  if (points.size() < 2) throw Error("CubicSpline3d::Def: at least 2 points are needed");
  color_ = col;
  points_ = points;
  return *this;
}

P3d CubicSpline3d::CurvePoint(Real u) const {
  const std::size_t n = points_.size();
  if (n < 2) throw Error("CubicSpline3d: the curve has no points (Def it with at least 2)");
  const Real s = std::clamp(u, Real(0), Real(1)) * static_cast<Real>(n - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(s), n - 2);
  const Real t = s - static_cast<Real>(i);
  // Catmull–Rom through p1, p2 with the neighbours p0, p3 (mirrored at the ends)
  const P3d& p1 = points_[i];
  const P3d& p2 = points_[i + 1];
  const P3d p0 = i > 0 ? points_[i - 1] : p1 + (p1 - p2);
  const P3d p3 = i + 2 < n ? points_[i + 2] : p2 + (p2 - p1);
  const Real t2 = t * t, t3 = t2 * t;
  const V3d r = 0.5 * ((2 * p1.ToVector()) + (p2 - p0) * t + (2 * p0.ToVector() - 5 * p1.ToVector() + 4 * p2.ToVector() - p3.ToVector()) * t2 +
                       (3 * p1.ToVector() - p0.ToVector() - 3 * p2.ToVector() + p3.ToVector()) * t3);
  return P3d(r);
}

void CubicSpline3d::Draw(ThinOrThick weight, int n) const {
  std::vector<P3d> points;
  for (int i = 0; i <= n; ++i) points.push_back(CurvePoint(static_cast<Real>(i) / n));
  CurrentFrame().AddPolyline(std::move(points), false, Style{color_, static_cast<float>(weight)});
}

}  // namespace og
