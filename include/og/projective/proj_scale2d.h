/// ProjScale2d: a projective scale of the plane — a point row on a straight line or a pencil of
/// lines through a point — with three reference elements, the frame of its projective coordinates.
/// Two scales define a Projectivity2d (the reference elements correspond in order).
#pragma once
#include <array>

#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/geo2d/fill.h"
#include "og/geo2d/str_l2d.h"

namespace og {

enum ProjType2d { POINT_ROW, PENCIL_OF_LINES };

class ProjScale2d {
 public:
  // The point row on the line through A, B, C with these reference points; og::Error when two of
  // them coincide or they are not collinear.
  ProjScale2d& Def(const P2d& A, const P2d& B, const P2d& C);
  // The pencil of lines through V with the reference lines a, b, c; og::Error when one of them
  // misses V or two of them coincide.
  ProjScale2d& Def(const P2d& V, const StrL2d& a, const StrL2d& b, const StrL2d& c);
  // The pencil through V with the reference lines VA, VB, VC.
  ProjScale2d& DefPencil(const P2d& V, const P2d& A, const P2d& B, const P2d& C);

  ProjType2d GetType() const { return type_; }
  bool IsPointRow() const { return type_ == POINT_ROW; }
  // The carrier: the line of a point row, the centre of a pencil.
  const StrL2d& GetLine() const { return line_; }
  const P2d& GetCenter() const { return center_; }
  const P2d& GetPoint(int i) const;    // reference points 1 … 3 (point rows)
  const StrL2d& GetLine(int i) const;  // reference lines 1 … 3 (pencils)

  // The element at a natural parameter: the point at signed distance t from the first reference
  // point (point rows), the line through the centre at `degrees` to the x-axis (pencils).
  P2d PointAt(Real t) const;
  StrL2d LineAt(Real degrees) const;
  // Whether an element belongs to the scale (tolerance relative to the scale's size).
  bool Contains(const P2d& X) const;
  bool Contains(const StrL2d& x) const;

  // Homogeneous coordinates (x0 : x1) of an element: (t : 1) for the point at parameter t, (1 : 0)
  // for the point at infinity; (cos φ : sin φ) for the line at angle φ. og::Error for an element
  // of another kind or not of this scale.
  std::array<Real, 2> Coordinates(const P2d& X) const;
  std::array<Real, 2> Coordinates(const StrL2d& x) const;
  std::array<Real, 2> ReferenceCoordinates(int i) const;  // of reference element 1 … 3
  // The point (t : w) (og::Error for the point at infinity, w = 0) or line of the coordinates.
  P2d PointOf(const std::array<Real, 2>& h) const;
  StrL2d LineOf(const std::array<Real, 2>& h) const;

  // The carrier and the reference elements, marked (points) or drawn from t0 to t1 (lines).
  void Draw(const Color& col, Real t0, Real t1, ThinOrThick weight) const;
  void MarkElements(const Color& col, Real r1, Real r2 = 0) const;

 private:
  ProjType2d type_ = POINT_ROW;
  StrL2d line_;          // carrier of a point row, through the first reference point
  P2d center_;           // centre of a pencil
  std::array<P2d, 3> points_{};
  std::array<StrL2d, 3> lines_{};
  Real size_ = 1;        // for tolerances
};

}  // namespace og
