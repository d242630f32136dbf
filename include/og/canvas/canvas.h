/// Canvas: the lecture's drawing canvas — a world window mapped to a viewport of the screen
/// window, a current position (CP) and direction (CD) for relative and turtle drawing, clipping.
/// It draws into the current frame in screen-window pixels: the scene calls
/// xyCoordinates( 0, width, 0, height ) for the screen window.
#pragma once
#include <vector>

#include "og/canvas/real_rect.h"
#include "og/core/color.h"
#include "og/geo2d/fill.h"

namespace og {

class Canvas {
 public:
  explicit Canvas(int width = 640, int height = 480);

  int Width() const { return width_; }
  int Height() const { return height_; }
  void setWindow(Real l, Real r, Real b, Real t);    // throws og::Error for an empty window
  void setViewport(Real l, Real r, Real b, Real t);  // pixels of the screen window
  const RealRect& getWindow() const { return window_; }
  const RealRect& getViewport() const { return viewport_; }
  P2d ToScreen(const P2d& world) const { return map_.Map(world); }

  void setColor(const Color& col) { color_ = col; }
  void setLineWidth(ThinOrThick weight) { weight_ = weight; }

  // current position
  void moveTo(Real x, Real y);
  void moveTo(const P2d& p) { moveTo(p.x, p.y); }
  // a line from CP to (x, y), clipped to the window and mapped to the viewport; CP moves there
  void lineTo(Real x, Real y);
  void lineTo(const P2d& p) { lineTo(p.x, p.y); }
  void moveRel(Real dx, Real dy) { moveTo(cp_.x + dx, cp_.y + dy); }
  void lineRel(Real dx, Real dy) { lineTo(cp_.x + dx, cp_.y + dy); }
  const P2d& getCP() const { return cp_; }

  // turtle: CD in degrees counter-clockwise from the x-axis
  void turnTo(Real angle) { cd_ = angle; }
  void turn(Real angle) { cd_ += angle; }
  void forward(Real dist, bool isVisible);
  Real getCD() const { return cd_; }

  // shapes of lecture 3.4, in world coordinates
  void ngon(int n, Real cx, Real cy, Real radius, Real rotAngle = 0);
  // every vertex of the n-gon joined to every other (n = 5 with the golden ratios: a pentagram in a pentagon)
  void rosette(int n, Real cx, Real cy, Real radius, Real rotAngle = 0);
  // the n-gon star {n/k}: each vertex joined to the k-th next one
  void stellation(int n, int k, Real cx, Real cy, Real radius, Real rotAngle = 0);
  // arc of the circle (centre, radius) from startAngle through sweep degrees (CCW positive)
  void drawArc(const P2d& center, Real radius, Real startAngle, Real sweep);
  void drawCircle(const P2d& center, Real radius) { drawArc(center, radius, 0, 360); }
  void drawPolyline(const std::vector<P2d>& points, bool closed = false);
  // the outline of the viewport, to show tiles
  void drawViewport(const Color& col, ThinOrThick weight) const;

  std::vector<P2d> NgonVertices(int n, Real cx, Real cy, Real radius, Real rotAngle) const;

 private:
  int width_, height_;
  RealRect window_, viewport_;
  RealRect clip_;  // the window with l < r and b < t: a window may be given flipped
  WindowToViewport map_;
  P2d cp_;
  Real cd_ = 0;
  Color color_ = Black;
  ThinOrThick weight_ = THIN;
};

}  // namespace og
