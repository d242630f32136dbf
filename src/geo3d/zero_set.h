// ZeroSetChains: the curves f( u, v ) = 0 on a parameter rectangle — marching triangles on a grid,
// each crossing refined on f itself, the pieces joined into chains. The surfaces' contours and
// plane sections.
#pragma once
#include <functional>
#include <vector>

#include "og/core/p2d.h"

namespace og::detail {

// f on an m1 × m2 grid over [u1, u2] × [v1, v2]; non-finite values count as zero-free (positive).
std::vector<std::vector<P2d>> ZeroSetChains(const std::function<Real(Real, Real)>& f, Real u1, Real u2, Real v1, Real v2,
                                            int m1, int m2);

}  // namespace og::detail
