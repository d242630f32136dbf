/// Sector2d: a circular arc with its centre — drawn as an arc, a sector outline or a FILLED sector.
#pragma once
#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/geo2d/fill.h"

namespace og {

class Sector2d {
 public:
  // From `start` about `center` through `degrees` (counter-clockwise positive). `n`, the number of
  // points in the handbook, is accepted for compatibility: arcs are drawn exactly.
  Sector2d& Def(const Color& col, const P2d& start, const P2d& center, Real degrees, int n, FilledOrNot filled = EMPTY);
  // From `start` to the ray through `end`, the shorter way round.
  Sector2d& Def(const Color& col, const P2d& start, const P2d& center, const P2d& end, int n, FilledOrNot filled = EMPTY);

  const P2d& GetCenter() const { return center_; }
  Real GetRadius() const { return radius_; }
  Real GetAngle() const { return Deg(sweep_); }  // degrees
  P2d StartPoint() const;
  P2d EndPoint() const;

  // arc_only: just the arc; otherwise with the two radii. A FILLED sector is filled first.
  void Draw(bool arc_only = false, ThinOrThick weight = THIN) const;
  void Shade() const;

 private:
  Color color_ = Black;
  P2d center_;
  Real radius_ = 1, start_ = 0, sweep_ = 0;  // radians
  bool filled_ = false;
};

}  // namespace og
