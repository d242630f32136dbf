#include "og/canvas/canvas.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "og/canvas/clip_segment.h"
#include "og/core/error.h"
#include "og/core/finite.h"
#include "og/draw/frame.h"

namespace og {

Canvas::Canvas(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw Error("Canvas: the screen window needs a positive size");
  window_ = {0, static_cast<Real>(width), 0, static_cast<Real>(height)};
  viewport_ = window_;
  clip_ = window_;
  map_ = WindowToViewport(window_, viewport_);
}

void Canvas::setWindow(Real l, Real r, Real b, Real t) {
  if (!(r != l) || !(t != b)) throw Error("Canvas::setWindow: the window has no area");
  window_ = {l, r, b, t};
  clip_ = {std::min(l, r), std::max(l, r), std::min(b, t), std::max(b, t)};
  map_ = WindowToViewport(window_, viewport_);
}

void Canvas::setViewport(Real l, Real r, Real b, Real t) {
  viewport_ = {l, r, b, t};
  map_ = WindowToViewport(window_, viewport_);
}

void Canvas::moveTo(Real x, Real y) { cp_ = P2d(x, y); }

void Canvas::lineTo(Real x, Real y) {
  P2d a = cp_, b(x, y);
  cp_ = b;
  if (!clipSegment(a, b, clip_) || color_.none) return;
  const Style style{color_, static_cast<float>(weight_)};
  const P3d from = map_.Map(a), to = map_.Map(b);
  if (!Finite(from) || !Finite(to)) return;  // a gap, as the frame leaves at such points
  // A line that goes on from the end of the last one extends it: one polyline, not many segments.
  Frame& frame = CurrentFrame();
  if (!frame.items.empty()) {
    if (auto* last = std::get_if<Polyline>(&frame.items.back());
        last && !last->closed && last->style == style && last->points.back() == from) {
      last->points.push_back(to);
      return;
    }
  }
  frame.AddSegment(from, to, style);
}

void Canvas::forward(Real dist, bool isVisible) {
  const Real x = cp_.x + dist * std::cos(Arc(cd_)), y = cp_.y + dist * std::sin(Arc(cd_));
  if (isVisible) {
    lineTo(x, y);
  } else {
    moveTo(x, y);
  }
}

std::vector<P2d> Canvas::NgonVertices(int n, Real cx, Real cy, Real radius, Real rotAngle) const {
  if (n < 3) throw Error("Canvas::ngon: an n-gon needs n >= 3, got " + std::to_string(n));
  std::vector<P2d> v;
  for (int i = 0; i < n; ++i) {
    const Real angle = Arc(rotAngle) + 2 * PI * i / n;
    v.emplace_back(cx + radius * std::cos(angle), cy + radius * std::sin(angle));
  }
  return v;
}

void Canvas::ngon(int n, Real cx, Real cy, Real radius, Real rotAngle) {
  drawPolyline(NgonVertices(n, cx, cy, radius, rotAngle), true);
}

void Canvas::rosette(int n, Real cx, Real cy, Real radius, Real rotAngle) {
  const auto v = NgonVertices(n, cx, cy, radius, rotAngle);
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = i + 1; j < v.size(); ++j) {
      moveTo(v[i]);
      lineTo(v[j]);
    }
}

void Canvas::stellation(int n, int k, Real cx, Real cy, Real radius, Real rotAngle) {
  if (k < 1 || 2 * k >= n + (n % 2 == 0 ? 0 : 1)) throw Error("Canvas::stellation: need 1 <= k < n / 2");
  const auto v = NgonVertices(n, cx, cy, radius, rotAngle);
  for (int i = 0; i < n; ++i) {
    moveTo(v[static_cast<std::size_t>(i)]);
    lineTo(v[static_cast<std::size_t>((i + k) % n)]);
  }
}

void Canvas::drawArc(const P2d& center, Real radius, Real startAngle, Real sweep) {
  if (!(radius > 0)) throw Error("Canvas::drawArc: the radius must be positive");
  if (!std::isfinite(startAngle) || !std::isfinite(sweep)) throw Error("Canvas::drawArc: the angles must be finite");
  // More than a full turn draws the circle once; segments of at most 2° keep the arc round, and
  // each is clipped like any other line.
  sweep = std::clamp(sweep, Real(-360), Real(360));
  const int n = std::max(8, static_cast<int>(std::ceil(std::fabs(sweep) / 2)));
  for (int i = 0; i <= n; ++i) {
    const Real a = Arc(startAngle + sweep * i / n);
    const P2d p(center.x + radius * std::cos(a), center.y + radius * std::sin(a));
    if (i == 0) {
      moveTo(p);
    } else {
      lineTo(p);
    }
  }
}

void Canvas::drawPolyline(const std::vector<P2d>& points, bool closed) {
  if (points.empty()) return;
  moveTo(points[0]);
  for (std::size_t i = 1; i < points.size(); ++i) lineTo(points[i]);
  if (closed) lineTo(points[0]);
}

void Canvas::drawViewport(const Color& col, ThinOrThick weight) const {
  const RealRect& v = viewport_;
  CurrentFrame().AddPolyline({P3d(v.l, v.b, 0), P3d(v.r, v.b, 0), P3d(v.r, v.t, 0), P3d(v.l, v.t, 0)}, true,
                             Style{col, static_cast<float>(weight)});
}

}  // namespace og
