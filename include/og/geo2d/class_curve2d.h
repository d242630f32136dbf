/// ClassCurve2d: a plane curve given by its tangents. Derive and write Tangent( u ); the points
/// are the envelope of the tangents, and every ParamCurve2d method works.
#pragma once
#include "og/geo2d/param_curve2d.h"

namespace og {

class ClassCurve2d : public ParamCurve2d {
 public:
  StrL2d Tangent(Real u) override = 0;
  // The point of contact: where the tangent n(u)·X = c(u) meets its neighbour n'(u)·X = c'(u),
  // with the derivatives extrapolated (independent of the point the line is given by).
  P2d CurvePoint(Real u) override;
};

}  // namespace og
