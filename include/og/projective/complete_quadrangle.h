/// CompleteQuadrangle: four points in general position, their six sides and three diagonal points.
/// On every side, its two vertices, the diagonal point on it and the point where the line of the
/// other two diagonal points meets it are harmonic — the linear construction of the fourth
/// harmonic point. Diagonal points may be at infinity (opposite sides parallel).
#pragma once
#include <array>
#include <optional>

#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/geo2d/fill.h"
#include "og/geo2d/str_l2d.h"

namespace og {

class CompleteQuadrangle {
 public:
  // og::Error when three of the points are collinear (or two coincide).
  CompleteQuadrangle& Def(const P2d& A, const P2d& B, const P2d& C, const P2d& D);

  const P2d& Vertex(int i) const;  // 1 … 4
  // Sides 1 … 6: AB, CD, AC, BD, AD, BC (opposite sides i and i + 1 for odd i).
  StrL2d Side(int i) const;
  // Diagonal points 1 … 3: AB ∩ CD, AC ∩ BD, AD ∩ BC; nothing when the two sides are parallel.
  std::optional<P2d> DiagonalPoint(int i) const;
  // The harmonic partner on side i (1, 3 or 5) of its diagonal point: where the line of the
  // other two diagonal points meets it; nothing when that point is at infinity.
  std::optional<P2d> HarmonicPoint(int side) const;

  // The six sides from t0 to t1 beyond their vertices, the vertices and the diagonal points.
  void Draw(const Color& col, ThinOrThick weight, Real beyond = 0) const;
  void MarkPoints(const Color& vertices, const Color& diagonal, Real r1, Real r2 = 0) const;

 private:
  std::array<P2d, 4> p_{};
};

}  // namespace og
