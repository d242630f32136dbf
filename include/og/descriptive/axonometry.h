/// Axonometry: a picture of space from the images O, X, Y, Z of the origin and of the unit points
/// of the three axes: P = (x, y, z) is drawn at O + x (X − O) + y (Y − O) + z (Z − O). Pohlke's
/// theorem: whatever the three axis images (not all on one line), the picture is a parallel
/// projection — oblique in general — of space scaled by one factor; here are that projection's
/// direction, its angle with the image plane and the scale, and Gauss's test for an orthogonal
/// axonometry ((X − O)² + (Y − O)² + (Z − O)² = 0 with the images read as complex numbers).
#pragma once
#include "og/core/p2d.h"
#include "og/core/p3d.h"

namespace og {

class Axonometry {
 public:
  // og::Error when the three axis images lie on one line through O (the map has rank < 2).
  Axonometry& Def(const P2d& O, const P2d& X, const P2d& Y, const P2d& Z);

  P2d Image(const P3d& P) const;
  const P2d& Origin() const { return o_; }
  // The images of the unit vectors of the axes.
  V2d AxisImage(int i) const;  // 1, 2, 3

  // Pohlke: the direction of the projection rays in space (toward the scene: the picture shows
  // the side the opposite direction points to), their angle with the image plane in degrees
  // (90 for an orthogonal axonometry) and the scale factor of lengths parallel to the image plane.
  const V3d& ProjectionDirection() const { return direction_; }
  Real RayAngle() const { return angle_; }
  Real Scale() const { return scale_; }
  // |Σ (X − O)²| relative to Σ |X − O|²: zero exactly for an orthogonal axonometry.
  Real GaussDefect() const;
  bool IsOrthogonal(Real tolerance = 1e-9) const { return GaussDefect() <= tolerance; }

  // The parallel view for HiddenLines::Compute( direction, right, up ) whose image coordinates
  // are those of the picture (without the shift to O).
  void View(V3d& direction, V3d& right, V3d& up) const;

 private:
  P2d o_;
  V2d e_[3];
  V3d direction_, right_, up_;
  Real angle_ = 90, scale_ = 1;
};

}  // namespace og
