#include "og/projective/projectivity3d.h"

#include <algorithm>
#include <string>

#include "homogeneous.h"
#include "og/core/error.h"

namespace og {

Projectivity3d& Projectivity3d::Def(const ProjScale3d& s1, const ProjScale3d& s2) {
  const auto f1 = projective::FrameMap(s1.ReferenceCoordinates(1), s1.ReferenceCoordinates(2), s1.ReferenceCoordinates(3));
  const auto f2 = projective::FrameMap(s2.ReferenceCoordinates(1), s2.ReferenceCoordinates(2), s2.ReferenceCoordinates(3));
  auto m = projective::Multiply(f2, projective::Adjugate(f1));
  const Real n = std::max({std::fabs(m[0][0]), std::fabs(m[0][1]), std::fabs(m[1][0]), std::fabs(m[1][1])});
  const Real det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
  if (!(std::fabs(det) > 1e-14 * n * n) || !std::isfinite(det))
    throw Error("Projectivity3d::Def: the three pairs are degenerate (two reference elements of a scale coincide)");
  for (auto& row : m)
    for (Real& x : row) x /= n;
  s1_ = s1;
  s2_ = s2;
  m_ = m;
  return *this;
}

std::array<Real, 2> Projectivity3d::Map(const std::array<Real, 2>& h) const { return projective::Apply(m_, h); }

void Projectivity3d::Check(bool rows, const char* who) const {
  if (s1_.IsPointRow() != rows || s2_.IsPointRow() != rows)
    throw Error(std::string("Projectivity3d::") + who + (rows ? ": needs two point rows" : ": needs two pencils of planes"));
}

P3d Projectivity3d::MapPoint(const P3d& X) const {
  Check(true, "MapPoint");
  return s2_.PointOf(Map(s1_.Coordinates(X)));
}

Plane Projectivity3d::MapPlane(const Plane& p) const {
  Check(false, "MapPlane");
  return s2_.PlaneOf(Map(s1_.Coordinates(p)));
}

StrL3d Projectivity3d::JoiningLine(const P3d& X) const {
  const P3d Y = MapPoint(X);
  if (X.Distance(Y) <= 1e-12 * std::max(1.0, X.Distance(Origin)))
    throw Error("Projectivity3d::JoiningLine: the point corresponds to itself, it joins no line");
  return StrL3d(X, Y);
}

StrL3d Projectivity3d::MeetLine(const Plane& p) const {
  const auto line = p.SectionWithPlane(MapPlane(p));
  if (!line) throw Error("Projectivity3d::MeetLine: the plane and its image are parallel (or coincide)");
  return *line;
}

}  // namespace og
