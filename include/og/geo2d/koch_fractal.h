/// KochFractal: teragons of a Koch-type fractal. Derive and write Generator( ), which replaces the
/// points by the next teragon (O2d::Def, pPoints, IncreaseStep) — one step a frame in the handbook.
#pragma once
#include "og/geo2d/o2d.h"

namespace og {

class KochFractal : public O2d {
 public:
  // The initiator: n points (a closed initiator repeats its first point at the end).
  // Throws og::Error for fewer than 2 points.
  void Def(int n, const P2d P[]);
  virtual void Generator() = 0;
  // Calls Generator( ) and checks that it produced a teragon.
  void NextStep();
  int GetStep() const { return step_; }
  void IncreaseStep() { ++step_; }
  // Total length of the teragon.
  Real Length() const;
  // The teragon as one chain; og::Error when the generator left fewer than 2 points.
  void Draw(const Color& col, ThinOrThick weight) const;

 protected:
  using O2d::Def;

 private:
  int step_ = 0;
};

}  // namespace og
