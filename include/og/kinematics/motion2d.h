/// Motion2d: a direct Euclidean motion of the plane, X ↦ R(angle)·X + t (angles in degrees).
#pragma once
#include <optional>

#include "og/core/p2d.h"

namespace og {

class Motion2d {
 public:
  Motion2d() = default;  // the identity
  // Rotation through `degrees` about `center` (counter-clockwise positive).
  static Motion2d Rotation(const P2d& center, Real degrees);
  static Motion2d Translation(const V2d& t);
  // The motion taking A0 to A1 and the direction A0→B0 to A1→B1 (for |A0B0| = |A1B1| it takes
  // B0 to B1); throws og::Error when A0 = B0 or A1 = B1.
  static Motion2d FromTwoPoints(const P2d& a0, const P2d& b0, const P2d& a1, const P2d& b1);

  P2d Apply(const P2d& p) const { return P2d(c_ * p.x - s_ * p.y + t_.x, s_ * p.x + c_ * p.y + t_.y); }
  V2d Apply(const V2d& v) const { return V2d(c_ * v.x - s_ * v.y, s_ * v.x + c_ * v.y); }
  Real Angle() const;        // degrees, in (-180, 180]
  const V2d& GetTranslation() const { return t_; }
  // The fixed point of a rotation; nothing for a translation (or the identity).
  std::optional<P2d> Pole() const;
  Motion2d Inverse() const;
  // First `first`, then this motion.
  Motion2d After(const Motion2d& first) const;
  bool IsFinite() const;

 private:
  Motion2d(Real c, Real s, const V2d& t) : c_(c), s_(s), t_(t) {}
  Real c_ = 1, s_ = 0;  // cosine and sine of the angle
  V2d t_{0, 0};
};

}  // namespace og
