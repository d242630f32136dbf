#include "og/kinematics/maltese_gear.h"

#include <cmath>

#include "og/core/error.h"

namespace og {

namespace {
constexpr Real kStart = 180;  // the pin starts opposite the cross
}

MalteseGear& MalteseGear::Def(Real A, Real pin_radius) {
  if (!(A > 0) || !std::isfinite(A)) throw Error("MalteseGear::Def: the half side A must be positive");
  if (!(pin_radius > 0) || !(pin_radius < A / 4))
    throw Error("MalteseGear::Def: the pin radius must lie between 0 and A/4");
  a_ = A;
  r2_ = A * (std::sqrt(2.0) - 1);
  // The locking disk fills the corner cut of the cross while it stands still; the arms' tips
  // (A, ±(A − r1)) then just clear the cut of the disk (radius √(A² + b²), b = A − r1).
  r1_ = r2_;
  r3_ = pin_radius;
  turned_ = 0;
  return *this;
}

MalteseGear& MalteseGear::Rotate(Real degrees) {
  if (!std::isfinite(degrees)) throw Error("MalteseGear::Rotate: the angle must be finite");
  turned_ += degrees;
  return *this;
}

Real MalteseGear::CutRadius() const { return std::hypot(a_, a_ - r1_); }
P2d MalteseGear::CrankCenter() const { return P2d(0, std::sqrt(2.0) * a_); }

Real MalteseGear::CrankAngle() const { return std::remainder(kStart + turned_, 360.0); }

P2d MalteseGear::PinCenter() const {
  const Real t = Arc(CrankAngle());
  const P2d c = CrankCenter();
  return P2d(c.x + a_ * std::sin(t), c.y - a_ * std::cos(t));
}

bool MalteseGear::IsDriving() const { return std::fabs(CrankAngle()) < 45; }

// The pin is in a slot for crank angles in [−45°, 45°]: the slot then points at the pin, so the
// cross turns through −ψ, ψ the angle of the pin seen from the centre against the y-axis. The
// cross turns 90° clockwise in each such quarter and stands still otherwise.
Real MalteseGear::CrossAngle() const {
  const Real u = kStart + turned_ - 315;  // crank angle since the first entry of the pin, at −45°
  const Real n = std::floor(u / 360), w = u - 360 * n;
  if (w >= 90) return 45 - 90 * (n + 1);
  const Real t = Arc(w - 45);
  const Real psi = Deg(std::atan2(a_ * std::sin(t), std::sqrt(2.0) * a_ - a_ * std::cos(t)));
  return -90 * n - psi;
}

}  // namespace og
