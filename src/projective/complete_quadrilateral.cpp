#include "og/projective/complete_quadrilateral.h"

#include <algorithm>
#include <string>

#include "homogeneous.h"
#include "og/core/error.h"

namespace og {

namespace {

constexpr int kVertices[6][2] = {{0, 1}, {2, 3}, {0, 2}, {1, 3}, {0, 3}, {1, 2}};

}  // namespace

CompleteQuadrilateral& CompleteQuadrilateral::Def(const StrL2d& a, const StrL2d& b, const StrL2d& c, const StrL2d& d) {
  const std::array<StrL2d, 4> l{a, b, c, d};
  std::array<P2d, 6> v{};
  Real size = 1;
  for (int i = 0; i < 6; ++i) {
    const auto& k = kVertices[i];
    const auto s = l[static_cast<std::size_t>(k[0])].Intersection(l[static_cast<std::size_t>(k[1])]);
    if (!s || l[static_cast<std::size_t>(k[0])].IsParallel(l[static_cast<std::size_t>(k[1])], 1e-12))
      throw Error("CompleteQuadrilateral::Def: two of the four lines are parallel (or coincide); four lines in general position are needed");
    v[static_cast<std::size_t>(i)] = *s;
    size = std::max({size, std::fabs(s->x), std::fabs(s->y)});
  }
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 6; ++j) {
      const auto& k = kVertices[j];
      if (k[0] == i || k[1] == i) continue;
      if (l[static_cast<std::size_t>(i)].Distance(v[static_cast<std::size_t>(j)]) <= 1e-10 * size)
        throw Error("CompleteQuadrilateral::Def: three of the four lines pass through one point, they span no quadrilateral");
    }
  l_ = l;
  v_ = v;
  return *this;
}

const StrL2d& CompleteQuadrilateral::Side(int i) const {
  if (i < 1 || i > 4) throw Error("CompleteQuadrilateral::Side: sides are 1 … 4, got " + std::to_string(i));
  return l_[static_cast<std::size_t>(i - 1)];
}

P2d CompleteQuadrilateral::Vertex(int i) const {
  if (i < 1 || i > 6) throw Error("CompleteQuadrilateral::Vertex: vertices are 1 … 6, got " + std::to_string(i));
  return v_[static_cast<std::size_t>(i - 1)];
}

StrL2d CompleteQuadrilateral::Diagonal(int i) const {
  if (i < 1 || i > 3) throw Error("CompleteQuadrilateral::Diagonal: diagonals are 1 … 3, got " + std::to_string(i));
  return StrL2d(Vertex(2 * i - 1), Vertex(2 * i));
}

std::optional<P2d> CompleteQuadrilateral::DiagonalMeet(int i, int j) const {
  if (i == j) throw Error("CompleteQuadrilateral::DiagonalMeet: two different diagonals are needed");
  return Diagonal(i).Intersection(Diagonal(j));
}

void CompleteQuadrilateral::Draw(const Color& sides, const Color& diagonals, ThinOrThick weight, Real beyond) const {
  // Every side spans its three vertices, every diagonal its two vertices, each prolonged by `beyond`.
  for (int i = 0; i < 4; ++i) {
    const StrL2d& s = l_[static_cast<std::size_t>(i)];
    Real t0 = 1e300, t1 = -1e300;
    for (int j = 0; j < 6; ++j)
      if (kVertices[j][0] == i || kVertices[j][1] == i) {
        const Real t = s.GetParameter(v_[static_cast<std::size_t>(j)]);
        t0 = std::min(t0, t), t1 = std::max(t1, t);
      }
    s.Draw(sides, t0 - beyond, t1 + beyond, weight);
  }
  for (int i = 1; i <= 3; ++i) {
    const StrL2d d = Diagonal(i);
    Real t0 = std::min(0.0, d.GetParameter(Vertex(2 * i))), t1 = std::max(0.0, d.GetParameter(Vertex(2 * i)));
    for (int j = 1; j <= 3; ++j)
      if (j != i)
        if (const auto m = DiagonalMeet(i, j)) {
          const Real t = d.GetParameter(*m);
          t0 = std::min(t0, t), t1 = std::max(t1, t);
        }
    d.Draw(diagonals, t0 - beyond, t1 + beyond, weight);
  }
}

void CompleteQuadrilateral::MarkVertices(const Color& col, Real r1, Real r2) const {
  for (const P2d& p : v_) p.Mark(col, r1, r2);
}

}  // namespace og
