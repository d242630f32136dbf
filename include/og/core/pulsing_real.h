/// PulsingReal: a number that swings between two bounds, one step per Next(), for animations.
#pragma once
#include "og/core/real.h"

namespace og {

enum PulsingType { LINEAR, HARMONIC };

class PulsingReal {
 public:
  // start value, step `delta` (its sign gives the first direction), the two bounds (any order),
  // and the kind of swing: LINEAR bounces back and forth with constant speed |delta|;
  // HARMONIC follows a sine whose greatest speed is |delta|.
  void Def(Real start, Real delta, Real bound1, Real bound2, PulsingType type);
  Real Next();  // advances one step and returns the new value
  Real operator()() const { return value_; }
  operator Real() const { return value_; }
  Real Delta() const { return delta_; }

 private:
  Real value_ = 0, delta_ = 0, min_ = 0, max_ = 0, phase_ = 0;
  PulsingType type_ = LINEAR;
};

}  // namespace og
