/// CompleteQuadrilateral: four lines in general position, their six vertices (common points) and
/// three diagonals — the dual of the complete quadrangle. In the pencil through a vertex, the two
/// sides, the diagonal through it and the line to the meet of the other two diagonals are harmonic.
#pragma once
#include <array>
#include <optional>

#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/geo2d/fill.h"
#include "og/geo2d/str_l2d.h"

namespace og {

class CompleteQuadrilateral {
 public:
  // og::Error when three of the lines pass through one point or two are parallel.
  CompleteQuadrilateral& Def(const StrL2d& a, const StrL2d& b, const StrL2d& c, const StrL2d& d);

  const StrL2d& Side(int i) const;  // 1 … 4
  // Vertices 1 … 6: a∩b, c∩d, a∩c, b∩d, a∩d, b∩c (opposite vertices i and i + 1 for odd i).
  P2d Vertex(int i) const;
  // Diagonals 1 … 3 join opposite vertices: (a∩b)(c∩d), (a∩c)(b∩d), (a∩d)(b∩c).
  StrL2d Diagonal(int i) const;
  // The triangle of the diagonals: the meet of diagonals i and j (nothing when they are parallel).
  std::optional<P2d> DiagonalMeet(int i, int j) const;

  void Draw(const Color& sides, const Color& diagonals, ThinOrThick weight, Real beyond = 1) const;
  void MarkVertices(const Color& col, Real r1, Real r2 = 0) const;

 private:
  std::array<StrL2d, 4> l_{};
  std::array<P2d, 6> v_{};
};

}  // namespace og
