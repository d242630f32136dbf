/// Poly2d: a closed polygon in the plane, outlined or FILLED; vertices indexed from 1.
#pragma once
#include "og/geo2d/l2d.h"

namespace og {

class TextureMap;

class Poly2d : public L2d {
 public:
  Poly2d() = default;
  Poly2d& Def(const Color& col, int n, FilledOrNot filled = EMPTY);
  Poly2d& Def(const Color& col, int n, const P2d points[], FilledOrNot filled = EMPTY);

  bool IsFilled() const { return filled_; }
  Real Area() const;  // signed: positive for counter-clockwise vertices
  P2d Barycenter() const;  // of the vertices

  // EMPTY: the closed outline in the polygon's colour. FILLED: filled, outlined in black with
  // that weight (weight 0: no outline). Shade( ) fills without outline.
  void Draw(ThinOrThick weight = THIN) const override;
  void Shade() const;
  void Outline(const Color& col, ThinOrThick weight) const;
  // Lays the picture on the polygon, an axis-parallel rectangle (og::Error otherwise), with the
  // given opacity; the picture's transparent pixels let the scene show through.
  void ShadeWithTexture(const TextureMap& map, Real opacity = 1) const;

 protected:
  bool filled_ = false;
};

}  // namespace og
