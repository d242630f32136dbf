/// Plane: a plane in space, n·X = d with a unit normal n.
#pragma once
#include <optional>

#include "og/core/p3d.h"
#include "og/geo3d/str_l3d.h"

namespace og {

class Plane {
 public:
  Plane() = default;
  Plane(const P3d& a, const P3d& b, const P3d& c) { Def(a, b, c); }
  Plane(const P3d& p, const V3d& normal) { Def(p, normal); }
  // Throws og::Error when the points are collinear or the normal is zero.
  Plane& Def(const P3d& a, const P3d& b, const P3d& c);
  Plane& Def(const P3d& p, const V3d& normal);

  const V3d& GetNormal() const { return n_; }
  P3d GetPoint() const { return P3d(d_ * n_); }
  Real OrientedDistance(const P3d& p) const { return n_ * p.ToVector() - d_; }
  Real Distance(const P3d& p) const { return std::fabs(OrientedDistance(p)); }
  P3d NormalProjectionOfPoint(const P3d& p) const { return p - OrientedDistance(p) * n_; }
  // The common point with a line (nothing when parallel).
  std::optional<P3d> Intersection(const StrL3d& line) const;
  // Handbook: true and the point S when the three planes have exactly one common point.
  bool SectionWithTwoOtherPlanes(const Plane& p1, const Plane& p2, P3d& S) const;
  // The line of intersection with another plane (nothing when parallel).
  std::optional<StrL3d> SectionWithPlane(const Plane& other) const;

 private:
  V3d n_{0, 0, 1};
  Real d_ = 0;
};

P3d operator*(const Plane& plane, const StrL3d& line);  // handbook style; og::Error when parallel

}  // namespace og
