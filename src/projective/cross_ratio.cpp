#include "og/projective/cross_ratio.h"

#include <algorithm>
#include <array>
#include <limits>

#include "homogeneous.h"
#include "og/core/error.h"

namespace og {

namespace {

constexpr Real kInfinity = std::numeric_limits<Real>::infinity();

// The ratio of two products that both may vanish: 0/0 is the undefined case of three equal elements.
Real Ratio(Real numerator, Real denominator, const char* who) {
  const Real size = std::fabs(numerator) + std::fabs(denominator);
  if (!(size > 0) || !std::isfinite(size))
    throw Error(std::string(who) + ": three of the four elements coincide, the cross ratio is undefined");
  if (denominator == 0) return kInfinity;
  return numerator / denominator;
}

// Parameters of collinear points along the line of the two farthest of them, relative to its
// length; og::Error when the points are not collinear or all coincide.
template <class Point>
std::array<Real, 4> LineParameters(const std::array<Point, 4>& p, const char* who) {
  std::size_t i0 = 0, j0 = 1;
  Real longest = -1;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j)
      if (p[i].Distance(p[j]) > longest) longest = p[i].Distance(p[j]), i0 = i, j0 = j;
  if (!(longest > 0) || !std::isfinite(longest))
    throw Error(std::string(who) + ": the four points coincide (or are not finite)");
  const auto dir = (p[j0] - p[i0]) / longest;
  std::array<Real, 4> t{};
  for (std::size_t k = 0; k < 4; ++k) {
    const auto v = p[k] - p[i0];
    t[k] = (v * dir) / longest;
    const auto off = v - (v * dir) * dir;
    if (off.Length() > 1e-9 * longest) throw Error(std::string(who) + ": the four points are not collinear");
  }
  return t;
}

Real CrossRatioOf(const std::array<Real, 4>& t, const char* who) {
  return Ratio((t[2] - t[0]) * (t[3] - t[1]), (t[2] - t[1]) * (t[3] - t[0]), who);
}

// The lines of a pencil as points (cos φ : sin φ) of a projective line, or, for parallel lines,
// as (offset : 1); og::Error when they are not lines of one pencil.
template <std::size_t N>
std::array<projective::H2, N> PencilCoordinates(const std::array<StrL2d, N>& l, const char* who) {
  using projective::H3;
  std::array<projective::H2, N> h{};
  bool all_parallel = true;
  for (std::size_t i = 1; i < N; ++i) all_parallel = all_parallel && l[0].IsParallel(l[i], 1e-12);
  if (all_parallel) {
    for (std::size_t i = 0; i < N; ++i) h[i] = {l[0].OrientedDistance(l[i].GetPoint()), 1};
    return h;
  }
  // The common point of the two least parallel lines, then every line must pass through it.
  std::size_t a = 0, b = 1;
  Real best = -1;
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = i + 1; j < N; ++j)
      if (std::fabs(Cross(l[i].GetDir(), l[j].GetDir())) > best) best = std::fabs(Cross(l[i].GetDir(), l[j].GetDir())), a = i, b = j;
  const P2d V = *l[a].Intersection(l[b]);
  Real scale = 1;
  for (const StrL2d& line : l) scale = std::max(scale, line.GetPoint().Distance(V));
  for (std::size_t i = 0; i < N; ++i) {
    if (l[i].Distance(V) > 1e-9 * scale) throw Error(std::string(who) + ": the lines do not pass through one point");
    h[i] = {l[i].GetDir().x, l[i].GetDir().y};
  }
  return h;
}

Real CrossRatioOf(const std::array<projective::H2, 4>& h, const char* who) {
  using projective::Det;
  return Ratio(Det(h[0], h[2]) * Det(h[1], h[3]), Det(h[1], h[2]) * Det(h[0], h[3]), who);
}

}  // namespace

Real CrossRatio(Real a, Real b, Real c, Real d) { return CrossRatioOf(std::array<Real, 4>{a, b, c, d}, "CrossRatio"); }

Real CrossRatio(const P2d& A, const P2d& B, const P2d& C, const P2d& D) {
  return CrossRatioOf(LineParameters<P2d>({A, B, C, D}, "CrossRatio"), "CrossRatio");
}

Real CrossRatio(const P3d& A, const P3d& B, const P3d& C, const P3d& D) {
  return CrossRatioOf(LineParameters<P3d>({A, B, C, D}, "CrossRatio"), "CrossRatio");
}

Real CrossRatio(const StrL2d& a, const StrL2d& b, const StrL2d& c, const StrL2d& d) {
  return CrossRatioOf(PencilCoordinates<4>({a, b, c, d}, "CrossRatio"), "CrossRatio");
}

Real HarmonicConjugate(Real a, Real b, Real c) {
  const Real scale = std::max({std::fabs(a), std::fabs(b), std::fabs(c), std::fabs(b - a)});
  if (!(std::fabs(b - a) > 1e-14 * scale)) throw Error("HarmonicConjugate: the points A and B coincide");
  if (std::fabs(c - a) <= 1e-14 * scale || std::fabs(c - b) <= 1e-14 * scale)
    throw Error("HarmonicConjugate: C coincides with A or B, its harmonic conjugate is C itself");
  const Real denominator = 2 * c - a - b;
  if (std::fabs(denominator) <= 1e-12 * std::fabs(b - a))
    throw Error("HarmonicConjugate: C is the midpoint of AB, its harmonic conjugate is the point at infinity");
  return ((c - a) * b + (c - b) * a) / denominator;
}

namespace {

template <class Point>
Point HarmonicConjugateOf(const Point& A, const Point& B, const Point& C) {
  const Real length = A.Distance(B);
  if (!(length > 0)) throw Error("HarmonicConjugate: the points A and B coincide");
  const auto dir = (B - A) / length;
  const auto v = C - A;
  if ((v - (v * dir) * dir).Length() > 1e-9 * std::max(length, v.Length()))
    throw Error("HarmonicConjugate: the points A, B, C are not collinear");
  const Real d = HarmonicConjugate(0, 1, (v * dir) / length);
  return A + (d * length) * dir;
}

}  // namespace

P2d HarmonicConjugate(const P2d& A, const P2d& B, const P2d& C) { return HarmonicConjugateOf(A, B, C); }
P3d HarmonicConjugate(const P3d& A, const P3d& B, const P3d& C) { return HarmonicConjugateOf(A, B, C); }

StrL2d HarmonicConjugate(const StrL2d& a, const StrL2d& b, const StrL2d& c) {
  const auto h = PencilCoordinates<3>({a, b, c}, "HarmonicConjugate");
  using projective::Det;
  const Real ac = Det(h[0], h[2]), bc = Det(h[1], h[2]);
  const Real size = std::hypot(h[0][0], h[0][1]) * std::hypot(h[1][0], h[1][1]);
  if (!(std::fabs(Det(h[0], h[1])) > 1e-14 * size)) throw Error("HarmonicConjugate: the lines a and b coincide");
  if (std::fabs(ac) <= 1e-14 * size || std::fabs(bc) <= 1e-14 * size)
    throw Error("HarmonicConjugate: c coincides with a or b, its harmonic conjugate is c itself");
  // With c = α a + β b, the harmonic conjugate is α a − β b.
  const Real alpha = Det(h[2], h[1]) / Det(h[0], h[1]), beta = Det(h[0], h[2]) / Det(h[0], h[1]);
  const projective::H2 d{alpha * h[0][0] - beta * h[1][0], alpha * h[0][1] - beta * h[1][1]};
  if (a.IsParallel(b, 1e-12) && a.IsParallel(c, 1e-12)) {
    if (!(std::fabs(d[1]) > 1e-14 * std::fabs(d[0])))
      throw Error("HarmonicConjugate: c is midway between the parallels a and b, its harmonic conjugate is the line at infinity");
    return a.GetParallel(d[0] / d[1]);
  }
  const P2d V = *a.Intersection(b);
  return StrL2d(V, V2d(d[0], d[1]));
}

}  // namespace og
