/// BezierSurface and RatBezierSurface: tensor-product Bézier patches of degree (m, n) over
/// [0, 1] × [0, 1] — de Casteljau in both directions, exact partial derivatives and normals,
/// splitting (and enlarging) in u or v, degree elevation, and for the rational kind weights
/// (0 = a control point at infinity). Defined in the handbook's style, the grid size first:
///   BezierSurface Patch;  P3d P[4][4];  …  Patch.Def( Yellow, 30, 30, P );
/// They are ParamSurfaces: Shade, Contour, WireFrame and the rest come with them.
#pragma once
#include <cstddef>

#include "og/freeform/spline_surface.h"

namespace og {
namespace freeform {

/// The Bézier patch of BezierSurface (integral) and RatBezierSurface (rational).
template <bool Rational>
class BezierSurf : public SplineSurface<Rational> {
 public:
  using H = typename SplineSurface<Rational>::H;

  // The handbook's class name starts every error (SetName changes it, as for any ParamSurface).
  BezierSurf() { this->SetName(Rational ? "RatBezierSurface" : "BezierSurface"); }

  // Colour, the n1 × n2 grid Shade uses (as ParamSurface::Def), and the net of (m + 1) × (n + 1)
  // control points net[i][j], i along u; og::Error for fewer than 2 × 2 points, a ragged net, a
  // point that is not finite, weights of another shape or negative ones.
  void Def(const Color& col, int n1, int n2, const Net& net);
  void Def(const Color& col, int n1, int n2, const Net& net, const NetWeights& weights);
  // The same from C arrays: P3d P[M][N] (and Real W[M][N]), or pnum1 × pnum2 points in a row,
  // points[i · pnum2 + j].
  template <std::size_t M, std::size_t N>
  void Def(const Color& col, int n1, int n2, const P3d (&net)[M][N]) {
    Def(col, n1, n2, static_cast<int>(M), static_cast<int>(N), &net[0][0]);
  }
  template <std::size_t M, std::size_t N>
  void Def(const Color& col, int n1, int n2, const P3d (&net)[M][N], const Real (&weights)[M][N]) {
    Def(col, n1, n2, static_cast<int>(M), static_cast<int>(N), &net[0][0], &weights[0][0]);
  }
  void Def(const Color& col, int n1, int n2, int pnum1, int pnum2, const P3d points[], const Real weights[] = nullptr);

  P3d SurfacePoint(Real u, Real v) override;  // de Casteljau; any real u, v (beyond [0, 1] it enlarges)

  int GetDegreeU() const { return this->core_.Rows() - 1; }
  int GetDegreeV() const { return this->core_.Cols() - 1; }
  // Keeps the part over [0, u] × [0, 1] (or, with second_half, over [u, 1] × [0, 1]) as the new
  // patch over [0, 1]², in the same orientation; u outside [0, 1] enlarges it. SplitV likewise.
  void SplitU(Real u, bool second_half = false);
  void SplitV(Real v, bool second_half = false);
  // The same surface with `times` more control rows (columns): degree m + times in u.
  void ElevateDegreeU(int times);
  void ElevateDegreeV(int times);

 private:
  // Every column (row) of the net as a Bézier curve, changed by `change`, back into the net.
  template <class F>
  void ForEachLine(bool columns, F change);
  void Redefine(int rows, int cols, std::vector<H> net);
};

}  // namespace freeform

using BezierSurface = freeform::BezierSurf<false>;
using RatBezierSurface = freeform::BezierSurf<true>;

}  // namespace og
