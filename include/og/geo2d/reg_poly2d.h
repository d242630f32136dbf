/// RegPoly2d: a regular polygon given by centre, circumradius and number of vertices.
#pragma once
#include "og/geo2d/poly2d.h"

namespace og {

class RegPoly2d : public Poly2d {
 public:
  // The first vertex lies at centre + (radius, 0); throws og::Error for n < 3 or radius <= 0.
  RegPoly2d& Def(const Color& col, const P2d& center, Real radius, int n, FilledOrNot filled = EMPTY);
  const P2d& GetCenter() const { return center_; }
  Real GetRadius() const { return radius_; }
  RegPoly2d& Translate(const V2d& v) { center_ += v; L2d::Translate(v); return *this; }
  RegPoly2d& Translate(Real dx, Real dy) { return Translate(V2d(dx, dy)); }
  RegPoly2d& Rotate(const P2d& center, Real degrees) { center_.Rotate(center, degrees); L2d::Rotate(center, degrees); return *this; }

 private:
  P2d center_;
  Real radius_ = 1;
};

}  // namespace og
