/// Collineation2d: a projective map of the plane onto itself (a homography, a regular 3×3 matrix
/// acting on homogeneous coordinates) — from four pairs of points, or as a perspective
/// collineation with centre, axis and one pair. It maps points, lines, polygons, conics, curves
/// and pictures. Points mapped to the line at infinity (the vanishing line's points) have no image.
#pragma once
#include <array>
#include <optional>

#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/geo2d/conic.h"
#include "og/geo2d/l2d.h"
#include "og/geo2d/param_curve2d.h"
#include "og/geo2d/poly2d.h"
#include "og/geo2d/str_l2d.h"

namespace og {

class TextureMap;

class Collineation2d {
 public:
  Collineation2d() = default;  // the identity

  // The collineation taking P[i] to Q[i], i = 0 … 3; og::Error when three of the P or of the Q
  // are collinear (then no collineation, or no unique one, exists).
  Collineation2d& Def(const P2d P[4], const P2d Q[4]);
  // The perspective collineation with centre Z and axis a taking P to P1 (Z, P, P1 collinear;
  // P, P1 not on the axis, not equal to Z). Z on the axis gives an elation. og::Error otherwise.
  Collineation2d& DefPerspective(const P2d& Z, const StrL2d& axis, const P2d& P, const P2d& P1);
  // The matrix m (row-major, acting on (x, y, 1)); og::Error when it is singular.
  Collineation2d& Def(const std::array<std::array<Real, 3>, 3>& m);

  // The image of a point; og::Error when it is at infinity (use TryMap).
  P2d Map(const P2d& p) const;
  std::optional<P2d> TryMap(const P2d& p) const;
  StrL2d Map(const StrL2d& line) const;  // og::Error for a line mapped onto the line at infinity
  Poly2d Map(const Poly2d& poly) const;   // og::Error when a vertex goes to infinity
  // Points with no image become gaps; a segment across the vanishing line becomes the two rays
  // its image consists of (drawn far out).
  L2d Map(const L2d& chain) const;
  Conic Map(const Conic& conic, const Color& col, int n = 200) const;  // drawn in col
  // The line mapped onto the line at infinity, if it is finite (nothing for an affine map).
  std::optional<StrL2d> VanishingLine() const;
  Collineation2d Inverse() const;
  Collineation2d operator*(const Collineation2d& b) const;  // first b, then this
  bool IsAffine() const;  // whether the line at infinity is fixed
  const std::array<std::array<Real, 3>, 3>& Matrix() const { return m_; }

  // The picture laid on the rectangle [x1, x2] × [y1, y2] (as Poly2d::ShadeWithTexture does),
  // mapped: resampled into a picture on the bounding box of its image, transparent outside,
  // fine enough for the current view. og::Error when the rectangle meets the vanishing line.
  void ShadeWithTexture(const TextureMap& map, Real x1, Real x2, Real y1, Real y2, Real opacity = 1) const;

 private:
  std::array<std::array<Real, 3>, 3> m_{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
};

/// The image of a parametrised curve under a collineation, itself a ParamCurve2d (drawn
/// adaptively; the points with no image leave a gap). The curve must outlive it.
class CollineationCurve2d : public ParamCurve2d {
 public:
  CollineationCurve2d& Def(const Color& col, ParamCurve2d& curve, const Collineation2d& map, int n = 200);
  P2d CurvePoint(Real u) override;

 private:
  ParamCurve2d* curve_ = nullptr;
  Collineation2d map_;
};

}  // namespace og
