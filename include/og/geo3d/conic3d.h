/// Conic3d: a conic in a plane in space — the plane from the first three points, the conic from the
/// handbook's definitions in that plane's coordinates (handbook 2.5, "Conics in 3-space").
#pragma once
#include "og/geo2d/conic.h"
#include "og/geo3d/plane.h"
#include "og/geo3d/str_l3d.h"

namespace og {

class Conic3d {
 public:
  // Through P with foci F1, F2 (ELLIPSE or HYPERBOLA); the plane is that of P, F1, F2.
  Conic3d& Def(const Color& col, int numPoints, const P3d& P, const P3d& F1, const P3d& F2, TypeOfConic type);
  // Through five points; the plane of the first three, the other two projected into it.
  Conic3d& Def(const Color& col, int numPoints, const P3d Q[5]);

  TypeOfConic type() const { return conic_.type(); }
  P3d GetM() const { return To3d(conic_.GetM()); }
  P3d GetA() const { return To3d(conic_.GetA()); }
  P3d GetB() const { return To3d(conic_.GetB()); }
  P3d GetC() const { return To3d(conic_.GetC()); }
  P3d GetD() const { return To3d(conic_.GetD()); }
  Real DistMA() const { return conic_.DistMA(); }
  Real DistMC() const { return conic_.DistMC(); }
  StrL3d MajorAxis() const;
  StrL3d MinorAxis() const;
  int GetFoci(P3d& f1, P3d& f2) const;
  Plane GetPlane() const { return Plane(origin_, e1_ ^ e2_); }
  const Conic& InPlane() const { return conic_; }  // the conic in the plane's coordinates

  void Draw(ThinOrThick weight = THIN) const;

  P3d To3d(const P2d& p) const { return origin_ + p.x * e1_ + p.y * e2_; }
  P2d To2d(const P3d& p) const { return P2d((p - origin_) * e1_, (p - origin_) * e2_); }

 private:
  void SetPlane(const P3d& a, const P3d& b, const P3d& c);
  Conic conic_;
  Color color_ = Black;
  P3d origin_;
  V3d e1_{1, 0, 0}, e2_{0, 1, 0};
};

}  // namespace og
