#pragma once
// Whether every coordinate of a point or vector is a finite number (neither infinite nor NaN).
#include <cmath>

#include "og/core/p2d.h"
#include "og/core/p3d.h"

namespace og {

inline bool Finite(const P2d& p) { return std::isfinite(p.x) && std::isfinite(p.y); }
inline bool Finite(const V2d& v) { return std::isfinite(v.x) && std::isfinite(v.y); }
inline bool Finite(const P3d& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }
inline bool Finite(const V3d& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace og
