/// Projectivity2d: a projective map between two projective scales of the plane (point rows and
/// pencils of lines), fixed by three pairs — the reference elements of the scales in order. It
/// maps elements, finds fixed elements of scales with one carrier, recognises involutions, and
/// generates conics after Steiner: corresponding lines of two projective pencils meet on a conic
/// through both centres; the lines joining corresponding points of two projective point rows
/// envelop a conic touching both carriers.
#pragma once
#include <array>
#include <vector>

#include "og/geo2d/conic.h"
#include "og/projective/proj_scale2d.h"

namespace og {

class Projectivity2d {
 public:
  // The projectivity taking the reference elements of s1 to those of s2 (in order).
  Projectivity2d& Def(const ProjScale2d& s1, const ProjScale2d& s2);
  // The involution on the scale's carrier that swaps A and A1 and takes B to B1 (A, A1, B and
  // A, A1, B1 distinct elements of the scale); og::Error when no involution does it.
  Projectivity2d& DefInvolution(const P2d& A, const P2d& A1, const P2d& B, const P2d& B1);
  Projectivity2d& DefInvolution(const P2d& V, const StrL2d& a, const StrL2d& a1, const StrL2d& b, const StrL2d& b1);

  const ProjScale2d& GetScale1() const { return s1_; }
  const ProjScale2d& GetScale2() const { return s2_; }

  // The image of an element of the first scale; og::Error when the kinds do not fit (MapPoint
  // needs two point rows, MapLine two pencils) or the image point is at infinity.
  P2d MapPoint(const P2d& X) const;
  StrL2d MapLine(const StrL2d& x) const;
  StrL2d MapPointToLine(const P2d& X) const;  // a point row onto a pencil
  P2d MapLineToPoint(const StrL2d& x) const;  // a pencil onto a point row
  // The inverse projectivity (from the second scale to the first).
  Projectivity2d Inverse() const;
  // The image coordinates of the coordinates of an element (ProjScale2d::Coordinates).
  std::array<Real, 2> Map(const std::array<Real, 2>& h) const;

  // Whether both scales have one carrier (the same line or the same centre).
  bool SameCarrier() const;
  // Fixed elements of a projectivity on one carrier: 0, 1 or 2 finite fixed points (MapPoint) or
  // fixed lines; −1 for the identity. og::Error when the carriers differ.
  int FixedPoints(P2d& F1, P2d& F2) const;
  int FixedLines(StrL2d& f1, StrL2d& f2) const;
  // Whether the projectivity is an involution (it equals its inverse); false for other carriers.
  bool IsInvolution() const;

  // Steiner: two pencils give the point x ∩ MapLine( x ), two point rows the line X MapPoint( X ).
  P2d GeneratedPoint(const StrL2d& x) const;
  StrL2d GeneratedLine(const P2d& X) const;
  // The conic they generate; og::Error when the scales are perspective (the line joining the
  // centres, or the point common to the carriers, corresponds to itself) and generate a line or a
  // point, or when the scales are not two pencils or two point rows.
  Conic SteinerConic(const Color& col, int n = 200) const;
  // The lines (x, MapLine( x )) at the pencil's angles from `from` to `to` in n steps, each drawn
  // up to its generated point (pencils); the lines X MapPoint( X ) from t0 to t1 (point rows).
  void DrawLinesOfIncidence(const Color& col, Real from, Real to, int n, ThinOrThick weight) const;

 private:
  void Check(bool rows1, bool rows2, const char* who) const;
  ProjScale2d s1_, s2_;
  std::array<std::array<Real, 2>, 2> m_{{{1, 0}, {0, 1}}};  // coordinates of s1 → coordinates of s2
};

}  // namespace og
