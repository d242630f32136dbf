/// FunctionCurve2d: a ParamCurve2d whose points come from a function, for curves made in code.
#pragma once
#include <functional>

#include "og/geo2d/param_curve2d.h"

namespace og {

class FunctionCurve2d : public ParamCurve2d {
 public:
  FunctionCurve2d() = default;
  explicit FunctionCurve2d(std::function<P2d(Real)> f) : f_(std::move(f)) {}
  void SetFunction(std::function<P2d(Real)> f) { f_ = std::move(f); }
  P2d CurvePoint(Real u) override { return f_(u); }

 private:
  std::function<P2d(Real)> f_;
};

}  // namespace og
