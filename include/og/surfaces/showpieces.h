// Two showpieces: the Klein bottle (as the classical bottle shape, a one-sided closed surface
// passing through itself) and Dupin's ring cyclide (all its lines of curvature are circles: its
// parameter lines).
#pragma once
#include "og/geo3d/param_surface.h"

namespace og {

/// The bottle of R. Israel's parametrisation, scaled by `size`: u in [0, π], v in [0, 2π].
class KleinBottle : public ParamSurface {
 public:
  void Def(const Color& col, Real size = 1, int n1 = 120, int n2 = 40);
  P3d SurfacePoint(Real u, Real v) override;

 private:
  Real size_ = 1;
};

/// The ring cyclide with the parameters a > d > c ≥ 0 (b² = a² − c²): the image of a torus under an
/// inversion; u, v in [0, 2π].
class DupinCyclide : public ParamSurface {
 public:
  void Def(const Color& col, Real a, Real c, Real d, int n1 = 80, int n2 = 40);
  P3d SurfacePoint(Real u, Real v) override;

 private:
  Real a_ = 6, b_ = 0, c_ = 3, d_ = 4;
};

}  // namespace og
