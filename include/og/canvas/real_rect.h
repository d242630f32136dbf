// RealRect and IntRect: aligned rectangles (left, right, bottom, top) for world windows and
// viewports, and the window-to-viewport mapping of the lecture "More Drawing Tools" (3.2).
#pragma once
#include <vector>

#include "og/core/p2d.h"

namespace og {
/// A rectangle in world coordinates (left, right, bottom, top).
struct RealRect {
  Real l = 0, r = 1, b = 0, t = 1;
  Real Width() const { return r - l; }
  Real Height() const { return t - b; }
  Real Aspect() const { return Width() / Height(); }  // width / height
  bool Contains(const P2d& p) const { return p.x >= l && p.x <= r && p.y >= b && p.y <= t; }
};
/// A rectangle in pixels (left, right, bottom, top).
struct IntRect {
  int l = 0, r = 640, b = 0, t = 480;
  int Width() const { return r - l; }
  int Height() const { return t - b; }
};

/// sx = A x + C, sy = B y + D: maps the window's corners to the viewport's corners.
class WindowToViewport {
 public:
  WindowToViewport() = default;
  // Throws og::Error for an empty window.
  WindowToViewport(const RealRect& window, const RealRect& viewport);
  P2d Map(const P2d& world) const { return {a_ * world.x + c_, b_ * world.y + d_}; }
  P2d Unmap(const P2d& screen) const { return {(screen.x - c_) / a_, (screen.y - d_) / b_}; }
  Real A() const { return a_; }
  Real B() const { return b_; }

 private:
  Real a_ = 1, b_ = 1, c_ = 0, d_ = 0;
};

// The extent (bounding box) of points, for an automatic world window; throws og::Error when empty.
RealRect Extent(const std::vector<P2d>& points);
// The largest viewport in a screen of w × h pixels with the window's aspect ratio, at the lower
// left (the lecture's reshape function) or centred.
RealRect MatchedViewport(Real window_aspect, int w, int h, bool centred = false);
// A zoomed or panned window: scaled by `zoom` about its centre, then moved by (dx, dy).
RealRect ZoomPan(const RealRect& window, Real zoom, Real dx = 0, Real dy = 0);

}  // namespace og
