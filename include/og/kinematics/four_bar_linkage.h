/// FourBarLinkage: the plane four-bar mechanism — fixed joints L and M, the crank L–A, the rocker
/// M–B and the coupler rod A–B — and the coupler motion it induces (handbook 2.3, [14]).
#pragma once
#include <string>

#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/geo2d/fill.h"
#include "og/geo2d/l2d.h"
#include "og/kinematics/motion2d.h"

namespace og {

class FourBarLinkage {
 public:
  // The initial position: fixed L and M, moving A and B. The rod lengths LA, MB, AB are read from
  // it; throws og::Error for coincident joints or non-finite coordinates.
  FourBarLinkage& Def(const P2d& L, const P2d& M, const P2d& A, const P2d& B);

  // Turns the crank LA through `degrees` about L, and B follows on its circle about M, on the branch
  // nearest to its last position. Returns false when the rods cannot close there (the mechanism
  // "won't move"): the linkage then keeps its last valid position and reports this once on stderr,
  // until it moves again.
  bool Rotate(Real degrees);
  // Sets the crank angle (degrees, of L→A against the x-direction) the same way.
  bool SetCrankAngle(Real degrees);

  const P2d& GetL() const { return L_; }
  const P2d& GetM() const { return M_; }
  const P2d& GetA() const { return A_; }
  const P2d& GetB() const { return B_; }
  const P2d& GetA0() const { return A0_; }  // the initial positions
  const P2d& GetB0() const { return B0_; }
  Real CrankLength() const { return la_; }    // |LA|
  Real RockerLength() const { return mb_; }   // |MB|
  Real CouplerLength() const { return ab_; }  // |AB|
  Real CrankAngle() const;                    // degrees
  bool IsBlocked() const { return blocked_; } // the last Rotate could not close the rods
  // Whether the crank can turn all the way round (Grashof's condition for the crank LA).
  bool CrankRevolves() const;

  // The coupler motion: it takes the coupler's initial position (A0, B0) to the present (A, B).
  Motion2d Motion() const { return Motion2d::FromTwoPoints(A0_, B0_, A_, B_); }
  // Where the coupler point that was at C0 in the initial position is now.
  P2d CouplerPoint(const P2d& C0) const { return Motion().Apply(C0); }
  // The coupler curve of C0 over a full turn of the crank (n points, from the present position; the
  // linkage itself is left as it was). Throws og::Error when the crank cannot revolve or n < 3.
  void GetCouplerCurve(const Color& col, const P2d& C0, int n, L2d& curve) const;

  // The rods as segments and the joints as marks (fixed ones as rings).
  void Draw(const Color& col, ThinOrThick weight, Real mark_radius = 0.15) const;

 private:
  bool Place(const P2d& A);
  P2d L_, M_, A_, B_, A0_, B0_;
  Real la_ = 1, mb_ = 1, ab_ = 1;
  bool blocked_ = false;
};

}  // namespace og
