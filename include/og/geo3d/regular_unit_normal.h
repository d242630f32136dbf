// RegularUnitNormal: the unit normal of a surface from its tangent vectors, where they give one.
#pragma once
#include "og/core/v3d.h"

namespace og {

// su × sv / |su × sv| where the surface is regular; false where the cross product (nearly)
// vanishes, relative to |su| |sv|, or where one derivative is rounding noise beside the other (a
// collapsed border, where su × sv points anywhere). ParamSurface::NormalVector then takes the
// limit from inside the domain; batch evaluators (GridPoints) use this to tell when to ask it.
bool RegularUnitNormal(const V3d& su, const V3d& sv, V3d& n);

}  // namespace og
