#include "og/projective/proj_scale2d.h"

#include <algorithm>
#include <string>

#include "og/core/error.h"
#include "og/draw/frame.h"

namespace og {

ProjScale2d& ProjScale2d::Def(const P2d& A, const P2d& B, const P2d& C) {
  const Real size = std::max({A.Distance(B), A.Distance(C), B.Distance(C)});
  if (!std::isfinite(size)) throw Error("ProjScale2d::Def: a reference point is not finite");
  if (A.Distance(B) <= 1e-12 * size || A.Distance(C) <= 1e-12 * size || B.Distance(C) <= 1e-12 * size || !(size > 0))
    throw Error("ProjScale2d::Def: two of the reference points coincide, a point row needs three distinct points");
  const P2d& far = A.Distance(B) > A.Distance(C) ? B : C;
  const StrL2d line(A, far);
  if (line.Distance(B) > 1e-9 * size || line.Distance(C) > 1e-9 * size)
    throw Error("ProjScale2d::Def: the reference points of a point row must be collinear");
  type_ = POINT_ROW;
  line_ = StrL2d(A, B);
  points_ = {A, B, C};
  center_ = A;
  size_ = std::max({size, std::fabs(A.x), std::fabs(A.y)});
  return *this;
}

ProjScale2d& ProjScale2d::Def(const P2d& V, const StrL2d& a, const StrL2d& b, const StrL2d& c) {
  const std::array<StrL2d, 3> l{a, b, c};
  Real size = 1;
  for (const StrL2d& x : l) size = std::max({size, x.GetPoint().Distance(V), std::fabs(V.x), std::fabs(V.y)});
  for (const StrL2d& x : l)
    if (!(x.Distance(V) <= 1e-9 * size))
      throw Error("ProjScale2d::Def: a reference line of the pencil does not pass through its centre");
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j)
      if (l[i].IsParallel(l[j], 1e-12))
        throw Error("ProjScale2d::Def: two of the reference lines coincide, a pencil needs three distinct lines");
  type_ = PENCIL_OF_LINES;
  center_ = V;
  for (std::size_t i = 0; i < 3; ++i) lines_[i] = StrL2d(V, l[i].GetDir());
  line_ = lines_[0];
  size_ = size;
  return *this;
}

ProjScale2d& ProjScale2d::DefPencil(const P2d& V, const P2d& A, const P2d& B, const P2d& C) {
  for (const P2d* p : {&A, &B, &C})
    if (p->Distance(V) <= 1e-12 * std::max(1.0, V.Distance(Origin2d)))
      throw Error("ProjScale2d::DefPencil: a reference point coincides with the centre of the pencil");
  return Def(V, StrL2d(V, A), StrL2d(V, B), StrL2d(V, C));
}

const P2d& ProjScale2d::GetPoint(int i) const {
  if (type_ != POINT_ROW) throw Error("ProjScale2d::GetPoint: the scale is a pencil of lines; use GetLine");
  if (i < 1 || i > 3) throw Error("ProjScale2d::GetPoint: reference points are 1 … 3, got " + std::to_string(i));
  return points_[static_cast<std::size_t>(i - 1)];
}

const StrL2d& ProjScale2d::GetLine(int i) const {
  if (type_ != PENCIL_OF_LINES) throw Error("ProjScale2d::GetLine: the scale is a point row; use GetPoint");
  if (i < 1 || i > 3) throw Error("ProjScale2d::GetLine: reference lines are 1 … 3, got " + std::to_string(i));
  return lines_[static_cast<std::size_t>(i - 1)];
}

P2d ProjScale2d::PointAt(Real t) const {
  if (type_ != POINT_ROW) throw Error("ProjScale2d::PointAt: the scale is a pencil of lines; use LineAt");
  return line_.InBetweenPoint(t);
}

StrL2d ProjScale2d::LineAt(Real degrees) const {
  if (type_ != PENCIL_OF_LINES) throw Error("ProjScale2d::LineAt: the scale is a point row; use PointAt");
  return StrL2d(center_, V2d(std::cos(Arc(degrees)), std::sin(Arc(degrees))));
}

bool ProjScale2d::Contains(const P2d& X) const {
  return type_ == POINT_ROW && line_.Distance(X) <= 1e-9 * std::max(size_, X.Distance(line_.GetPoint()));
}

bool ProjScale2d::Contains(const StrL2d& x) const {
  return type_ == PENCIL_OF_LINES && x.Distance(center_) <= 1e-9 * std::max(size_, x.GetPoint().Distance(center_));
}

std::array<Real, 2> ProjScale2d::Coordinates(const P2d& X) const {
  if (type_ != POINT_ROW) throw Error("ProjScale2d::Coordinates: a point is no element of a pencil of lines");
  if (!Contains(X)) throw Error("ProjScale2d::Coordinates: the point does not lie on the carrier of the point row");
  return {line_.GetParameter(X), 1};
}

std::array<Real, 2> ProjScale2d::Coordinates(const StrL2d& x) const {
  if (type_ != PENCIL_OF_LINES) throw Error("ProjScale2d::Coordinates: a line is no element of a point row");
  if (!Contains(x)) throw Error("ProjScale2d::Coordinates: the line does not pass through the centre of the pencil");
  return {x.GetDir().x, x.GetDir().y};
}

std::array<Real, 2> ProjScale2d::ReferenceCoordinates(int i) const {
  if (i < 1 || i > 3) throw Error("ProjScale2d::ReferenceCoordinates: reference elements are 1 … 3, got " + std::to_string(i));
  const auto k = static_cast<std::size_t>(i - 1);
  return type_ == POINT_ROW ? Coordinates(points_[k]) : Coordinates(lines_[k]);
}

P2d ProjScale2d::PointOf(const std::array<Real, 2>& h) const {
  if (type_ != POINT_ROW) throw Error("ProjScale2d::PointOf: the scale is a pencil of lines; use LineOf");
  if (!(std::fabs(h[1]) > 1e-14 * std::fabs(h[0])) || !std::isfinite(h[0] / h[1]))
    throw Error("ProjScale2d::PointOf: the element is the point at infinity of the point row");
  return line_.InBetweenPoint(h[0] / h[1]);
}

StrL2d ProjScale2d::LineOf(const std::array<Real, 2>& h) const {
  if (type_ != PENCIL_OF_LINES) throw Error("ProjScale2d::LineOf: the scale is a point row; use PointOf");
  if (!(std::hypot(h[0], h[1]) > 0)) throw Error("ProjScale2d::LineOf: the coordinates (0 : 0) give no line");
  return StrL2d(center_, V2d(h[0], h[1]));
}

void ProjScale2d::Draw(const Color& col, Real t0, Real t1, ThinOrThick weight) const {
  if (type_ == POINT_ROW) {
    line_.Draw(col, t0, t1, weight);
    return;
  }
  for (const StrL2d& l : lines_) l.Draw(col, t0, t1, weight);
}

void ProjScale2d::MarkElements(const Color& col, Real r1, Real r2) const {
  if (type_ == POINT_ROW)
    for (const P2d& p : points_) p.Mark(col, r1, r2);
  else
    center_.Mark(col, r1, r2);
}

}  // namespace og
