#include "og/descriptive/axonometry.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "og/core/error.h"

namespace og {

Axonometry& Axonometry::Def(const P2d& O, const P2d& X, const P2d& Y, const P2d& Z) {
  const V2d e[3] = {X - O, Y - O, Z - O};
  for (const V2d& v : e)
    if (!std::isfinite(v.x) || !std::isfinite(v.y)) throw Error("Axonometry::Def: an axis image is not finite");
  // The rows of the 2 × 3 map; its kernel is the direction of the rays.
  const V3d row1(e[0].x, e[1].x, e[2].x), row2(e[0].y, e[1].y, e[2].y);
  const V3d k = row1 ^ row2;
  const Real size = row1.Length() * row2.Length();
  if (!(k.Length() > 1e-9 * size) || !(size > 0))
    throw Error("Axonometry::Def: the three axis images lie on one line through the origin's image; that is no picture of space");
  const V3d kn = k.Normalized();
  // right, up: the dual basis to (row1, row2, kn); the rays point away from the viewer, who sees
  // the picture counter-clockwise from right to up.
  const Real det = row1 * (row2 ^ kn);
  right_ = (row2 ^ kn) / det;
  up_ = (kn ^ row1) / det;
  direction_ = (right_ ^ up_) * kn < 0 ? kn : -1.0 * kn;
  // Pohlke from the singular values σ1 ≥ σ2 of the map: the metric it induces on the plane
  // normal to the rays is μ² (I + c cᵀ), μ = σ2 and |c| = cot of the rays' angle with the plane.
  const Real a = row1 * row1, b = row1 * row2, c = row2 * row2;
  const Real mean = 0.5 * (a + c), root = std::sqrt(std::max(0.0, 0.25 * (a - c) * (a - c) + b * b));
  const Real s2 = std::sqrt(std::max(0.0, mean - root));
  scale_ = s2;
  angle_ = Deg(std::atan2(s2, std::sqrt(2 * root)));  // σ1² − σ2² = 2 root, without cancellation
  o_ = O;
  for (int i = 0; i < 3; ++i) e_[i] = e[i];
  return *this;
}

P2d Axonometry::Image(const P3d& P) const { return o_ + P.x * e_[0] + P.y * e_[1] + P.z * e_[2]; }

V2d Axonometry::AxisImage(int i) const {
  if (i < 1 || i > 3) throw Error("Axonometry::AxisImage: the axes are 1, 2, 3, got " + std::to_string(i));
  return e_[i - 1];
}

Real Axonometry::GaussDefect() const {
  // Σ (x + i y)² = Σ (x² − y²) + 2 i Σ x y
  Real re = 0, im = 0, sum = 0;
  for (const V2d& v : e_) re += v.x * v.x - v.y * v.y, im += 2 * v.x * v.y, sum += v.SquaredLength();
  return std::hypot(re, im) / sum;
}

void Axonometry::View(V3d& direction, V3d& right, V3d& up) const {
  direction = direction_;
  right = right_;
  up = up_;
}

}  // namespace og
