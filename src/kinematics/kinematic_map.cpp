#include "og/kinematics/kinematic_map.h"

#include <cmath>

#include "og/core/error.h"

namespace og {

KinematicMap::KinematicMap(Real D) : d_(D) {
  if (!(D != 0) || !std::isfinite(D)) throw Error("KinematicMap: D must be finite and not 0");
}

void KinematicMap::SetPoints(const P2d& Pl, const P2d& Pr, P3d& P_plus, P3d& P_minus) const {
  const P2d M = 0.5 * (Pl + Pr);
  P2d a = Pl, b = Pr;
  a.Rotate(M, 90);
  b.Rotate(M, 90);
  P_plus = P3d(a.x, a.y, d_);
  P_minus = P3d(b.x, b.y, -d_);
}

void KinematicMap::InvSetPoints(const StrL3d& s, P2d& Pl, P2d& Pr) const {
  if (std::fabs(s.GetDir().z) < 1e-12) throw Error("KinematicMap::InvSetPoints: the line is parallel to [x, y]");
  const P3d plus = s.InBetweenPoint((d_ - s.GetPoint().z) / s.GetDir().z);
  const P3d minus = s.InBetweenPoint((-d_ - s.GetPoint().z) / s.GetDir().z);
  Pl = P2d(plus.x, plus.y);
  Pr = P2d(minus.x, minus.y);
  const P2d M = 0.5 * (Pl + Pr);
  Pl.Rotate(M, -90);
  Pr.Rotate(M, -90);
}

std::optional<P3d> KinematicMap::CounterImage(const P2d& A0, const P2d& A1, const P2d& B0, const P2d& B1) const {
  P3d a_plus, a_minus, b_plus, b_minus;
  SetPoints(A0, A1, a_plus, a_minus);
  SetPoints(B0, B1, b_plus, b_minus);
  // the common point of the lines a_plus a_minus and b_plus b_minus: both are parametrised by z,
  // X(z) = P+ + (z − D)/(−2D)·(P− − P+), so they meet where their xy-parts agree
  const V3d da = a_minus - a_plus, db = b_minus - b_plus;
  const V3d w = b_plus - a_plus;
  // solve a_plus + t·da = b_plus + t·db in x and y (the same t: the same height)
  const Real ex = da.x - db.x, ey = da.y - db.y;
  const Real n = ex * ex + ey * ey;
  if (n < 1e-24) return std::nullopt;
  const Real t = (w.x * ex + w.y * ey) / n;
  const P3d K = a_plus + t * da;
  if (!std::isfinite(K.x) || !std::isfinite(K.y) || !std::isfinite(K.z)) return std::nullopt;
  return K;
}

Motion2d KinematicMap::MotionOf(const P3d& K) const {
  const Real omega = std::atan2(-d_, K.z);  // K.z → ±∞: the identity; K.z = 0: a half turn
  return Motion2d::Rotation(P2d(K.x, K.y), 2 * Deg(omega));
}

}  // namespace og
