#include "og/geo3d/reg_frustum.h"

#include <cmath>

#include "og/core/error.h"

namespace og {

RegFrustum& RegFrustum::Def(const Color& col, Real r1, Real r2, Real height, int n, SolidOrNot solid, const StrL3d& axis) {
  if (n < 3) throw Error("RegFrustum::Def: a regular polygon needs at least 3 vertices");
  if (!(r1 >= 0) || !(r2 >= 0) || !(r1 > 0 || r2 > 0) || !std::isfinite(r1 + r2))
    throw Error("RegFrustum::Def: the radii must not be negative and not both zero");
  if (!(height > 0) || !std::isfinite(height)) throw Error("RegFrustum::Def: the height must be positive");
  const V3d d = axis.GetDir();
  V3d e1 = Xdir - (Xdir * d) * d;
  if (e1.Length() < 1e-9) e1 = Ydir - (Ydir * d) * d;
  e1 = e1.Normalized();
  const V3d e2 = d ^ e1;
  const P3d bottom = axis.GetPoint(), top = bottom + height * d;
  std::vector<P3d> vertices;
  // Ring k of radius r: n vertices, or one apex for r = 0. Returns the index of its first vertex.
  auto ring = [&](const P3d& centre, Real r) {
    const auto first = static_cast<std::uint32_t>(vertices.size());
    if (r == 0) {
      vertices.push_back(centre);
      return first;
    }
    for (int i = 0; i < n; ++i) {
      const Real a = 2 * PI * i / n;
      vertices.push_back(centre + r * (std::cos(a) * e1 + std::sin(a) * e2));
    }
    return first;
  };
  const std::uint32_t b0 = ring(bottom, r1), t0 = ring(top, r2);
  const auto un = static_cast<std::uint32_t>(n);
  auto b = [&](std::uint32_t i) { return r1 == 0 ? b0 : b0 + i % un; };
  auto t = [&](std::uint32_t i) { return r2 == 0 ? t0 : t0 + i % un; };
  std::vector<Face> faces;
  for (std::uint32_t i = 0; i < un; ++i) {
    if (r1 == 0) faces.push_back({b(i), t(i + 1), t(i)});
    else if (r2 == 0) faces.push_back({b(i), b(i + 1), t(i)});
    else faces.push_back({b(i), b(i + 1), t(i + 1), t(i)});
  }
  if (solid == SOLID) {
    Face base, cap;
    for (std::uint32_t i = 0; i < un; ++i) {
      base.push_back(b(un - i));  // counter-clockwise seen from below
      cap.push_back(t(i));
    }
    if (r1 > 0) faces.push_back(base);
    if (r2 > 0) faces.push_back(cap);
  }
  SetGeometry("RegFrustum::Def", std::move(vertices), std::move(faces));
  color_ = col;
  height_ = height;
  r1_ = r1;
  r2_ = r2;
  order_ = n;
  solid_ = solid == SOLID;
  return *this;
}

std::optional<Shape> RegFrustum::NativeShape(ShadeMode mode) const {
  constexpr int kRoundSides = 24;
  const int n = order_;
  if (mode != SMOOTH || n < kRoundSides || !(360.0 / n < crease_degrees_)) return std::nullopt;
  const auto un = static_cast<std::size_t>(n);
  const std::size_t base = 0, top = r1_ > 0 ? un : 1;
  if (vertices_.size() != (r1_ > 0 ? un : 1) + (r2_ > 0 ? un : 1)) return std::nullopt;
  // The vertices as they are now, whatever moved them: the centres of the two rings, and the
  // images of the directions e1, e2 of Def from the first two vertices of a ring.
  const auto centre = [&](std::size_t first) {
    V3d sum;
    for (std::size_t i = 0; i < un; ++i) sum += vertices_[first + i].ToVector();
    return P3d(sum / static_cast<Real>(n));
  };
  const P3d c0 = r1_ > 0 ? centre(base) : vertices_[base];
  const P3d c1 = r2_ > 0 ? centre(top) : vertices_[top];
  const std::size_t ring = r1_ > 0 ? base : top;
  const Real r = r1_ > 0 ? r1_ : r2_;
  const P3d ring_centre = r1_ > 0 ? c0 : c1;
  const Real step = 2 * PI / n;
  const V3d a = vertices_[ring] - ring_centre;
  const V3d b = (vertices_[ring + 1] - ring_centre - std::cos(step) * a) / std::sin(step);
  const V3d e1 = a / r, e2 = b / r, e3 = (c1 - c0) / height_;
  Shape shape{ConeShape{r1_, r2_, height_, solid_}, Mat4::Identity()};
  shape.to_world.m[0] = {e1.x, e2.x, e3.x, c0.x};
  shape.to_world.m[1] = {e1.y, e2.y, e3.y, c0.y};
  shape.to_world.m[2] = {e1.z, e2.z, e3.z, c0.z};
  return shape;
}

}  // namespace og
