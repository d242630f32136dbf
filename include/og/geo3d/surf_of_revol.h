/// SurfOfRevol: the surface swept by a meridian curve rotating about an axis; Sphere and Torus.
#pragma once
#include "og/geo3d/cubic_spline3d.h"
#include "og/geo3d/param_surface.h"
#include "og/geo3d/str_l3d.h"

namespace og {

class SurfOfRevol : public ParamSurface {
 public:
  // The meridian m turned about `axis` from angle1 to angle2 (degrees), n meridians; the boolean
  // of the handbook (whether to draw the meridian curve) is accepted.
  void Def(const Color& col, bool show_meridian, int n, const CubicSpline3d& m, Real angle1, Real angle2, const StrL3d& axis);
  P3d SurfacePoint(Real u, Real v) override;  // u along the meridian (0 … 1), v the angle in degrees
  std::optional<Shape> NativeShape() const override;  // a full turn: the meridian about the axis
  const StrL3d& GetAxis() const { return axis_; }

 private:
  CubicSpline3d meridian_;
  StrL3d axis_;
};
/// A sphere as a parametrised surface.
class Sphere : public ParamSurface {
 public:
  // Throws og::Error for a radius that is not positive.
  void Def(const Color& col, const P3d& center, Real radius, int n = 30);
  P3d SurfacePoint(Real u, Real v) override;  // u latitude, v longitude (radians)
  V3d NormalVector(Real u, Real v) override;
  void FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) override;
  void SecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv) override;
  const P3d& GetCenter() const { return center_; }
  Real GetRadius() const { return radius_; }
  std::optional<Shape> NativeShape() const override;  // the whole sphere

 private:
  P3d center_;
  Real radius_ = 1;
};
/// A torus of revolution about the z-direction.
class Torus : public ParamSurface {
 public:
  // Axis z through `center`, distance R of the tube's centre line, tube radius r.
  void Def(const Color& col, const P3d& center, Real R, Real r, int n1 = 60, int n2 = 30);
  // The handbook's T.Def( Blue, 20, 40, 2, 1 ): n_parallels circles about the axis z through the
  // origin, n_meridians meridian circles of radius r, the midcircle of radius R.
  void Def(const Color& col, int n_parallels, int n_meridians, Real R, Real r) { Def(col, Origin, R, r, n_meridians, n_parallels); }
  P3d SurfacePoint(Real u, Real v) override;  // u around the axis, v around the tube (radians)
  void FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) override;
  void SecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv) override;
  Real GetR() const { return R_; }  // distance of the tube's centre line from the axis
  Real Getr() const { return r_; }  // radius of the tube
  std::optional<Shape> NativeShape() const override;  // the whole torus

 private:
  P3d center_;
  Real R_ = 2, r_ = 0.7;
};

}  // namespace og
