#include "og/surfaces/helical_surface.h"

#include "og/core/error.h"

namespace og {

void HelicalSurface::Def(const Color& col, std::function<P3d(Real)> profile, Real pitch, int n1, int n2, Real a1,
                         Real a2, Real b1, Real b2, const StrL3d& axis) {
  if (!profile) throw Error("HelicalSurface::Def: the profile is empty");
  profile_ = std::move(profile);
  Def(col, pitch, n1, n2, a1, a2, b1, b2, axis);
}

void HelicalSurface::Def(const Color& col, Real pitch, int n1, int n2, Real a1, Real a2, Real b1, Real b2,
                         const StrL3d& axis) {
  if (!std::isfinite(pitch)) throw Error("HelicalSurface::Def: the pitch must be finite");
  pitch_ = pitch;
  axis_ = axis;
  ParamSurface::Def(col, n1, n2, a1, a2, b1, b2);
}

P3d HelicalSurface::ProfilePoint(Real u) {
  if (!profile_) throw Error(Name() + "::ProfilePoint: no profile (give one to Def, or override ProfilePoint)");
  return profile_(u);
}

P3d HelicalSurface::SurfacePoint(Real u, Real v) {
  return Rotated(ProfilePoint(u), axis_, Deg(v)) + (pitch_ * v / (2 * PI)) * axis_.GetDir();
}

}  // namespace og
