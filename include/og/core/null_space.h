// NullVector: the solution of a homogeneous linear system A x = 0 (least squares, by SVD).
#pragma once
#include <vector>

#include "og/core/real.h"

namespace og {
/// The unit vector that A maps nearest to zero, with the singular values that say how well defined it is.
struct NullVectorResult {
  std::vector<Real> x;  // unit vector minimising |A x|
  Real smallest = 0;    // smallest singular value (relative to the largest)
  Real next = 0;        // next singular value (relative): near 0 means x is not unique
};

// rows: the m rows of A, each of n entries (m ≥ n − 1).
NullVectorResult NullVector(const std::vector<std::vector<Real>>& rows);

}  // namespace og
