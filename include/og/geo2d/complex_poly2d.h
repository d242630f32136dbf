/// ComplexPoly2d: a filled area bounded by several loops — non-convex, with holes (even-odd rule).
#pragma once
#include <vector>

#include "og/geo2d/poly2d.h"

namespace og {

class ComplexPoly2d {
 public:
  // The area bounded by the loops of the polygons p[0] … p[n − 1]; a loop inside another is a hole.
  ComplexPoly2d& Def(const Color& col, int n, const Poly2d p[]);
  int NumberOfLoops() const { return static_cast<int>(loops_.size()); }
  const std::vector<std::vector<P2d>>& Loops() const { return loops_; }
  Real Area() const;  // even-odd area: holes are subtracted

  ComplexPoly2d& Translate(const V2d& v);
  ComplexPoly2d& Translate(Real dx, Real dy) { return Translate(V2d(dx, dy)); }
  ComplexPoly2d& Rotate(const P2d& center, Real degrees);

  void Shade() const;                                   // filled, no outline
  void Draw(ThinOrThick weight = THIN) const;           // filled, loops outlined in black
  void Outline(const Color& col, ThinOrThick weight) const;

 private:
  Color color_ = Black;
  std::vector<std::vector<P2d>> loops_;
};

}  // namespace og
