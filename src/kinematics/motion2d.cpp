#include "og/kinematics/motion2d.h"

#include <cmath>

#include "og/core/error.h"

namespace og {

Motion2d Motion2d::Rotation(const P2d& center, Real degrees) {
  const Real a = Arc(degrees), c = std::cos(a), s = std::sin(a);
  // R·(X − C) + C = R·X + (C − R·C)
  return Motion2d(c, s, V2d(center.x - (c * center.x - s * center.y), center.y - (s * center.x + c * center.y)));
}

Motion2d Motion2d::Translation(const V2d& t) { return Motion2d(1, 0, t); }

Motion2d Motion2d::FromTwoPoints(const P2d& a0, const P2d& b0, const P2d& a1, const P2d& b1) {
  const V2d u = b0 - a0, v = b1 - a1;
  const Real lu = u.Length(), lv = v.Length();
  if (!(lu > 0) || !(lv > 0)) throw Error("Motion2d::FromTwoPoints: the two points of a pair coincide");
  const Real c = (u * v) / (lu * lv), s = Cross(u, v) / (lu * lv);
  const Motion2d r(c, s, V2d(0, 0));
  const P2d ra0 = r.Apply(a0);
  return Motion2d(c, s, a1 - ra0);
}

Real Motion2d::Angle() const { return Deg(std::atan2(s_, c_)); }

std::optional<P2d> Motion2d::Pole() const {
  // (I − R)·X = t; det(I − R) = 2(1 − cos)
  const Real a = 1 - c_, det = a * a + s_ * s_;
  if (det < 1e-24) return std::nullopt;
  return P2d((a * t_.x - s_ * t_.y) / det, (s_ * t_.x + a * t_.y) / det);
}

Motion2d Motion2d::Inverse() const {
  const Motion2d r(c_, -s_, V2d(0, 0));
  const V2d t = r.Apply(t_);
  return Motion2d(c_, -s_, -t);
}

Motion2d Motion2d::After(const Motion2d& first) const {
  const Real c = c_ * first.c_ - s_ * first.s_, s = s_ * first.c_ + c_ * first.s_;
  return Motion2d(c, s, Apply(first.t_) + t_);
}

bool Motion2d::IsFinite() const {
  return std::isfinite(c_) && std::isfinite(s_) && std::isfinite(t_.x) && std::isfinite(t_.y);
}

}  // namespace og
