#include "og/projective/quadric_polarity.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "og/core/error.h"
#include "og/core/null_space.h"

namespace og {

namespace {

using V4 = std::array<Real, 4>;
using M4 = std::array<std::array<Real, 4>, 4>;

V4 Hom(const P3d& p) { return {p.x, p.y, p.z, 1}; }
V4 Apply(const M4& m, const V4& v) {
  V4 r{};
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) r[i] += m[i][j] * v[j];
  return r;
}
Real Dot(const V4& a, const V4& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; }

// Solves m x = b by Gaussian elimination with partial pivoting; nothing when m is singular
// (relative to its largest entry).
std::optional<V4> Solve(M4 m, V4 b) {
  Real largest = 0;
  for (const auto& row : m)
    for (Real x : row) largest = std::max(largest, std::fabs(x));
  for (std::size_t c = 0; c < 4; ++c) {
    std::size_t pivot = c;
    for (std::size_t r = c + 1; r < 4; ++r)
      if (std::fabs(m[r][c]) > std::fabs(m[pivot][c])) pivot = r;
    if (!(std::fabs(m[pivot][c]) > 1e-13 * largest)) return std::nullopt;
    std::swap(m[c], m[pivot]);
    std::swap(b[c], b[pivot]);
    for (std::size_t r = c + 1; r < 4; ++r) {
      const Real f = m[r][c] / m[c][c];
      for (std::size_t k = c; k < 4; ++k) m[r][k] -= f * m[c][k];
      b[r] -= f * b[c];
    }
  }
  V4 x{};
  for (std::size_t c = 4; c-- > 0;) {
    Real s = b[c];
    for (std::size_t k = c + 1; k < 4; ++k) s -= m[c][k] * x[k];
    x[c] = s / m[c][c];
  }
  return x;
}

// The plane u0 x + u1 y + u2 z + u3 = 0; nothing for the plane at infinity.
std::optional<Plane> PlaneOf(const V4& u) {
  const V3d n(u[0], u[1], u[2]);
  const Real length = n.Length();
  if (!(length > 1e-13 * std::fabs(u[3])) || !(length > 0)) return std::nullopt;
  return Plane(P3d((-u[3] / (length * length)) * n), n);
}

}  // namespace

QuadricPolarity& QuadricPolarity::Def(const std::array<Real, 10>& q) {
  Real norm = 0;
  for (Real x : q) {
    if (!std::isfinite(x)) throw Error("QuadricPolarity::Def: a coefficient is not finite");
    norm = std::max(norm, std::fabs(x));
  }
  if (!(norm > 0)) throw Error("QuadricPolarity::Def: all coefficients are zero, that is no quadric");
  const Real a = q[0], b = q[1], c = q[2], d = q[3] / 2, e = q[4] / 2, f = q[5] / 2, g = q[6] / 2, h = q[7] / 2,
             i = q[8] / 2, j = q[9];
  M4 m{{{a, d, f, g}, {d, b, e, h}, {f, e, c, i}, {g, h, i, j}}};
  Real frobenius = 0;
  for (const auto& row : m)
    for (Real x : row) frobenius += x * x;
  frobenius = std::sqrt(frobenius);
  for (auto& row : m)
    for (Real& x : row) x /= frobenius;
  q_ = m;
  return *this;
}

QuadricPolarity& QuadricPolarity::DefCentral(const P3d& center, Real a, Real b, Real c, int s1, int s2, int s3) {
  if (!(a > 0) || !(b > 0) || !(c > 0) || !std::isfinite(a * b * c))
    throw Error("QuadricPolarity::DefCentral: the semi-axes a, b, c must be positive and finite");
  if (std::abs(s1) != 1 || std::abs(s2) != 1 || std::abs(s3) != 1)
    throw Error("QuadricPolarity::DefCentral: the signs must be +1 or -1");
  if (s1 < 0 && s2 < 0 && s3 < 0) throw Error("QuadricPolarity::DefCentral: -x²/a² - y²/b² - z²/c² = 1 has no real points");
  const Real ka = s1 / (a * a), kb = s2 / (b * b), kc = s3 / (c * c);
  const P3d& m = center;
  return Def({ka, kb, kc, 0, 0, 0, -2 * ka * m.x, -2 * kb * m.y, -2 * kc * m.z,
              ka * m.x * m.x + kb * m.y * m.y + kc * m.z * m.z - 1});
}

QuadricPolarity& QuadricPolarity::Def(const std::array<P3d, 9>& points) {
  std::vector<std::vector<Real>> rows;
  Real size = 1;
  for (const P3d& p : points) size = std::max({size, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  for (const P3d& p : points) {
    const Real x = p.x / size, y = p.y / size, z = p.z / size;
    rows.push_back({x * x, y * y, z * z, x * y, y * z, z * x, x, y, z, 1});
  }
  const NullVectorResult n = NullVector(rows);
  if (n.next < 1e-10) throw Error("QuadricPolarity::Def: the nine points lie on more than one quadric (they are not in general position)");
  const auto& v = n.x;  // coefficients for the scaled coordinates
  const Real s2 = size * size;
  return Def({v[0] / s2, v[1] / s2, v[2] / s2, v[3] / s2, v[4] / s2, v[5] / s2, v[6] / size, v[7] / size, v[8] / size, v[9]});
}

Real QuadricPolarity::Value(const P3d& P) const { return Dot(Hom(P), Apply(q_, Hom(P))); }

bool QuadricPolarity::Contains(const P3d& P, Real tolerance) const {
  const Real s = 1 + P.ToVector().SquaredLength();
  return std::fabs(Value(P)) <= tolerance * s;
}

bool QuadricPolarity::IsRegular() const { return Solve(q_, V4{1, 0, 0, 0}).has_value(); }

Plane QuadricPolarity::PolarPlane(const P3d& P) const {
  const V4 u = Apply(q_, Hom(P));
  const Real size = std::fabs(u[0]) + std::fabs(u[1]) + std::fabs(u[2]) + std::fabs(u[3]);
  if (!(size > 1e-14 * (1 + P.ToVector().Length())))
    throw Error("QuadricPolarity::PolarPlane: the point is a singular point of the quadric (a vertex), it has no polar plane");
  const auto plane = PlaneOf(u);
  if (!plane) throw Error("QuadricPolarity::PolarPlane: the point is the centre of the quadric, its polar plane is the plane at infinity");
  return *plane;
}

std::optional<P3d> QuadricPolarity::TryPole(const Plane& plane) const {
  const V3d& n = plane.GetNormal();
  const V4 u{n.x, n.y, n.z, -(n * plane.GetPoint().ToVector())};
  const auto p = Solve(q_, u);
  if (!p) return std::nullopt;
  const Real size = std::fabs((*p)[0]) + std::fabs((*p)[1]) + std::fabs((*p)[2]);
  if (!(std::fabs((*p)[3]) > 1e-13 * size)) return std::nullopt;
  return P3d((*p)[0] / (*p)[3], (*p)[1] / (*p)[3], (*p)[2] / (*p)[3]);
}

P3d QuadricPolarity::Pole(const Plane& plane) const {
  if (!IsRegular()) throw Error("QuadricPolarity::Pole: the quadric is singular (a cone or cylinder), poles are not unique");
  const auto p = TryPole(plane);
  if (!p) throw Error("QuadricPolarity::Pole: the plane passes through the centre, its pole is at infinity");
  return *p;
}

StrL3d QuadricPolarity::PolarLine(const StrL3d& line) const {
  const Plane a = PolarPlane(line.GetPoint()), b = PolarPlane(line.InBetweenPoint(1));
  const auto l = a.SectionWithPlane(b);
  if (!l) throw Error("QuadricPolarity::PolarLine: the polar line lies at infinity (the line passes through the centre)");
  return *l;
}

bool QuadricPolarity::AreConjugate(const P3d& P, const P3d& R, Real tolerance) const {
  const V4 p = Hom(P), r = Hom(R);
  return std::fabs(Dot(p, Apply(q_, r))) <= tolerance * std::sqrt(Dot(p, p) * Dot(r, r));
}

}  // namespace og
