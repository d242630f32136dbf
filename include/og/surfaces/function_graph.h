/// FunctionGraph: the surface z = f( x, y ) over a rectangle — the user writes Function( x, y ) (or
/// gives a function to Def); u = x, v = y.
#pragma once
#include <functional>

#include "og/geo3d/param_surface.h"

namespace og {

class FunctionGraph : public ParamSurface {
 public:
  // For a subclass that overrides Function.
  void Def(const Color& col, int n1, int n2, Real x1, Real x2, Real y1, Real y2) {
    ParamSurface::Def(col, n1, n2, x1, x2, y1, y2);
  }
  // og::Error for an empty function.
  void Def(const Color& col, std::function<Real(Real, Real)> f, int n1, int n2, Real x1, Real x2, Real y1, Real y2);
  virtual Real Function(Real x, Real y);
  P3d SurfacePoint(Real u, Real v) override { return P3d(u, v, Function(u, v)); }

 private:
  std::function<Real(Real, Real)> f_;
};

}  // namespace og
