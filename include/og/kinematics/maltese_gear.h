/// MalteseGear: the Maltese-cross (Geneva) mechanism of handbook 2.3, Example 2.23 — a crank with a
/// pin turns a cross with four slots through 90° during one quarter of its turn; the cross stands
/// still, locked by the crank disk, during the other three quarters. Angles in degrees.
#pragma once
#include "og/core/p2d.h"

namespace og {

class MalteseGear {
 public:
  // The cross: a square of side 2A about the origin with four slots of width 2·pin_radius; the
  // crank turns about (0, √2·A) with its pin at distance A. Throws og::Error unless
  // 0 < pin_radius < A/4 (the slots must leave the arms standing).
  MalteseGear& Def(Real A, Real pin_radius);
  // Turns the crank counter-clockwise through `degrees` (negative: back); the cross follows.
  MalteseGear& Rotate(Real degrees);

  Real GetA() const { return a_; }
  Real PinRadius() const { return r3_; }
  // r1: radius of the crank's locking disk and of the cross's corner cuts; r2 = A(√2 − 1): the
  // distance of the slots' ends from the centre (handbook Figure 2.30).
  Real R1() const { return r1_; }
  Real R2() const { return r2_; }
  // b = A − r1: the crank disk is cut by the circle about the cross's centre of radius √(A² + b²),
  // so that the arms can pass.
  Real CutRadius() const;
  P2d CrankCenter() const;   // (0, √2·A)
  P2d PinCenter() const;
  Real CrankAngle() const;   // of the pin about the crank centre, 0 when it points at the cross centre
  Real CrossAngle() const;   // 45 in the start position (a corner toward the crank centre)
  bool IsDriving() const;    // the pin is in a slot

 private:
  Real a_ = 1, r1_ = 0, r2_ = 0, r3_ = 0.1;
  Real turned_ = 0;  // cumulative crank rotation since Def
};

}  // namespace og
