/// Circ2d: a circle (or disc, when FILLED) in the plane.
#pragma once
#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/geo2d/fill.h"
#include "og/geo2d/str_l2d.h"

namespace og {

class Circ2d {
 public:
  Circ2d() = default;

  // Centre and radius; throws og::Error for a radius that is not positive and finite.
  Circ2d& Def(const Color& col, const P2d& center, Real radius, FilledOrNot filled = EMPTY);
  // The circle through three points; throws og::Error when they are collinear.
  Circ2d& Def(const Color& col, const P2d& a, const P2d& b, const P2d& c, FilledOrNot filled = EMPTY);

  const P2d& GetCenter() const { return center_; }
  Real GetRadius() const { return radius_; }
  const Color& GetColor() const { return color_; }
  bool IsFilled() const { return filled_; }
  // The point at polar angle `degrees` (measured from the x-direction).
  P2d PointOnCircle(Real degrees) const;

  // Number of real intersection points (0, 1 or 2), written to s1 and s2 (s1 == s2 when tangent).
  int SectionWithStraightLine(const StrL2d& line, P2d& s1, P2d& s2) const;
  int SectionWithCircle(const Circ2d& other, P2d& s1, P2d& s2) const;
  // Inversion in the circle; throws og::Error for the centre.
  P2d InvertPoint(const P2d& p) const;
  // The tangent at the circle point nearest to p (for p on the circle: the tangent at p).
  StrL2d GetTangent(const P2d& p) const;
  // Number of tangents (0, 1 or 2) from p; their points of contact in t1, t2.
  int TangentsFromPoint(const P2d& p, P2d& t1, P2d& t2) const;
  bool Contains(const P2d& p, Real tolerance = 1e-9) const {
    return std::fabs(center_.Distance(p) - radius_) <= tolerance;
  }

  Circ2d& Translate(const V2d& v) { center_ += v; return *this; }
  Circ2d& Translate(Real dx, Real dy) { center_.Translate(dx, dy); return *this; }
  Circ2d& Rotate(const P2d& center, Real degrees) { center_.Rotate(center, degrees); return *this; }
  Circ2d& Reflect(const StrL2d& line) { center_.Reflect(line); return *this; }

  // EMPTY: the circle in its colour. FILLED: the disc, outlined in black with that weight
  // (weight 0: no outline). Shade( ) fills without outline.
  void Draw(ThinOrThick weight = THIN) const;
  void Shade() const;

 private:
  Color color_ = Black;
  P2d center_{0, 0};
  Real radius_ = 1;
  bool filled_ = false;
};

}  // namespace og
