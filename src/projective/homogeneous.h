// Homogeneous coordinates of the projective plane and line, for the projective module's .cpp files:
// points (x : y : w), lines (a : b : c) with a x + b y + c w = 0, 3×3 and 2×2 matrices.
#pragma once
#include <array>
#include <cmath>

#include "og/core/p2d.h"
#include "og/geo2d/str_l2d.h"

namespace og::projective {

using H2 = std::array<Real, 2>;  // a point of a projective line
using H3 = std::array<Real, 3>;  // a point or a line of the projective plane
using M2 = std::array<std::array<Real, 2>, 2>;
using M3 = std::array<std::array<Real, 3>, 3>;

inline H3 Hom(const P2d& p) { return {p.x, p.y, 1}; }
inline H3 Hom(const StrL2d& l) {
  const V2d n = l.GetNormalVector();  // n · (X − P) = 0
  return {n.x, n.y, -(n.x * l.GetPoint().x + n.y * l.GetPoint().y)};
}
inline H3 Cross(const H3& a, const H3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline Real Dot(const H3& a, const H3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Real Norm(const H3& a) { return std::sqrt(Dot(a, a)); }
inline Real Det(const H2& a, const H2& b) { return a[0] * b[1] - a[1] * b[0]; }
inline Real Det(const H3& a, const H3& b, const H3& c) { return Dot(a, Cross(b, c)); }

// Whether a point (x : y : w) is finite, relative to the size of its coordinates.
inline bool IsFinitePoint(const H3& p) {
  const Real size = std::fabs(p[0]) + std::fabs(p[1]);
  return std::isfinite(size) && std::fabs(p[2]) > 1e-14 * size && p[2] != 0;
}
inline P2d Euclidean(const H3& p) { return {p[0] / p[2], p[1] / p[2]}; }
// The line (a : b : c) as an oriented StrL2d; its direction is (b, −a).
inline StrL2d LineOf(const H3& l) {
  const Real n2 = l[0] * l[0] + l[1] * l[1];
  return StrL2d(P2d(-l[0] * l[2] / n2, -l[1] * l[2] / n2), V2d(l[1], -l[0]));
}

M3 Multiply(const M3& a, const M3& b);
H3 Apply(const M3& m, const H3& v);
M3 Transposed(const M3& m);
// The adjugate (the inverse up to the factor det): enough for a projective map.
M3 Adjugate(const M3& m);
Real Determinant(const M3& m);
// Scales the matrix so that its largest entry has absolute value 1.
M3 Normalized(const M3& m);
// The matrix with columns a, b, c.
M3 FromColumns(const H3& a, const H3& b, const H3& c);

M2 Multiply(const M2& a, const M2& b);
H2 Apply(const M2& m, const H2& v);
M2 Adjugate(const M2& m);
// The map of a projective line taking the points (1 : 0), (0 : 1), (1 : 1) to a, b, c;
// singular when two of a, b, c coincide.
M2 FrameMap(const H2& a, const H2& b, const H2& c);

}  // namespace og::projective
