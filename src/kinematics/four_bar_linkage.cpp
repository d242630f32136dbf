#include "og/kinematics/four_bar_linkage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "og/core/error.h"
#include "og/core/finite.h"
#include "og/geo2d/circ2d.h"
#include "og/geo2d/drawing2d.h"

namespace og {

FourBarLinkage& FourBarLinkage::Def(const P2d& L, const P2d& M, const P2d& A, const P2d& B) {
  if (!Finite(L) || !Finite(M) || !Finite(A) || !Finite(B))
    throw Error("FourBarLinkage::Def: the joints must have finite coordinates");
  la_ = L.Distance(A);
  mb_ = M.Distance(B);
  ab_ = A.Distance(B);
  if (!(la_ > 0) || !(mb_ > 0) || !(ab_ > 0) || !(L.Distance(M) > 0))
    throw Error("FourBarLinkage::Def: L, M, A, B must give rods LA, MB, AB and a frame LM of non-zero length");
  L_ = L;
  M_ = M;
  A_ = A0_ = A;
  B_ = B0_ = B;
  blocked_ = false;
  return *this;
}

// Puts A at the new crank position and B on the intersection of the circles about A and M that lies
// nearer to its last position; without one, keeps everything and reports it (once).
bool FourBarLinkage::Place(const P2d& A) {
  Circ2d a, m;
  a.Def(NoColor, A, ab_);
  m.Def(NoColor, M_, mb_);
  P2d b1, b2;
  const int n = a.SectionWithCircle(m, b1, b2);
  if (n == 0 || !Finite(b1) || !Finite(b2)) {
    if (!blocked_)
      std::fprintf(stderr, "FourBarLinkage: the mechanism won't move: the rods cannot close at crank angle %.2f°; "
                           "it stays at %.2f°\n", Deg(std::atan2(A.y - L_.y, A.x - L_.x)), CrankAngle());
    blocked_ = true;
    return false;
  }
  blocked_ = false;
  A_ = A;
  B_ = b1.Distance(B_) <= b2.Distance(B_) ? b1 : b2;
  return true;
}

bool FourBarLinkage::Rotate(Real degrees) {
  if (!std::isfinite(degrees)) throw Error("FourBarLinkage::Rotate: the angle must be finite");
  P2d A = A_;
  return Place(A.Rotate(L_, degrees));
}

bool FourBarLinkage::SetCrankAngle(Real degrees) {
  if (!std::isfinite(degrees)) throw Error("FourBarLinkage::SetCrankAngle: the angle must be finite");
  return Place(P2d(L_.x + la_ * std::cos(Arc(degrees)), L_.y + la_ * std::sin(Arc(degrees))));
}

Real FourBarLinkage::CrankAngle() const { return Deg(std::atan2(A_.y - L_.y, A_.x - L_.x)); }

bool FourBarLinkage::CrankRevolves() const {
  // B exists for every crank angle iff |MB − AB| ≤ |MA| ≤ MB + AB for all A on the crank circle,
  // i.e. for the nearest and the farthest distance of M from that circle.
  const Real d = L_.Distance(M_), near = std::fabs(d - la_), far = d + la_;
  const Real tol = 1e-12 * (d + la_ + mb_ + ab_);
  return near >= std::fabs(mb_ - ab_) - tol && far <= mb_ + ab_ + tol;
}

void FourBarLinkage::GetCouplerCurve(const Color& col, const P2d& C0, int n, L2d& curve) const {
  if (n < 3) throw Error("FourBarLinkage::GetCouplerCurve: at least 3 points are needed");
  if (!CrankRevolves())
    throw Error("FourBarLinkage::GetCouplerCurve: the crank LA cannot turn all the way round (Grashof's condition)");
  FourBarLinkage copy = *this;
  curve.Def(col, n);
  const Real step = 360.0 / (n - 1);
  for (int i = 1; i <= n; ++i) {
    curve[i] = copy.CouplerPoint(C0);
    copy.Rotate(step);
  }
}

void FourBarLinkage::Draw(const Color& col, ThinOrThick weight, Real mark_radius) const {
  StraightLine2d(col, L_, A_, weight);
  StraightLine2d(col, A_, B_, weight);
  StraightLine2d(col, M_, B_, weight);
  L_.Mark(col, mark_radius, 0.5 * mark_radius);
  M_.Mark(col, mark_radius, 0.5 * mark_radius);
  A_.Mark(col, mark_radius);
  B_.Mark(col, mark_radius);
}

}  // namespace og
