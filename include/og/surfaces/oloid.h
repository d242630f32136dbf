/// Oloid: the convex hull of two circles of radius r in perpendicular planes, each through the
/// other's centre. Its surface (without the two 240° edge arcs) is developable: every generator
/// joins a point P( t ) of the circle k1 in z = 0 (centre O, t in [π/3, 5π/3]) with a point Q( s )
/// of k2 in y = 0 (centre (r, 0, 0)) where (1 − cos t)(1 + cos s) = 1. Its area is 4πr², that of
/// the sphere of radius r, and its volume 3.0524184684 r³.
#pragma once
#include "og/geo3d/param_surface.h"

namespace og {

class Oloid : public ParamSurface {
 public:
  // With t = π + 2x and s = 2y the condition is cos x cos y = 1/2, an oval round the origin of
  // the (x, y)-plane; u in [0, 2π] is the polar angle on it (the radius found by Newton's method),
  // which makes the parametrisation smooth and periodic: y > 0 (u < π) is the upper half (z > 0).
  // v in [0, 1] runs from k1 to k2.
  void Def(const Color& col, Real r, int n1 = 160, int n2 = 8);
  P3d SurfacePoint(Real u, Real v) override;
  // The generator's ends and circle parameters at u.
  void GeneratorEnds(Real u, P3d& p, P3d& q) const;
  void CircleParameters(Real u, Real& t, Real& s) const;
  Real GetRadius() const { return r_; }
  P3d Center1() const { return P3d(0, 0, 0); }
  P3d Center2() const { return P3d(r_, 0, 0); }

 private:
  Real r_ = 1;
};

}  // namespace og
