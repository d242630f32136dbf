#include "og/projective/proj_scale3d.h"

#include <algorithm>
#include <string>

#include "og/core/error.h"

namespace og {

ProjScale3d& ProjScale3d::Def(const P3d& A, const P3d& B, const P3d& C) {
  const Real size = std::max({A.Distance(B), A.Distance(C), B.Distance(C)});
  if (!std::isfinite(size)) throw Error("ProjScale3d::Def: a reference point is not finite");
  if (!(size > 0) || A.Distance(B) <= 1e-12 * size || A.Distance(C) <= 1e-12 * size || B.Distance(C) <= 1e-12 * size)
    throw Error("ProjScale3d::Def: two of the reference points coincide, a point row needs three distinct points");
  const StrL3d line(A, A.Distance(B) > A.Distance(C) ? B : C);
  if (line.Distance(B) > 1e-9 * size || line.Distance(C) > 1e-9 * size)
    throw Error("ProjScale3d::Def: the reference points of a point row must be collinear");
  type_ = POINT_ROW_3D;
  line_ = StrL3d(A, B);
  points_ = {A, B, C};
  size_ = std::max({size, A.Distance(Origin)});
  return *this;
}

ProjScale3d& ProjScale3d::Def(const StrL3d& axis, const P3d& A, const P3d& B, const P3d& C) {
  std::array<V3d, 3> w{};
  const std::array<P3d, 3> p{A, B, C};
  Real size = 1;
  for (const P3d& q : p) size = std::max(size, q.Distance(axis.GetPoint()));
  for (std::size_t i = 0; i < 3; ++i) {
    const V3d off = p[i] - axis.NormalProjectionOfPoint(p[i]);
    if (!(off.Length() > 1e-12 * size)) throw Error("ProjScale3d::Def: a reference point lies on the axis, it spans no plane of the pencil");
    w[i] = off.Normalized();
  }
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j)
      if ((w[i] ^ w[j]).Length() <= 1e-12)
        throw Error("ProjScale3d::Def: two of the reference planes coincide, a pencil needs three distinct planes");
  type_ = PENCIL_OF_PLANES;
  line_ = axis;
  points_ = p;
  e1_ = w[0];
  e2_ = axis.GetDir() ^ e1_;
  for (std::size_t i = 0; i < 3; ++i) angles_[i] = std::atan2(w[i] * e2_, w[i] * e1_);
  size_ = size;
  return *this;
}

const P3d& ProjScale3d::GetPoint(int i) const {
  if (type_ != POINT_ROW_3D) throw Error("ProjScale3d::GetPoint: the scale is a pencil of planes; use GetPlane");
  if (i < 1 || i > 3) throw Error("ProjScale3d::GetPoint: reference points are 1 … 3, got " + std::to_string(i));
  return points_[static_cast<std::size_t>(i - 1)];
}

Plane ProjScale3d::GetPlane(int i) const {
  if (type_ != PENCIL_OF_PLANES) throw Error("ProjScale3d::GetPlane: the scale is a point row; use GetPoint");
  if (i < 1 || i > 3) throw Error("ProjScale3d::GetPlane: reference planes are 1 … 3, got " + std::to_string(i));
  return PlaneAt(Deg(angles_[static_cast<std::size_t>(i - 1)]));
}

P3d ProjScale3d::PointAt(Real t) const {
  if (type_ != POINT_ROW_3D) throw Error("ProjScale3d::PointAt: the scale is a pencil of planes; use PlaneAt");
  return line_.InBetweenPoint(t);
}

Plane ProjScale3d::PlaneAt(Real degrees) const {
  if (type_ != PENCIL_OF_PLANES) throw Error("ProjScale3d::PlaneAt: the scale is a point row; use PointAt");
  const V3d w = std::cos(Arc(degrees)) * e1_ + std::sin(Arc(degrees)) * e2_;
  return Plane(line_.GetPoint(), line_.GetDir() ^ w);
}

std::array<Real, 2> ProjScale3d::Coordinates(const P3d& X) const {
  if (type_ != POINT_ROW_3D) throw Error("ProjScale3d::Coordinates: a point is no element of a pencil of planes");
  if (line_.Distance(X) > 1e-9 * std::max(size_, X.Distance(line_.GetPoint())))
    throw Error("ProjScale3d::Coordinates: the point does not lie on the carrier of the point row");
  return {line_.GetParameter(X), 1};
}

std::array<Real, 2> ProjScale3d::Coordinates(const Plane& p) const {
  if (type_ != PENCIL_OF_PLANES) throw Error("ProjScale3d::Coordinates: a plane is no element of a point row");
  const V3d& n = p.GetNormal();
  if (std::fabs(n * line_.GetDir()) > 1e-9 || p.Distance(line_.GetPoint()) > 1e-9 * size_)
    throw Error("ProjScale3d::Coordinates: the plane does not contain the axis of the pencil");
  const V3d w = n ^ line_.GetDir();
  return {w * e1_, w * e2_};
}

std::array<Real, 2> ProjScale3d::ReferenceCoordinates(int i) const {
  if (i < 1 || i > 3) throw Error("ProjScale3d::ReferenceCoordinates: reference elements are 1 … 3, got " + std::to_string(i));
  const auto k = static_cast<std::size_t>(i - 1);
  if (type_ == POINT_ROW_3D) return Coordinates(points_[k]);
  return {std::cos(angles_[k]), std::sin(angles_[k])};
}

P3d ProjScale3d::PointOf(const std::array<Real, 2>& h) const {
  if (type_ != POINT_ROW_3D) throw Error("ProjScale3d::PointOf: the scale is a pencil of planes; use PlaneOf");
  if (!(std::fabs(h[1]) > 1e-14 * std::fabs(h[0])) || !std::isfinite(h[0] / h[1]))
    throw Error("ProjScale3d::PointOf: the element is the point at infinity of the point row");
  return line_.InBetweenPoint(h[0] / h[1]);
}

Plane ProjScale3d::PlaneOf(const std::array<Real, 2>& h) const {
  if (type_ != PENCIL_OF_PLANES) throw Error("ProjScale3d::PlaneOf: the scale is a point row; use PointOf");
  if (!(std::hypot(h[0], h[1]) > 0)) throw Error("ProjScale3d::PlaneOf: the coordinates (0 : 0) give no plane");
  return Plane(line_.GetPoint(), line_.GetDir() ^ (h[0] * e1_ + h[1] * e2_));
}

}  // namespace og
