/// QuadricPolarity: a quadric as its equation X^T Q X = 0 in homogeneous coordinates (a symmetric
/// 4×4 matrix) and the polarity it induces: the polar plane of a point, the pole of a plane, the
/// polar line of a line; for points of the quadric the polar plane is the tangent plane, and the
/// polar plane of a point outside cuts the quadric in the contact curve of its tangent cone.
#pragma once
#include <array>
#include <optional>

#include "og/core/p3d.h"
#include "og/geo3d/plane.h"
#include "og/geo3d/str_l3d.h"

namespace og {

class QuadricPolarity {
 public:
  // a x² + b y² + c z² + d xy + e yz + f zx + g x + h y + i z + j = 0 with q = {a, b, … j};
  // og::Error when all coefficients vanish or one is not finite.
  QuadricPolarity& Def(const std::array<Real, 10>& q);
  // The quadric ±x²/a² ± y²/b² ± z²/c² = 1 about `center` (signs s1, s2, s3 = ±1): an ellipsoid,
  // a hyperboloid of one sheet (one minus) or of two sheets (two minus); og::Error for a ≤ 0 …
  QuadricPolarity& DefCentral(const P3d& center, Real a, Real b, Real c, int s1 = 1, int s2 = 1, int s3 = 1);
  // The quadric through nine points in general position (least squares); og::Error when they do
  // not determine one quadric.
  QuadricPolarity& Def(const std::array<P3d, 9>& points);

  // The value of the equation, normalised so that the coefficients have norm 1.
  Real Value(const P3d& P) const;
  bool Contains(const P3d& P, Real tolerance = 1e-9) const;
  // Whether the quadric is regular (det Q ≠ 0, relative to the size of Q).
  bool IsRegular() const;

  // The polar plane of P; og::Error when it is the plane at infinity (P the centre) or P is a
  // singular point (a vertex of a cone).
  Plane PolarPlane(const P3d& P) const;
  // The pole of a plane; og::Error when it is at infinity (a plane through the centre) or the
  // quadric is singular.
  P3d Pole(const Plane& plane) const;
  std::optional<P3d> TryPole(const Plane& plane) const;
  // The polar line: the meet of the polar planes of two of its points; og::Error when it lies at
  // infinity.
  StrL3d PolarLine(const StrL3d& line) const;
  // Whether P and R are conjugate (each lies on the other's polar plane).
  bool AreConjugate(const P3d& P, const P3d& R, Real tolerance = 1e-9) const;

  const std::array<std::array<Real, 4>, 4>& Matrix() const { return q_; }

 private:
  std::array<std::array<Real, 4>, 4> q_{};
};

}  // namespace og
