#include "og/geo3d/poly3d.h"

#include <algorithm>
#include <string>

#include "og/core/error.h"
#include "og/core/finite.h"
#include "og/draw/frame.h"

namespace og {

Poly3d& Poly3d::Def(const Color& col, int n, FilledOrNot filled) {
  if (n < 0) throw Error("Poly3d::Def: the number of vertices must not be negative");
  color_ = col;
  filled_ = filled == FILLED;
  points_.assign(static_cast<std::size_t>(n), P3d());
  return *this;
}

Poly3d& Poly3d::Def(const Color& col, const std::vector<P3d>& points, FilledOrNot filled) {
  color_ = col;
  filled_ = filled == FILLED;
  points_ = points;
  return *this;
}

void Poly3d::Check(int i) const {
  if (i < 1 || i > Size()) throw Error("Poly3d: index " + std::to_string(i) + " is out of range 1.." + std::to_string(Size()));
}
P3d& Poly3d::operator[](int i) {
  Check(i);
  return points_[static_cast<std::size_t>(i - 1)];
}
const P3d& Poly3d::operator[](int i) const {
  Check(i);
  return points_[static_cast<std::size_t>(i - 1)];
}

Plane Poly3d::GetPlane() const {
  if (Size() < 3) throw Error("Poly3d::GetPlane: fewer than 3 vertices");
  return Plane(points_[0], points_[1], points_[2]);
}

P3d Poly3d::Barycenter() const {
  if (points_.empty()) throw Error("Poly3d::Barycenter: no vertices");
  V3d sum;
  for (const auto& p : points_) sum += p.ToVector();
  return P3d(sum / static_cast<Real>(points_.size()));
}

Poly3d& Poly3d::Translate(const V3d& v) {
  for (auto& p : points_) p.Translate(v);
  return *this;
}

Poly3d& Poly3d::Rotate(const StrL3d& axis, Real degrees) {
  for (auto& p : points_) p = Rotated(p, axis, degrees);
  return *this;
}

void Poly3d::Draw(ThinOrThick weight) const {
  CurrentFrame().AddPolyline(points_, true, Style{color_, static_cast<float>(weight)});
}

void Poly3d::Shade() const {
  if (Size() < 3 || color_.none) return;
  // A filled area at a point that is not finite is left out, as the frame leaves out such polygons.
  if (!std::all_of(points_.begin(), points_.end(), [](const P3d& p) { return Finite(p); })) return;
  Mesh mesh;
  mesh.vertices = points_;
  const V3d n = GetPlane().GetNormal();
  mesh.normals.assign(points_.size(), n);
  for (std::uint32_t i = 1; i + 1 < points_.size(); ++i) mesh.indices.insert(mesh.indices.end(), {0, i, i + 1});
  mesh.style = Style{color_, 0};
  CurrentFrame().items.push_back(std::move(mesh));
}

void Poly3d::ShadeWithContour(const Color& contour, ThinOrThick weight) const {
  Shade();
  Style style{contour, static_cast<float>(weight)};
  style.offset = 0.01f;  // toward the eye, so the contour is not hidden by its own face
  CurrentFrame().AddPolyline(points_, true, style);
}

namespace {
// The parameter interval of `line` inside the convex polygon (in the polygon's plane).
bool Inside(const std::vector<P3d>& poly, const V3d& normal, const StrL3d& line, Real& t0, Real& t1) {
  t0 = -1e300;
  t1 = 1e300;
  const std::size_t n = poly.size();
  // orientation: the sign of (edge × inward) along the normal
  V3d total;
  for (std::size_t i = 0; i < n; ++i) total += (poly[i].ToVector() ^ poly[(i + 1) % n].ToVector());
  const Real orientation = total * normal > 0 ? 1 : -1;
  for (std::size_t i = 0; i < n; ++i) {
    const V3d edge = poly[(i + 1) % n] - poly[i];
    const V3d inward = orientation * (normal ^ edge);
    // inward · (X − P_i) ≥ 0 with X = Q + t d
    const Real a = inward * (line.GetPoint() - poly[i]), b = inward * line.GetDir();
    if (std::fabs(b) < 1e-15) {
      if (a < 0) return false;
      continue;
    }
    const Real t = -a / b;
    if (b > 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
  }
  return t0 <= t1;
}
}  // namespace

bool Poly3d::SectionWithOtherPoly3d(const Poly3d& other, P3d& s1, P3d& s2) const {
  const Plane a = GetPlane(), b = other.GetPlane();
  const auto line = a.SectionWithPlane(b);
  if (!line) return false;
  Real a0, a1, b0, b1;
  if (!Inside(points_, a.GetNormal(), *line, a0, a1) || !Inside(other.points_, b.GetNormal(), *line, b0, b1)) return false;
  const Real t0 = std::max(a0, b0), t1 = std::min(a1, b1);
  if (t0 > t1) return false;
  s1 = line->InBetweenPoint(t0);
  s2 = line->InBetweenPoint(t1);
  return true;
}

RegPoly3d& RegPoly3d::Def(const Color& col, const P3d& vertex, const StrL3d& axis, int n, FilledOrNot filled) {
  if (n < 3) throw Error("RegPoly3d::Def: a regular polygon needs at least 3 vertices, got " + std::to_string(n));
  const P3d c = axis.NormalProjectionOfPoint(vertex);
  if (!(c.Distance(vertex) > 0)) throw Error("RegPoly3d::Def: the vertex lies on the axis");
  Poly3d::Def(col, n, filled);
  center_ = c;
  axis_ = StrL3d(c, axis.GetDir());
  radius_ = c.Distance(vertex);
  for (int i = 0; i < n; ++i) points_[static_cast<std::size_t>(i)] = Rotated(vertex, axis, 360.0 * i / n);
  return *this;
}

RegPoly3d& RegPoly3d::Translate(const V3d& v) {
  Poly3d::Translate(v);
  center_ += v;
  axis_.Translate(v);
  return *this;
}

RegPoly3d& RegPoly3d::Rotate(const StrL3d& axis, Real degrees) {
  Poly3d::Rotate(axis, degrees);
  center_ = Rotated(center_, axis, degrees);
  axis_.Rotate(axis, degrees);
  return *this;
}

Circ3d& Circ3d::Def(const Color& col, const P3d& a, const P3d& b, const P3d& c, int n, FilledOrNot filled) {
  const V3d u = b - a, v = c - a, normal = u ^ v;
  const Real n2 = normal.SquaredLength();
  if (!(n2 > 1e-24 * Sqr(u.SquaredLength() + v.SquaredLength())))
    throw Error("Circ3d::Def: the three points are collinear (or coincide), no circle passes through them");
  // circumcentre: a + (|u|² (v × n) + |v|² (n × u)) / (2 |n|²)
  const P3d centre = a + (u.SquaredLength() * (v ^ normal) + v.SquaredLength() * (normal ^ u)) / (2 * n2);
  RegPoly3d::Def(col, a, StrL3d(centre, normal), n, filled);
  return *this;
}

Circ3d& Circ3d::Def(const Color& col, const P3d& p, const StrL3d& axis, int n, FilledOrNot filled) {
  RegPoly3d::Def(col, p, axis, n, filled);
  return *this;
}

void Circ3d::Copy(CubicSpline3d& spline, int from, int to) const {
  Check(from);
  Check(to);
  if (from >= to) throw Error("Circ3d::Copy: needs from < to");
  spline.Def(color_, std::vector<P3d>(points_.begin() + (from - 1), points_.begin() + to));
}

P3d Circ3d::PointOnCircle(Real degrees) const { return Rotated(points_.front(), axis_, degrees); }

}  // namespace og
