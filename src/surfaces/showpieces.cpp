#include "og/surfaces/showpieces.h"

#include <cmath>

#include "og/core/error.h"

namespace og {

void KleinBottle::Def(const Color& col, Real size, int n1, int n2) {
  if (!(size > 0)) throw Error("KleinBottle::Def: the size must be positive");
  size_ = size;
  ParamSurface::Def(col, n1, n2, 0, PI, 0, 2 * PI);
}

P3d KleinBottle::SurfacePoint(Real u, Real v) {
  const Real cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
  const Real c2 = cu * cu, c3 = c2 * cu, c4 = c2 * c2, c5 = c4 * cu, c6 = c4 * c2, c7 = c6 * cu;
  const Real x = -2.0 / 15 * cu * (3 * cv - 30 * su + 90 * c4 * su - 60 * c6 * su + 5 * cu * cv * su);
  const Real y = -1.0 / 15 * su *
                 (3 * cv - 3 * c2 * cv - 48 * c4 * cv + 48 * c6 * cv - 60 * su + 5 * cu * cv * su - 5 * c3 * cv * su -
                  80 * c5 * cv * su + 80 * c7 * cv * su);
  const Real z = 2.0 / 15 * (3 + 5 * cu * su) * sv;
  return P3d(size_ * x, size_ * y, size_ * z);
}

void DupinCyclide::Def(const Color& col, Real a, Real c, Real d, int n1, int n2) {
  if (!(a > d && d > c && c >= 0)) throw Error("DupinCyclide::Def: a ring cyclide needs a > d > c >= 0");
  a_ = a, c_ = c, d_ = d;
  b_ = std::sqrt(a * a - c * c);
  ParamSurface::Def(col, n1, n2, 0, 2 * PI, 0, 2 * PI);
}

P3d DupinCyclide::SurfacePoint(Real u, Real v) {
  const Real cu = std::cos(u), cv = std::cos(v);
  const Real w = a_ - c_ * cu * cv;
  return P3d((d_ * (c_ - a_ * cu * cv) + b_ * b_ * cu) / w, b_ * std::sin(u) * (a_ - d_ * cv) / w,
             b_ * std::sin(v) * (c_ * cu - d_) / w);
}

}  // namespace og
