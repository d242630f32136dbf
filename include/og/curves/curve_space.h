/// CurveSpace: what the spline classes need to know of the plane and of space — the base class
/// (ParamCurve2d or ParamCurve3d), the vector type, and the conversion of points to tuples.
#pragma once
#include <span>
#include <vector>

#include "og/curves/spline_core.h"
#include "og/geo2d/param_curve2d.h"
#include "og/geo3d/param_curve3d.h"

namespace og::curves {

template <class Point>
struct CurveSpace;
/// The plane: the points, vectors and curve base of the 2D splines.
template <>
struct CurveSpace<P2d> {
  using Base = ParamCurve2d;
  using Vector = V2d;
  static constexpr int kDim = 2;
  static Real Get(const P2d& p, int c) { return c == 0 ? p.x : p.y; }
  static P2d Make(const Real* c) { return P2d(c[0], c[1]); }
  static Vector MakeVector(const Real* c) { return V2d(c[0], c[1]); }
};
/// Space: the points, vectors and curve base of the 3D splines.
template <>
struct CurveSpace<P3d> {
  using Base = ParamCurve3d;
  using Vector = V3d;
  static constexpr int kDim = 3;
  static Real Get(const P3d& p, int c) { return c == 0 ? p.x : c == 1 ? p.y : p.z; }
  static P3d Make(const Real* c) { return P3d(c[0], c[1], c[2]); }
  static Vector MakeVector(const Real* c) { return V3d(c[0], c[1], c[2]); }
};

// World units of a tenth of a reference pixel in the current frame's view: the chord tolerance
// of the spline classes' Draw.
Real DrawTolerance();
// Draws a chain in the current frame; non-finite points break it.
void DrawChain(const std::vector<P3d>& points, const Color& col, ThinOrThick weight);
// How many intervals a span needs so that chords stay within `tolerance`, judged from its
// coarse samples (their largest second difference).
int IntervalsFor(std::span<const Real> coarse, int dim, Real tolerance);

}  // namespace og::curves
