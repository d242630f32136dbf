/// Rect2d: a rectangle of given width and height, lower left vertex at the origin until moved.
#pragma once
#include "og/geo2d/poly2d.h"

namespace og {

class Rect2d : public Poly2d {
 public:
  // Throws og::Error for a width or height that is not positive.
  Rect2d& Def(const Color& col, Real width, Real height, FilledOrNot filled = EMPTY);
  Real GetWidth() const { return width_; }
  Real GetHeight() const { return height_; }

 private:
  Real width_ = 1, height_ = 1;
};

}  // namespace og
