/// StrL3d: an oriented straight line in space — a point and a unit direction.
#pragma once
#include <optional>

#include "og/core/color.h"
#include "og/core/p3d.h"
#include "og/geo2d/fill.h"

namespace og {

class StrL3d {
 public:
  StrL3d() = default;
  StrL3d(const P3d& p, const P3d& q) { Def(p, q); }
  StrL3d(const P3d& p, const V3d& dir) { Def(p, dir); }
  // Throws og::Error for coincident points or a zero direction.
  StrL3d& Def(const P3d& p, const P3d& q);
  StrL3d& Def(const P3d& p, const V3d& dir);

  const P3d& GetPoint() const { return point_; }
  const V3d& GetDir() const { return dir_; }
  P3d InBetweenPoint(Real t) const { return point_ + t * dir_; }
  Real GetParameter(const P3d& p) const { return (p - point_) * dir_; }
  P3d NormalProjectionOfPoint(const P3d& p) const { return InBetweenPoint(GetParameter(p)); }
  Real Distance(const P3d& p) const { return p.Distance(NormalProjectionOfPoint(p)); }
  // The common point of two intersecting lines (nothing for skew or parallel lines).
  std::optional<P3d> Intersection(const StrL3d& other, Real tolerance = 1e-9) const;

  StrL3d& Rotate(const StrL3d& axis, Real degrees);
  StrL3d& Translate(const V3d& v) { point_ += v; return *this; }

  void Draw(const Color& col, Real t0, Real t1, ThinOrThick weight, Real offset = 0) const;

 private:
  P3d point_{0, 0, 0};
  V3d dir_{1, 0, 0};
};

inline const StrL3d Xaxis(Origin, V3d(1, 0, 0));
inline const StrL3d Yaxis(Origin, V3d(0, 1, 0));
inline const StrL3d Zaxis(Origin, V3d(0, 0, 1));

// Rotation of a point about an oriented axis through `degrees` (right-hand rule).
P3d Rotated(const P3d& p, const StrL3d& axis, Real degrees);
V3d Rotated(const V3d& v, const V3d& axis_dir, Real degrees);

}  // namespace og
