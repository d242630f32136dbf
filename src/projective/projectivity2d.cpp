#include "og/projective/projectivity2d.h"

#include <algorithm>
#include <cmath>

#include "homogeneous.h"
#include "og/core/error.h"
#include "og/geo2d/drawing2d.h"

namespace og {

using projective::Apply;
using projective::H2;
using projective::M2;

namespace {

Real NormOf(const M2& m) { return std::max({std::fabs(m[0][0]), std::fabs(m[0][1]), std::fabs(m[1][0]), std::fabs(m[1][1])}); }

// The matrix converting coordinates of `from` into coordinates of `to` (same carrier).
M2 Conversion(const ProjScale2d& from, const ProjScale2d& to) {
  if (!from.IsPointRow()) return {{{1, 0}, {0, 1}}};  // pencils with one centre: directions in both
  const StrL2d& a = from.GetLine();
  const StrL2d& b = to.GetLine();
  return {{{a.GetDir() * b.GetDir(), b.GetParameter(a.GetPoint())}, {0, 1}}};
}

}  // namespace

Projectivity2d& Projectivity2d::Def(const ProjScale2d& s1, const ProjScale2d& s2) {
  // Each scale's frame map takes (1 : 0), (0 : 1), (1 : 1) to its reference elements.
  const M2 f1 = projective::FrameMap(s1.ReferenceCoordinates(1), s1.ReferenceCoordinates(2), s1.ReferenceCoordinates(3));
  const M2 f2 = projective::FrameMap(s2.ReferenceCoordinates(1), s2.ReferenceCoordinates(2), s2.ReferenceCoordinates(3));
  const M2 m = projective::Multiply(f2, projective::Adjugate(f1));
  const Real det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
  if (!(std::fabs(det) > 1e-14 * NormOf(m) * NormOf(m)) || !std::isfinite(det))
    throw Error("Projectivity2d::Def: the three pairs are degenerate (two reference elements of a scale coincide)");
  s1_ = s1;
  s2_ = s2;
  const Real n = NormOf(m);
  m_ = {{{m[0][0] / n, m[0][1] / n}, {m[1][0] / n, m[1][1] / n}}};
  return *this;
}

Projectivity2d& Projectivity2d::DefInvolution(const P2d& A, const P2d& A1, const P2d& B, const P2d& B1) {
  ProjScale2d s1, s2;
  s1.Def(A, A1, B);
  if (!s1.Contains(B1)) throw Error("Projectivity2d::DefInvolution: the four points are not collinear");
  s2.Def(A1, A, B1);
  return Def(s1, s2);  // a projectivity that swaps two elements is an involution
}

Projectivity2d& Projectivity2d::DefInvolution(const P2d& V, const StrL2d& a, const StrL2d& a1, const StrL2d& b,
                                              const StrL2d& b1) {
  ProjScale2d s1, s2;
  s1.Def(V, a, a1, b);
  s2.Def(V, a1, a, b1);
  Def(s1, s2);
  return *this;
}

void Projectivity2d::Check(bool rows1, bool rows2, const char* who) const {
  if (s1_.IsPointRow() != rows1)
    throw Error(std::string("Projectivity2d::") + who + ": the first scale is " + (rows1 ? "a pencil of lines, not a point row" : "a point row, not a pencil of lines"));
  if (s2_.IsPointRow() != rows2)
    throw Error(std::string("Projectivity2d::") + who + ": the second scale is " + (rows2 ? "a pencil of lines, not a point row" : "a point row, not a pencil of lines"));
}

std::array<Real, 2> Projectivity2d::Map(const std::array<Real, 2>& h) const { return Apply(m_, h); }

P2d Projectivity2d::MapPoint(const P2d& X) const {
  Check(true, true, "MapPoint");
  return s2_.PointOf(Map(s1_.Coordinates(X)));
}

StrL2d Projectivity2d::MapLine(const StrL2d& x) const {
  Check(false, false, "MapLine");
  return s2_.LineOf(Map(s1_.Coordinates(x)));
}

StrL2d Projectivity2d::MapPointToLine(const P2d& X) const {
  Check(true, false, "MapPointToLine");
  return s2_.LineOf(Map(s1_.Coordinates(X)));
}

P2d Projectivity2d::MapLineToPoint(const StrL2d& x) const {
  Check(false, true, "MapLineToPoint");
  return s2_.PointOf(Map(s1_.Coordinates(x)));
}

Projectivity2d Projectivity2d::Inverse() const {
  Projectivity2d inverse = *this;
  inverse.s1_ = s2_;
  inverse.s2_ = s1_;
  inverse.m_ = projective::Adjugate(m_);
  return inverse;
}

bool Projectivity2d::SameCarrier() const {
  if (s1_.IsPointRow() != s2_.IsPointRow()) return false;
  if (s1_.IsPointRow())
    return s1_.GetLine().IsParallel(s2_.GetLine(), 1e-12) && s1_.Contains(s2_.GetLine().GetPoint());
  return s1_.GetCenter().IsNear(s2_.GetCenter(), 1e-9 * std::max(1.0, s1_.GetCenter().Distance(Origin2d)));
}

namespace {

// Eigenvectors of a 2×2 matrix: the fixed points of the projective map it is. Returns −1 when it
// is a multiple of the identity.
int FixedCoordinates(const M2& m, H2& f1, H2& f2) {
  const Real n = NormOf(m);
  const Real a = m[0][0] / n, b = m[0][1] / n, c = m[1][0] / n, d = m[1][1] / n;
  if (std::fabs(b) < 1e-13 && std::fabs(c) < 1e-13 && std::fabs(a - d) < 1e-13) return -1;
  const Real trace = a + d, det = a * d - b * c;
  const Real disc = trace * trace / 4 - det;
  if (disc < -1e-14) return 0;
  const Real root = Sqrt(disc);
  int count = 0;
  for (Real lambda : {trace / 2 + root, trace / 2 - root}) {
    // (M − λ I) v = 0: v is perpendicular to the larger row of M − λ I.
    const H2 r0{a - lambda, b}, r1{c, d - lambda};
    const H2& r = std::hypot(r0[0], r0[1]) >= std::hypot(r1[0], r1[1]) ? r0 : r1;
    const H2 v{-r[1], r[0]};
    (count == 0 ? f1 : f2) = v;
    ++count;
    if (root <= 1e-12) break;  // a double fixed point (a parabolic projectivity)
  }
  return count;
}

}  // namespace

int Projectivity2d::FixedPoints(P2d& F1, P2d& F2) const {
  Check(true, true, "FixedPoints");
  if (!SameCarrier()) throw Error("Projectivity2d::FixedPoints: the point rows lie on different lines, there are no fixed points");
  H2 f1{}, f2{};
  const int k = FixedCoordinates(projective::Multiply(Conversion(s2_, s1_), m_), f1, f2);
  if (k <= 0) return k;
  int finite = 0;
  for (int i = 0; i < k; ++i) {
    const H2& f = i == 0 ? f1 : f2;
    if (std::fabs(f[1]) <= 1e-12 * std::fabs(f[0])) continue;  // the point at infinity is fixed
    (finite == 0 ? F1 : F2) = s1_.PointOf(f);
    ++finite;
  }
  return finite;
}

int Projectivity2d::FixedLines(StrL2d& f1, StrL2d& f2) const {
  Check(false, false, "FixedLines");
  if (!SameCarrier()) throw Error("Projectivity2d::FixedLines: the pencils have different centres, there are no fixed lines");
  H2 h1{}, h2{};
  const int k = FixedCoordinates(m_, h1, h2);
  if (k >= 1) f1 = s1_.LineOf(h1);
  if (k == 2) f2 = s1_.LineOf(h2);
  return k;
}

bool Projectivity2d::IsInvolution() const {
  if (!SameCarrier()) return false;
  const M2 m = projective::Multiply(Conversion(s2_, s1_), m_);
  const Real n = NormOf(m);
  const bool identity = std::fabs(m[0][1]) <= 1e-12 * n && std::fabs(m[1][0]) <= 1e-12 * n && std::fabs(m[0][0] - m[1][1]) <= 1e-12 * n;
  return !identity && std::fabs(m[0][0] + m[1][1]) <= 1e-10 * n;
}

P2d Projectivity2d::GeneratedPoint(const StrL2d& x) const {
  const StrL2d y = MapLine(x);
  const auto s = x.Intersection(y);
  if (!s) throw Error("Projectivity2d::GeneratedPoint: the line and its image are parallel, they meet at infinity");
  return *s;
}

StrL2d Projectivity2d::GeneratedLine(const P2d& X) const {
  const P2d Y = MapPoint(X);
  if (X.IsNear(Y, 1e-12 * std::max(1.0, X.Distance(Origin2d))))
    throw Error("Projectivity2d::GeneratedLine: the point corresponds to itself, it joins no line");
  return StrL2d(X, Y);
}

Conic Projectivity2d::SteinerConic(const Color& col, int n) const {
  Conic c;
  if (!s1_.IsPointRow() && !s2_.IsPointRow()) {
    const P2d U = s1_.GetCenter(), V = s2_.GetCenter();
    if (U.IsNear(V, 1e-9)) throw Error("Projectivity2d::SteinerConic: the pencils have one centre, they generate no conic");
    const StrL2d uv(U, V);
    const StrL2d image = MapLine(uv);
    if (image.IsParallel(uv, 1e-10))
      throw Error("Projectivity2d::SteinerConic: the pencils are perspective (the line of the centres corresponds to itself), they generate a straight line");
    P2d five[5] = {U, V, GeneratedPoint(s1_.GetLine(1)), GeneratedPoint(s1_.GetLine(2)), GeneratedPoint(s1_.GetLine(3))};
    return c.Def(col, n, five);
  }
  if (s1_.IsPointRow() && s2_.IsPointRow()) {
    const auto s = s1_.GetLine().Intersection(s2_.GetLine());
    if (!s && s1_.GetLine().Distance(s2_.GetLine().GetPoint()) <= 1e-9)
      throw Error("Projectivity2d::SteinerConic: the point rows lie on one line, they generate no conic");
    if (s && MapPoint(*s).IsNear(*s, 1e-9 * std::max(1.0, s->Distance(Origin2d))))
      throw Error("Projectivity2d::SteinerConic: the point rows are perspective (their common point corresponds to itself), the joining lines pass through one point");
    StrL2d five[5] = {s1_.GetLine(), s2_.GetLine(), GeneratedLine(s1_.GetPoint(1)), GeneratedLine(s1_.GetPoint(2)),
                      GeneratedLine(s1_.GetPoint(3))};
    return c.Def(col, n, five);
  }
  throw Error("Projectivity2d::SteinerConic: a point row and a pencil of lines generate no conic; use two pencils or two point rows");
}

void Projectivity2d::DrawLinesOfIncidence(const Color& col, Real from, Real to, int n, ThinOrThick weight) const {
  if (n < 1) throw Error("Projectivity2d::DrawLinesOfIncidence: at least one line is needed");
  for (int i = 0; i <= n; ++i) {
    const Real t = from + (to - from) * i / n;
    if (!s1_.IsPointRow() && !s2_.IsPointRow()) {
      const StrL2d x = s1_.LineAt(t);
      const StrL2d y = MapLine(x);
      const auto s = x.Intersection(y);
      if (!s) continue;  // the generated point is at infinity
      StraightLine2d(col, s1_.GetCenter(), *s, weight);
      StraightLine2d(col, s2_.GetCenter(), *s, weight);
    } else if (s1_.IsPointRow() && s2_.IsPointRow()) {
      const P2d X = s1_.PointAt(t);
      const auto h = Map(s1_.Coordinates(X));
      if (!(std::fabs(h[1]) > 1e-12 * std::fabs(h[0]))) continue;  // its image is at infinity
      StraightLine2d(col, X, s2_.PointOf(h), weight);
    } else {
      throw Error("Projectivity2d::DrawLinesOfIncidence: needs two pencils or two point rows");
    }
  }
}

}  // namespace og
