/// HelicalSurface: a profile curve under a helical motion — turned about the axis through v radians
/// and shifted along it by pitch · v / 2π (pitch: the rise a full turn; 0 gives a surface of
/// revolution, a negative pitch a left-handed screw).
#pragma once
#include <functional>

#include "og/geo3d/param_surface.h"
#include "og/geo3d/str_l3d.h"

namespace og {

class HelicalSurface : public ParamSurface {
 public:
  // The profile as a function of u on [u1, u2]; v is the angle of the motion in [v1, v2] (radians).
  void Def(const Color& col, std::function<P3d(Real)> profile, Real pitch, int n1, int n2, Real u1, Real u2, Real v1,
           Real v2, const StrL3d& axis = Zaxis);
  // For a subclass that overrides ProfilePoint.
  void Def(const Color& col, Real pitch, int n1, int n2, Real u1, Real u2, Real v1, Real v2, const StrL3d& axis = Zaxis);
  virtual P3d ProfilePoint(Real u);
  P3d SurfacePoint(Real u, Real v) override;
  Real GetPitch() const { return pitch_; }
  const StrL3d& GetAxis() const { return axis_; }

 private:
  std::function<P3d(Real)> profile_;
  Real pitch_ = 0;
  StrL3d axis_ = Zaxis;
};

}  // namespace og
