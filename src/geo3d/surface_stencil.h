// SurfaceStencil: the derivatives of a surface that writes only SurfacePoint, from one compact
// stencil of 17 surface points — what the curvature grid of ShadeByCurvature evaluates at every
// vertex. The single-point derivatives (ParamSurface::NumericFirstDerivatives and
// NumericSecondDerivatives) take 37 points for their sixth order and adaptive fall-back; a grid
// of colours needs neither, and the user's SurfacePoint is what the time goes into.
#pragma once
#include "og/geo3d/param_surface.h"

namespace og {

// Whether the surface takes its derivatives from the base class's numeric defaults (it writes
// only SurfacePoint), found by asking for them once: a subclass that knows its derivatives
// (Torus, the spline surfaces) overrides the hooks, and its own ones are better and cheaper.
bool UsesNumericDerivatives(ParamSurface& surface, Real u, Real v);

// The placed point and derivatives at (u, v) by fourth-order central differences with steps h and
// 2h along u, v and both diagonals, the step a fixed fraction of the parameter interval (as the
// single-point path's): second derivatives to about 1e-10 of the surface's size.
// False where a sample is not finite or the fourth- and second-order estimates disagree by more
// than a millionth (a surface badly scaled to its interval): then ask the single-point path.
bool StencilDerivatives(ParamSurface& surface, Real u, Real v, SurfaceDerivatives& d);

// The thread's flag that the base class's numeric SecondDerivatives ran.
bool& NumericSecondDerivativesRan();

}  // namespace og
