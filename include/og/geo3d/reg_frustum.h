/// RegFrustum: the frustum of a regular pyramid — two parallel regular n-gons of radii r1 (base)
/// and r2 (top) about an axis — and RegPrism, the frustum with equal radii (handbook 3.1).
#pragma once
#include "og/geo3d/o3d.h"

namespace og {

enum SolidOrNot { HOLLOW = 0, SOLID = 1 };  // with or without the two caps

class RegFrustum : public O3d {
 public:
  // The base n-gon of circumradius r1 lies about the axis's point, normal to it, with its first
  // vertex in the direction nearest to x; the top one of radius r2 at distance `height` along the
  // axis's direction. A radius 0 makes an apex (a pyramid). Throws og::Error for n < 3, negative
  // radii, both radii 0 or a height that is not positive.
  RegFrustum& Def(const Color& col, Real r1, Real r2, Real height, int n, SolidOrNot solid = SOLID,
                  const StrL3d& axis = Zaxis);
  Real GetHeight() const { return height_; }
  int GetOrder() const { return order_; }
  // The cone (or cylinder) of revolution that a smooth-shaded frustum of at least 24 sides, each
  // within the crease angle of the next, stands for: within 1% of its radius everywhere.
  std::optional<Shape> NativeShape(ShadeMode mode) const override;

 private:
  Real height_ = 1, r1_ = 1, r2_ = 1;
  int order_ = 3;
  bool solid_ = true;
};
/// A regular prism: a frustum with equal radii.
class RegPrism : public RegFrustum {
 public:
  // Radius r, n sides; with many sides it approximates a cylinder of revolution.
  RegPrism& Def(const Color& col, Real r, Real height, int n, SolidOrNot solid = SOLID, const StrL3d& axis = Zaxis) {
    RegFrustum::Def(col, r, r, height, n, solid, axis);
    return *this;
  }
};

}  // namespace og
