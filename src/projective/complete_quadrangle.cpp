#include "og/projective/complete_quadrangle.h"

#include <algorithm>
#include <string>

#include "homogeneous.h"
#include "og/core/error.h"
#include "og/geo2d/drawing2d.h"

namespace og {

using projective::H3;

namespace {

// Vertex indices of the sides AB, CD, AC, BD, AD, BC.
constexpr int kSides[6][2] = {{0, 1}, {2, 3}, {0, 2}, {1, 3}, {0, 3}, {1, 2}};

std::optional<P2d> FiniteOrNothing(const H3& p) {
  if (!projective::IsFinitePoint(p)) return std::nullopt;
  return projective::Euclidean(p);
}

}  // namespace

CompleteQuadrangle& CompleteQuadrangle::Def(const P2d& A, const P2d& B, const P2d& C, const P2d& D) {
  const std::array<P2d, 4> p{A, B, C, D};
  Real size = 0;
  for (const P2d& a : p)
    for (const P2d& b : p) size = std::max(size, a.Distance(b));
  if (!(size > 0) || !std::isfinite(size)) throw Error("CompleteQuadrangle::Def: the four points coincide or are not finite");
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      for (int k = j + 1; k < 4; ++k)
        if (std::fabs(Cross(p[static_cast<std::size_t>(j)] - p[static_cast<std::size_t>(i)],
                            p[static_cast<std::size_t>(k)] - p[static_cast<std::size_t>(i)])) <= 1e-10 * size * size)
          throw Error("CompleteQuadrangle::Def: three of the four points are collinear, they span no quadrangle");
  p_ = p;
  return *this;
}

const P2d& CompleteQuadrangle::Vertex(int i) const {
  if (i < 1 || i > 4) throw Error("CompleteQuadrangle::Vertex: vertices are 1 … 4, got " + std::to_string(i));
  return p_[static_cast<std::size_t>(i - 1)];
}

StrL2d CompleteQuadrangle::Side(int i) const {
  if (i < 1 || i > 6) throw Error("CompleteQuadrangle::Side: sides are 1 … 6, got " + std::to_string(i));
  const auto& s = kSides[i - 1];
  return StrL2d(p_[static_cast<std::size_t>(s[0])], p_[static_cast<std::size_t>(s[1])]);
}

namespace {

H3 DiagonalH(const CompleteQuadrangle& q, int i) {
  return projective::Cross(projective::Hom(q.Side(2 * i - 1)), projective::Hom(q.Side(2 * i)));
}

}  // namespace

std::optional<P2d> CompleteQuadrangle::DiagonalPoint(int i) const {
  if (i < 1 || i > 3) throw Error("CompleteQuadrangle::DiagonalPoint: diagonal points are 1 … 3, got " + std::to_string(i));
  return FiniteOrNothing(DiagonalH(*this, i));
}

std::optional<P2d> CompleteQuadrangle::HarmonicPoint(int side) const {
  if (side != 1 && side != 3 && side != 5)
    throw Error("CompleteQuadrangle::HarmonicPoint: the sides with a diagonal point of their own are 1, 3 and 5, got " + std::to_string(side));
  const int own = (side + 1) / 2;
  const int other1 = own % 3 + 1, other2 = (own + 1) % 3 + 1;
  const H3 line = projective::Cross(DiagonalH(*this, other1), DiagonalH(*this, other2));
  return FiniteOrNothing(projective::Cross(line, projective::Hom(Side(side))));
}

void CompleteQuadrangle::Draw(const Color& col, ThinOrThick weight, Real beyond) const {
  for (int i = 1; i <= 6; ++i) {
    const auto& s = kSides[i - 1];
    const P2d& a = p_[static_cast<std::size_t>(s[0])];
    const P2d& b = p_[static_cast<std::size_t>(s[1])];
    // Each side reaches to its diagonal point when that is finite, else `beyond` past its vertices.
    Real t0 = -beyond, t1 = a.Distance(b) + beyond;
    const StrL2d side = Side(i);
    if (const auto d = DiagonalPoint((i + 1) / 2)) {
      const Real t = side.GetParameter(*d);
      t0 = std::min(t0, t - beyond);
      t1 = std::max(t1, t + beyond);
    }
    side.Draw(col, t0, t1, weight);
  }
}

void CompleteQuadrangle::MarkPoints(const Color& vertices, const Color& diagonal, Real r1, Real r2) const {
  for (const P2d& p : p_) p.Mark(vertices, r1, r2);
  for (int i = 1; i <= 3; ++i)
    if (const auto d = DiagonalPoint(i)) d->Mark(diagonal, r1, r2);
}

}  // namespace og
