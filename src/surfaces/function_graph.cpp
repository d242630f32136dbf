#include "og/surfaces/function_graph.h"

#include "og/core/error.h"

namespace og {

void FunctionGraph::Def(const Color& col, std::function<Real(Real, Real)> f, int n1, int n2, Real x1, Real x2, Real y1,
                        Real y2) {
  if (!f) throw Error("FunctionGraph::Def: the function is empty");
  f_ = std::move(f);
  ParamSurface::Def(col, n1, n2, x1, x2, y1, y2);
}

Real FunctionGraph::Function(Real x, Real y) {
  if (!f_) throw Error(Name() + "::Function: no function (give one to Def, or override Function)");
  return f_(x, y);
}

}  // namespace og
