// The quadrics as parametrised surfaces, in their principal axes (move them with Translate,
// Rotate), and ConfocalQuadrics: the family x²/(a²−λ) + y²/(b²−λ) + z²/(c²−λ) = 1, whose three
// members through a point (an ellipsoid and hyperboloids of one and two sheets) meet at right
// angles (handbook, Example 3.14, after the confocal conics of 2.1).
#pragma once
#include <array>

#include "og/core/p2d.h"
#include "og/geo3d/param_surface.h"

namespace og {

/// x²/a² + y²/b² + z²/c² = 1: u the latitude in [−π/2, π/2], v the longitude in [0, 2π].
class Ellipsoid : public ParamSurface {
 public:
  // og::Error unless a, b, c > 0.
  void Def(const Color& col, Real a, Real b, Real c, int n1 = 30, int n2 = 60);
  P3d SurfacePoint(Real u, Real v) override;
  P2d ParametersOf(const P3d& p) const;  // of a point on it (own coordinates)
  Real A() const { return a_; }
  Real B() const { return b_; }
  Real C() const { return c_; }

 private:
  Real a_ = 1, b_ = 1, c_ = 1;
};

/// x²/a² + y²/b² − z²/c² = 1: ( a cosh u cos v, b cosh u sin v, c sinh u ), u in [−h, h].
class HyperboloidOfOneSheet : public ParamSurface {
 public:
  void Def(const Color& col, Real a, Real b, Real c, Real h, int n1 = 30, int n2 = 60);
  P3d SurfacePoint(Real u, Real v) override;
  P2d ParametersOf(const P3d& p) const;

 private:
  Real a_ = 1, b_ = 1, c_ = 1;
};

/// x²/a² − y²/b² − z²/c² = 1, the sheet x > 0 (sheet = 1) or x < 0 (sheet = −1):
/// ( ±a cosh u, b sinh u cos v, c sinh u sin v ), u in [0, h] from the vertex.
class HyperboloidOfTwoSheets : public ParamSurface {
 public:
  void Def(const Color& col, Real a, Real b, Real c, Real h, int sheet = 1, int n1 = 30, int n2 = 60);
  P3d SurfacePoint(Real u, Real v) override;
  P2d ParametersOf(const P3d& p) const;

 private:
  Real a_ = 1, b_ = 1, c_ = 1;
  int sheet_ = 1;
};

/// z = x²/a² + y²/b²: ( a u cos v, b u sin v, u² ), u in [0, h].
class EllipticParaboloid : public ParamSurface {
 public:
  void Def(const Color& col, Real a, Real b, Real h, int n1 = 30, int n2 = 60);
  P3d SurfacePoint(Real u, Real v) override;

 private:
  Real a_ = 1, b_ = 1;
};

/// z = x²/a² − y²/b²: ( a u, b v, u² − v² ), u, v in [−h, h].
class HyperbolicParaboloid : public ParamSurface {
 public:
  void Def(const Color& col, Real a, Real b, Real h, int n1 = 30, int n2 = 30);
  P3d SurfacePoint(Real u, Real v) override;

 private:
  Real a_ = 1, b_ = 1;
};

/// x²/a² + y²/b² = z²/c²: ( a v cos u, b v sin u, c v ), v in [−h, h] through the apex.
class QuadricCone : public ParamSurface {
 public:
  void Def(const Color& col, Real a, Real b, Real c, Real h, int n1 = 60, int n2 = 20);
  P3d SurfacePoint(Real u, Real v) override;

 private:
  Real a_ = 1, b_ = 1, c_ = 1;
};

/// x²/a² + y²/b² = 1: ( a cos u, b sin u, v ), v in [z1, z2].
class EllipticCylinder : public ParamSurface {
 public:
  void Def(const Color& col, Real a, Real b, Real z1, Real z2, int n1 = 60, int n2 = 10);
  P3d SurfacePoint(Real u, Real v) override;

 private:
  Real a_ = 1, b_ = 1;
};
/// The three confocal quadrics through a point: ellipsoid, hyperboloids of one and two sheets.
class ConfocalQuadrics {
 public:
  // og::Error unless a > b > c > 0.
  void Def(Real a, Real b, Real c);
  // The λ of the three members through p, λ1 < c² < λ2 < b² < λ3 < a² (its elliptic coordinates);
  // og::Error for a point on a coordinate plane, where two of them coincide with the focal conics.
  std::array<Real, 3> Through(const P3d& p) const;
  // The members for a λ of the right range (og::Error otherwise); h as in the classes above.
  Ellipsoid EllipsoidMember(const Color& col, Real lambda) const;
  HyperboloidOfOneSheet OneSheetMember(const Color& col, Real lambda, Real h) const;
  HyperboloidOfTwoSheets TwoSheetsMember(const Color& col, Real lambda, Real h, int sheet) const;
  Real A2() const { return a2_; }
  Real B2() const { return b2_; }
  Real C2() const { return c2_; }

 private:
  Real a2_ = 9, b2_ = 4, c2_ = 1;
};

}  // namespace og
