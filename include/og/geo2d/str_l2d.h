/// StrL2d: an oriented straight line in the plane — a point and a unit direction.
#pragma once
#include <optional>

#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/geo2d/fill.h"

namespace og {

class StrL2d {
 public:
  StrL2d() = default;
  StrL2d(const P2d& p, const P2d& q) { Def(p, q); }
  StrL2d(const P2d& p, const V2d& dir) { Def(p, dir); }

  // Through two distinct points / through a point with a direction; throws og::Error when degenerate.
  StrL2d& Def(const P2d& p, const P2d& q);
  StrL2d& Def(const P2d& p, const V2d& dir);

  const P2d& GetPoint() const { return point_; }
  const V2d& GetDir() const { return dir_; }
  V2d GetNormalVector() const { return dir_.Normal(); }

  // The point at signed distance t from GetPoint() along the direction.
  P2d InBetweenPoint(Real t) const { return point_ + t * dir_; }
  // The parameter t of the foot of the perpendicular from p.
  Real GetParameter(const P2d& p) const { return (p - point_) * dir_; }
  P2d NormalProjectionOfPoint(const P2d& p) const { return InBetweenPoint(GetParameter(p)); }
  // Signed distance of p: positive on the left of the oriented line.
  Real OrientedDistance(const P2d& p) const { return Cross(dir_, p - point_); }
  Real Distance(const P2d& p) const { return std::fabs(OrientedDistance(p)); }
  // The parallel at signed distance d (positive to the left).
  StrL2d GetParallel(Real d) const { return StrL2d(point_ + d * dir_.Normal(), dir_); }
  // The intersection point, or nothing for parallel lines.
  std::optional<P2d> Intersection(const StrL2d& other) const;
  bool IsParallel(const StrL2d& other, Real tolerance = 1e-12) const {
    return std::fabs(Cross(dir_, other.dir_)) <= tolerance;
  }

  StrL2d& Rotate(const P2d& center, Real degrees);
  StrL2d& Translate(const V2d& v) { point_ += v; return *this; }
  StrL2d& Reflect(const StrL2d& mirror);
  // Refraction at a line by Snell's law, sin α2 = sin α1 / ior (α measured from the normal):
  // returns 2 and the refracted ray, 1 and the reflected ray for total reflection, or 0 and this
  // line unchanged when the ray does not reach the refracting line (parallel or pointing away).
  int Refract(const StrL2d& refracting_line, Real ior, StrL2d& refracted_line) const;

  // Draws the segment from InBetweenPoint(t0) to InBetweenPoint(t1).
  void Draw(const Color& col, Real t0, Real t1, ThinOrThick weight) const;

 private:
  P2d point_{0, 0};
  V2d dir_{1, 0};
};

// Intersection of two lines as in the handbook (a * b); throws og::Error for parallel lines.
P2d operator*(const StrL2d& a, const StrL2d& b);

inline const StrL2d Xaxis2d(Origin2d, V2d(1, 0));
inline const StrL2d Yaxis2d(Origin2d, V2d(0, 1));

}  // namespace og
