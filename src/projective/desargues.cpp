#include "og/projective/desargues.h"

#include <algorithm>

#include "homogeneous.h"
#include "og/core/error.h"
#include "og/geo2d/drawing2d.h"
#include "og/geo3d/plane.h"

namespace og {

using projective::H3;

namespace {

Real SizeOf(const std::array<P2d, 3>& a, const std::array<P2d, 3>& b) {
  Real size = 1;
  for (const auto* t : {&a, &b})
    for (const P2d& p : *t) size = std::max({size, std::fabs(p.x), std::fabs(p.y)});
  return size;
}

void CheckTriangle(const std::array<P2d, 3>& t, Real size, const char* which) {
  for (const P2d& p : t)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw Error(std::string("DesarguesConfiguration::Def: a vertex of the ") + which + " triangle is not finite");
  if (std::fabs(Cross(t[1] - t[0], t[2] - t[0])) <= 1e-12 * size * size)
    throw Error(std::string("DesarguesConfiguration::Def: the ") + which + " triangle is degenerate (its vertices are collinear)");
}

// The common point of the two lines as a homogeneous point (zero for coinciding lines).
H3 Meet(const P2d& a, const P2d& b, const P2d& c, const P2d& d) {
  return projective::Cross(projective::Cross(projective::Hom(a), projective::Hom(b)),
                           projective::Cross(projective::Hom(c), projective::Hom(d)));
}

// Whether three homogeneous points are collinear, relative to their sizes.
bool Collinear(const H3& a, const H3& b, const H3& c, Real tolerance) {
  return std::fabs(projective::Det(a, b, c)) <= tolerance * projective::Norm(a) * projective::Norm(b) * projective::Norm(c);
}

}  // namespace

DesarguesConfiguration& DesarguesConfiguration::Def(const P2d T[3], const P2d T1[3]) {
  const std::array<P2d, 3> a{T[0], T[1], T[2]}, b{T1[0], T1[1], T1[2]};
  const Real size = SizeOf(a, b);
  CheckTriangle(a, size, "first");
  CheckTriangle(b, size, "second");
  for (int i = 0; i < 3; ++i)
    if (a[static_cast<std::size_t>(i)].Distance(b[static_cast<std::size_t>(i)]) <= 1e-12 * size)
      throw Error("DesarguesConfiguration::Def: corresponding vertices coincide, they span no ray from the centre");
  a_ = a;
  b_ = b;
  return *this;
}

DesarguesConfiguration& DesarguesConfiguration::Def(const P2d& Z, const P2d T[3], Real ta, Real tb, Real tc) {
  const P2d T1[3] = {Z + ta * (T[0] - Z), Z + tb * (T[1] - Z), Z + tc * (T[2] - Z)};
  return Def(T, T1);
}

std::optional<P2d> DesarguesConfiguration::Center() const {
  const H3 l[3] = {projective::Cross(projective::Hom(a_[0]), projective::Hom(b_[0])),
                   projective::Cross(projective::Hom(a_[1]), projective::Hom(b_[1])),
                   projective::Cross(projective::Hom(a_[2]), projective::Hom(b_[2]))};
  if (!Collinear(l[0], l[1], l[2], 1e-9)) return std::nullopt;  // the three rays are not concurrent
  const H3 z = projective::Cross(l[0], l[1]);
  if (!projective::IsFinitePoint(z)) return std::nullopt;
  return projective::Euclidean(z);
}

std::array<std::optional<P2d>, 3> DesarguesConfiguration::AxisPoints() const {
  std::array<std::optional<P2d>, 3> out;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::size_t j = (i + 1) % 3;
    const H3 s = Meet(a_[i], a_[j], b_[i], b_[j]);
    if (projective::IsFinitePoint(s)) out[i] = projective::Euclidean(s);
  }
  return out;
}

bool DesarguesConfiguration::IsPerspective(Real tolerance) const {
  const H3 l[3] = {projective::Cross(projective::Hom(a_[0]), projective::Hom(b_[0])),
                   projective::Cross(projective::Hom(a_[1]), projective::Hom(b_[1])),
                   projective::Cross(projective::Hom(a_[2]), projective::Hom(b_[2]))};
  return Collinear(l[0], l[1], l[2], tolerance);
}

StrL2d DesarguesConfiguration::Axis() const {
  if (!IsPerspective()) throw Error("DesarguesConfiguration::Axis: the triangles are not in perspective (AA1, BB1, CC1 do not meet in one point)");
  H3 s[3];
  for (std::size_t i = 0; i < 3; ++i) s[i] = Meet(a_[i], a_[(i + 1) % 3], b_[i], b_[(i + 1) % 3]);
  // The two best separated points span the axis (one of them may be at infinity).
  H3 line{0, 0, 0};
  for (std::size_t i = 0; i < 3; ++i) {
    const H3 candidate = projective::Cross(s[i], s[(i + 1) % 3]);
    if (projective::Norm(candidate) > projective::Norm(line)) line = candidate;
  }
  if (!(std::hypot(line[0], line[1]) > 1e-12 * std::fabs(line[2])))
    throw Error("DesarguesConfiguration::Axis: the axis is the line at infinity (the triangles are homothetic)");
  return projective::LineOf(line);
}

void DesarguesConfiguration::Draw(const Color& triangle1, const Color& triangle2, const Color& axis,
                                  ThinOrThick weight) const {
  for (std::size_t i = 0; i < 3; ++i) {
    StraightLine2d(triangle1, a_[i], a_[(i + 1) % 3], weight);
    StraightLine2d(triangle2, b_[i], b_[(i + 1) % 3], weight);
  }
  if (const auto z = Center())
    for (std::size_t i = 0; i < 3; ++i) {
      // The ray from the centre through both vertices.
      const P2d& far = z->Distance(a_[i]) > z->Distance(b_[i]) ? a_[i] : b_[i];
      StraightLine2d(Gray, *z, far, THIN);
    }
  const auto points = AxisPoints();
  for (std::size_t i = 0; i < 3; ++i) {
    if (!points[i]) continue;
    const std::size_t j = (i + 1) % 3;
    StraightLine2d(triangle1, a_[a_[i].Distance(*points[i]) < a_[j].Distance(*points[i]) ? i : j], *points[i], THIN);
    StraightLine2d(triangle2, b_[b_[i].Distance(*points[i]) < b_[j].Distance(*points[i]) ? i : j], *points[i], THIN);
  }
  if (IsPerspective()) {
    const StrL2d line = Axis();
    Real t0 = 1e300, t1 = -1e300;
    for (const auto& p : points)
      if (p) t0 = std::min(t0, line.GetParameter(*p)), t1 = std::max(t1, line.GetParameter(*p));
    if (t0 <= t1) line.Draw(axis, t0 - 2, t1 + 2, weight);
  }
}

StrL3d DesarguesAxis(const P3d T[3], const P3d T1[3], std::array<P3d, 3>* points) {
  const Plane p1(T[0], T[1], T[2]), p2(T1[0], T1[1], T1[2]);
  const auto axis = p1.SectionWithPlane(p2);
  if (!axis) throw Error("DesarguesAxis: the planes of the triangles are parallel or coincide");
  std::array<P3d, 3> s{};
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    const auto meet = StrL3d(T[i], T[j]).Intersection(StrL3d(T1[i], T1[j]), 1e-9 * std::max(1.0, T[i].Distance(T1[i])));
    if (!meet) throw Error("DesarguesAxis: corresponding sides do not meet, the triangles are not in perspective");
    s[static_cast<std::size_t>(i)] = *meet;
  }
  if (points) *points = s;
  return *axis;
}

}  // namespace og
