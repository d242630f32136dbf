#include "og/projective/regulus.h"

#include <cmath>
#include <limits>

#include "og/core/error.h"
#include "og/geo3d/drawing3d.h"

namespace og {

void Regulus::Def(const Color& col, const Projectivity3d& projectivity, int n1, int n2, Real a1, Real a2, Real b1, Real b2) {
  const ProjScale3d& s1 = projectivity.GetScale1();
  const ProjScale3d& s2 = projectivity.GetScale2();
  if (!s1.IsPointRow() || !s2.IsPointRow()) throw Error("Regulus::Def: the projectivity must map a point row onto a point row");
  const StrL3d& l1 = s1.GetLine();
  const StrL3d& l2 = s2.GetLine();
  const V3d n = l1.GetDir() ^ l2.GetDir();
  if (!(n.Length() > 1e-9)) throw Error("Regulus::Def: the carriers of the point rows are parallel; a regulus needs skew lines");
  const Real gap = std::fabs((l2.GetPoint() - l1.GetPoint()) * n) / n.Length();
  if (!(gap > 1e-9 * (1 + l1.GetPoint().Distance(l2.GetPoint()))))
    throw Error("Regulus::Def: the carriers of the point rows intersect; a regulus needs skew lines (they span a plane)");
  projectivity_ = projectivity;
  ParamSurface::Def(col, n1, n2, a1, a2, b1, b2);
}

P3d Regulus::SurfacePoint(Real u, Real v) {
  const ProjScale3d& s1 = projectivity_.GetScale1();
  const P3d X = s1.PointAt(u);
  const auto h = projectivity_.Map(s1.Coordinates(X));
  if (!(std::fabs(h[1]) > 1e-12 * std::fabs(h[0]))) {
    const Real nan = std::numeric_limits<Real>::quiet_NaN();
    return P3d(nan, nan, nan);  // the corresponding point is at infinity
  }
  const P3d Y = projectivity_.GetScale2().PointOf(h);
  return X + v * (Y - X);
}

StrL3d Regulus::Generator(Real u) { return StrL3d(Point(u, 0), Point(u, 1)); }

void Regulus::DrawGenerators(const Color& col, int n, ThinOrThick weight, Real offset) {
  if (n < 1) throw Error("Regulus::DrawGenerators: at least one generator is needed");
  const Real off = offset < 0 ? 10 * DefaultOffset() : offset;
  for (int i = 0; i <= n; ++i) {
    const Real u = u1 + (u2 - u1) * i / n;
    const P3d a = Point(u, v1), b = Point(u, v2);
    if (std::isfinite(a.x + a.y + a.z + b.x + b.y + b.z)) StraightLine3d(col, a, b, weight, off);
  }
}

QuadricPolarity Regulus::Quadric() {
  std::array<P3d, 9> points{};
  const Real us[3] = {u1, 0.5 * (u1 + u2), u2};
  std::size_t k = 0;
  for (Real u : us)
    for (Real v : {0.0, 0.5, 1.0}) points[k++] = Point(u, v);
  QuadricPolarity q;
  return q.Def(points);
}

}  // namespace og
