/// ProjScale3d: a projective scale in space — a point row on a straight line or a pencil of planes
/// through an axis — with three reference elements; two scales define a Projectivity3d.
#pragma once
#include <array>

#include "og/core/p3d.h"
#include "og/geo3d/plane.h"
#include "og/geo3d/str_l3d.h"

namespace og {

enum ProjType3d { POINT_ROW_3D, PENCIL_OF_PLANES };

class ProjScale3d {
 public:
  // The point row through A, B, C; og::Error when two coincide or they are not collinear.
  ProjScale3d& Def(const P3d& A, const P3d& B, const P3d& C);
  // The pencil of planes through `axis` with the reference planes through the points A, B, C;
  // og::Error when a point lies on the axis or two of the planes coincide.
  ProjScale3d& Def(const StrL3d& axis, const P3d& A, const P3d& B, const P3d& C);

  ProjType3d GetType() const { return type_; }
  bool IsPointRow() const { return type_ == POINT_ROW_3D; }
  const StrL3d& GetLine() const { return line_; }  // the carrier line or the axis
  const P3d& GetPoint(int i) const;                // reference points 1 … 3 (point rows)
  Plane GetPlane(int i) const;                     // reference planes 1 … 3 (pencils)

  // The point at signed distance t from the first reference point (point rows); the plane of the
  // pencil turned through `degrees` about the axis from the first reference plane (pencils).
  P3d PointAt(Real t) const;
  Plane PlaneAt(Real degrees) const;

  // Homogeneous coordinates (t : 1) of a point (og::Error when it is off the carrier), or
  // (cos φ : sin φ) of a plane of the pencil turned through φ from the first reference plane.
  std::array<Real, 2> Coordinates(const P3d& X) const;
  std::array<Real, 2> Coordinates(const Plane& p) const;
  std::array<Real, 2> ReferenceCoordinates(int i) const;
  P3d PointOf(const std::array<Real, 2>& h) const;  // og::Error for the point at infinity
  Plane PlaneOf(const std::array<Real, 2>& h) const;

 private:
  ProjType3d type_ = POINT_ROW_3D;
  StrL3d line_;
  std::array<P3d, 3> points_{};
  V3d e1_{1, 0, 0}, e2_{0, 1, 0};  // pencils: in the planes normal to the axis, e1 toward the first plane's side
  std::array<Real, 3> angles_{};    // pencils: the reference planes' angles from e1 (radians)
  Real size_ = 1;
};

}  // namespace og
