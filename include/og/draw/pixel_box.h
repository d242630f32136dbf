/// PixelBox: where a frame's item lies in a picture of a given size — its bounding box in pixels
/// (x to the right, y down, (0, 0) the top left corner), line widths included — for the checks
/// that a picture shows what a scene draws (framing, essential items inside the picture).
#pragma once
#include <limits>

#include "og/draw/frame.h"

namespace og {

struct PixelBox {
  Real x1 = std::numeric_limits<Real>::infinity(), y1 = std::numeric_limits<Real>::infinity();
  Real x2 = -std::numeric_limits<Real>::infinity(), y2 = -std::numeric_limits<Real>::infinity();

  bool Empty() const { return !(x1 <= x2 && y1 <= y2); }
  Real Width() const { return Empty() ? 0 : x2 - x1; }
  Real Height() const { return Empty() ? 0 : y2 - y1; }
  // Grows the box to hold the point, or the point with a margin of r pixels on every side.
  void Add(Real x, Real y, Real r = 0);
  void Add(const PixelBox& other);
  // The part inside [0, width] × [0, height] (empty when none).
  PixelBox Clipped(int width, int height) const;
  // Whether the box lies in [0, width] × [0, height], each side allowed `tolerance` pixels out.
  bool InsidePicture(int width, int height, Real tolerance) const;
};

// The bounding box of what the item draws in a width × height picture of the view. Points behind
// a perspective eye are left out (they are not drawn); text is empty here, because its glyphs need
// the font: the render layer's TextGlyphBoxes places them as the renderers do.
PixelBox PixelBoxOf(const Primitive& item, const View& view, int width, int height);

}  // namespace og
