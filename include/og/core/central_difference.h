/// CentralDifferences: first and second derivatives of a smooth function of one variable from the
/// values at x ± h, x ± 2h, x ± 3h, extrapolated to sixth order (Richardson), with the size of the
/// fourth-order correction as an error estimate. Fixed cost (seven values), so batch work stays
/// fast; callers fall back to RiddersLimit where the estimate is poor.
#pragma once
#include "og/core/real.h"

namespace og {

template <class T>
struct CentralDifferences {
  T first, second;                  // per unit of x
  Real first_error = 0, second_error = 0;  // estimates, per unit of x
};

// f( x ) returns a T with +, −, * Real; norm( T ) its size. `centre` is f( x ).
template <class T, class F, class NormF>
CentralDifferences<T> CentralDifferencesAt(F&& f, Real x, Real h, const T& centre, NormF&& norm) {
  T d[3], q[3];
  for (int k = 1; k <= 3; ++k) {
    const T plus = f(x + k * h), minus = f(x - k * h);
    d[k - 1] = (plus - minus) * (1 / (2.0 * k * h));
    q[k - 1] = ((plus - centre) + (minus - centre)) * (1 / (Real(k * k) * h * h));
  }
  CentralDifferences<T> r;
  // Errors in even powers of the step: weights 1.5, −0.6, 0.1 remove the h² and h⁴ terms.
  r.first = d[0] * 1.5 - d[1] * 0.6 + d[2] * 0.1;
  r.second = q[0] * 1.5 - q[1] * 0.6 + q[2] * 0.1;
  r.first_error = norm(r.first - (d[0] * 4.0 - d[1]) * (1 / 3.0));
  r.second_error = norm(r.second - (q[0] * 4.0 - q[1]) * (1 / 3.0));
  return r;
}

}  // namespace og
