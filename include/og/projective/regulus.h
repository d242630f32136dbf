/// Regulus: the ruled surface of the lines joining corresponding points of two projective point
/// rows on skew lines — one family of generators of a hyperboloid of one sheet, or of a hyperbolic
/// paraboloid when the points at infinity correspond. A ParamSurface: u is the parameter of the
/// first row (signed distance from its first reference point), v runs from the first row (0) to
/// the second (1) along the generator.
#pragma once
#include "og/geo3d/param_surface.h"
#include "og/projective/projectivity3d.h"
#include "og/projective/quadric_polarity.h"

namespace og {

class Regulus : public ParamSurface {
 public:
  // og::Error when the scales are not point rows on skew lines.
  void Def(const Color& col, const Projectivity3d& projectivity, int n1, int n2, Real u1, Real u2, Real v1 = 0, Real v2 = 1);
  P3d SurfacePoint(Real u, Real v) override;  // not finite where the image point is at infinity

  StrL3d Generator(Real u);  // the line joining the points of parameter u (placed)
  // The generators at n parameters from u1 to u2, drawn from v1 to v2.
  void DrawGenerators(const Color& col, int n, ThinOrThick weight, Real offset = -1);
  // The quadric carrying the regulus (through nine points of three generators).
  QuadricPolarity Quadric();
  const Projectivity3d& GetProjectivity() const { return projectivity_; }

 private:
  Projectivity3d projectivity_;
};

}  // namespace og
