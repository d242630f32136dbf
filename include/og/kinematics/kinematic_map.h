/// KinematicMap: the kinematic map of Study, Blaschke and Grünwald (handbook 2.3, Example 2.24) —
/// plane motions of [x, y] ↔ points of space. A line s not parallel to [x, y] meets the planes
/// z = ±D in S+, S−; their normal projections turned through 90° about their midpoint are the left
/// and right image points Sl, Sr of s. Lines whose image pairs correspond in one motion meet in
/// one point K: the kinematic counter image of that motion.
#pragma once
#include <optional>

#include "og/core/p2d.h"
#include "og/core/p3d.h"
#include "og/geo3d/str_l3d.h"
#include "og/kinematics/motion2d.h"

namespace og {

class KinematicMap {
 public:
  explicit KinematicMap(Real D = 4);  // og::Error unless D ≠ 0 and finite
  Real GetD() const { return d_; }

  // The points S+ (z = D) and S− (z = −D) of the line with left image Pl and right image Pr
  // (the handbook's SetPoints).
  void SetPoints(const P2d& Pl, const P2d& Pr, P3d& P_plus, P3d& P_minus) const;
  // The left and right image points of a line (the handbook's InvSetPoints); og::Error for a line
  // parallel to [x, y].
  void InvSetPoints(const StrL3d& s, P2d& Pl, P2d& Pr) const;
  // The counter image K of the motion taking A0 to A1 and B0 to B1: the common point of the two
  // lines of the pairs. Nothing when the lines are parallel (a pure translation: K at infinity).
  std::optional<P3d> CounterImage(const P2d& A0, const P2d& A1, const P2d& B0, const P2d& B1) const;
  // The motion of a point K of space: the rotation about (K.x, K.y) through 2·atan(−D / K.z).
  Motion2d MotionOf(const P3d& K) const;
  // P moved by the motion of K (the handbook's TransformPoint).
  P2d TransformPoint(const P3d& K, const P2d& P) const { return MotionOf(K).Apply(P); }

 private:
  Real d_;
};

}  // namespace og
