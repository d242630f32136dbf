#include "og/draw/pixel_box.h"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

namespace og {

void PixelBox::Add(Real x, Real y, Real r) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  x1 = std::min(x1, x - r);
  y1 = std::min(y1, y - r);
  x2 = std::max(x2, x + r);
  y2 = std::max(y2, y + r);
}

void PixelBox::Add(const PixelBox& other) {
  if (other.Empty()) return;
  Add(other.x1, other.y1);
  Add(other.x2, other.y2);
}

PixelBox PixelBox::Clipped(int width, int height) const {
  PixelBox b;
  if (Empty()) return b;
  b.x1 = std::max<Real>(x1, 0);
  b.y1 = std::max<Real>(y1, 0);
  b.x2 = std::min<Real>(x2, width);
  b.y2 = std::min<Real>(y2, height);
  return b.Empty() ? PixelBox() : b;
}

bool PixelBox::InsidePicture(int width, int height, Real tolerance) const {
  return Empty() || (x1 >= -tolerance && y1 >= -tolerance && x2 <= width + tolerance && y2 <= height + tolerance);
}

namespace {

// Projects world points into the picture; points behind a perspective eye give nothing.
class Projector {
 public:
  Projector(const View& view, int width, int height)
      : to_clip_(view.WorldToClip(width, height)), width_(width), height_(height) {}

  void Add(const P3d& p, Real r, PixelBox& box) const {
    const Vec4 c = to_clip_.Apply(p);
    if (!(c.w > 0)) return;
    box.Add((c.x / c.w + 1) * 0.5 * width_, (1 - c.y / c.w) * 0.5 * height_, r);
  }

 private:
  Mat4 to_clip_;
  int width_, height_;
};

Real HalfWidth(const Style& style, int height) {
  const Real half = style.weight * height / kReferenceHeight / 2;
  return std::isfinite(half) && half > 0 ? half : 0;
}

// An arc of the plane z = 0 through points a quarter of a degree apart, ends included (a 2D view
// maps it affinely, a camera in perspective does not, so its extremes are found by sampling).
void AddArc(const CircleArc& a, const Projector& project, Real r, PixelBox& box) {
  const Real sweep = std::clamp(a.sweep, -2 * PI, 2 * PI);
  const int n = std::max(8, static_cast<int>(std::ceil(std::fabs(sweep) / Arc(0.25))));
  for (int k = 0; k <= n; ++k) {
    const Real t = a.start + sweep * k / n;
    project.Add(P3d(a.center.x + a.radius * std::cos(t), a.center.y + a.radius * std::sin(t), 0), r, box);
  }
  if (a.filled && !a.IsFullCircle()) project.Add(P3d(a.center.x, a.center.y, 0), r, box);  // a sector's apex
}

}  // namespace

PixelBox PixelBoxOf(const Primitive& item, const View& view, int width, int height) {
  PixelBox box;
  const Projector project(view, width, height);
  std::visit(
      [&](const auto& p) {
        using T = std::decay_t<decltype(p)>;
        const Real r = HalfWidth(p.style, height);
        if constexpr (std::is_same_v<T, Polyline>) {
          for (const P3d& q : p.points) project.Add(q, r, box);
        } else if constexpr (std::is_same_v<T, FilledPolygon>) {
          for (const auto& loop : p.loops)
            for (const P3d& q : loop) project.Add(q, 0, box);
        } else if constexpr (std::is_same_v<T, CircleArc>) {
          AddArc(p, project, p.filled ? 0 : r, box);
        } else if constexpr (std::is_same_v<T, Mesh>) {
          for (const P3d& q : p.vertices) project.Add(q, 0, box);
        } else if constexpr (std::is_same_v<T, PixelImage>) {
          for (const Real x : {p.x1, p.x2})
            for (const Real y : {p.y1, p.y2}) project.Add(P3d(x, y, 0), 0, box);
        }
      },
      item);
  return box;
}

}  // namespace og
