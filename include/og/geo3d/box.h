/// Box: a rectangular box with one corner at the origin until moved; shaded with flat faces.
#pragma once
#include <array>

#include "og/core/color.h"
#include "og/core/p3d.h"
#include "og/geo2d/fill.h"
#include "og/geo3d/rot_matrix.h"
#include "og/geo3d/str_l3d.h"

namespace og {

class Box {
 public:
  // Sizes in x, y and z; throws og::Error unless all are positive.
  Box& Def(const Color& col, Real x, Real y, Real z);
  // The box with opposite corners a and b (handbook: B.Def( Yellow, P3d( -8, -4, -0.5 ), P3d( 8, 4, 0 ) )).
  Box& Def(const Color& col, const P3d& a, const P3d& b);
  Box& Translate(const V3d& v);
  Box& Translate(Real dx, Real dy, Real dz) { return Translate(V3d(dx, dy, dz)); }
  Box& Rotate(const StrL3d& axis, Real degrees);
  Box& MatrixMult(const RotMatrix& m);  // p → m·p about the origin
  const std::array<P3d, 8>& Corners() const { return corners_; }
  void Shade() const;
  void WireFrame(const Color& col, ThinOrThick weight) const;
  // Shaded, with its twelve edges moved a little toward the eye (the hidden ones stay hidden).
  void ShadeWithContour(const Color& col, ThinOrThick weight) const;

 private:
  Color color_ = Black;
  std::array<P3d, 8> corners_{};
};

}  // namespace og
