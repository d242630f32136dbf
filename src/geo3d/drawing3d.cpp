#include "og/geo3d/drawing3d.h"

#include <cmath>
#include <vector>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo2d/drawing2d.h"
#include "og/geo3d/str_l3d.h"

namespace og {

namespace {
Real g_offset_factor = 1;
}  // namespace

void ChangeDefaultOffset(Real factor) {
  if (!(factor > 0) || !std::isfinite(factor)) throw Error("ChangeDefaultOffset: the factor must be positive");
  g_offset_factor = factor;
}

Real DefaultOffset() { return STD_OFFSET * g_offset_factor; }

void Zbuffer(bool on_off) { CurrentFrame().SetZbuffer(on_off); }

void StraightLine3d(const Color& col, const P3d& p, const P3d& q, ThinOrThick weight, Real offset) {
  Style style{col, static_cast<float>(weight)};
  style.offset = static_cast<float>(offset);
  CurrentFrame().AddSegment(p, q, style);
}

Real MarkAngle(const Color& col, const P3d& a, const P3d& vertex, const P3d& b, Real r, int n, ThinOrThick weight) {
  const V3d u = a - vertex, v = b - vertex;
  if (!(u.Length() > 0) || !(v.Length() > 0)) throw Error("MarkAngle: a point of a leg coincides with the vertex");
  const Real angle = std::atan2((u ^ v).Length(), u * v);
  const V3d e1 = u.Normalized();
  V3d normal = u ^ v;
  if (normal.Length() < 1e-14) normal = std::fabs(e1.z) < 0.9 ? e1 ^ Zdir : e1 ^ Xdir;  // a straight angle
  const V3d e2 = (normal ^ e1).Normalized();
  const int steps = std::max(n, 8);
  std::vector<P3d> arc;
  for (int i = 0; i <= steps; ++i) {
    const Real t = angle * i / steps;
    arc.push_back(vertex + r * (std::cos(t) * e1 + std::sin(t) * e2));
  }
  CurrentFrame().AddPolyline(std::move(arc), false, Style{col, static_cast<float>(weight)});
  return Deg(angle);
}

void ShowAxes3d(const Color& col, Real x, Real y, Real z) {
  Frame& frame = CurrentFrame();
  const Real ends[3] = {x, y, z};
  const char* names[3] = {"x", "y", "z"};
  const V3d dirs[3] = {Xdir, Ydir, Zdir};
  for (int i = 0; i < 3; ++i) {
    const P3d end = P3d(ends[i] * dirs[i]);
    frame.AddSegment(Origin, end, Style{col, static_cast<float>(THIN)});
    // a small arrow head: two strokes back from the end
    const V3d back = -0.04 * std::fabs(ends[i]) * dirs[i];
    const V3d side = 0.015 * std::fabs(ends[i]) * dirs[(i + 1) % 3];
    const V3d side2 = 0.015 * std::fabs(ends[i]) * dirs[(i + 2) % 3];
    frame.AddPolyline({end + back + side, end, end + back - side}, false, Style{col, static_cast<float>(THIN)});
    frame.AddPolyline({end + back + side2, end, end + back - side2}, false, Style{col, static_cast<float>(THIN)});
    frame.AddText(end + 0.03 * std::fabs(ends[i]) * dirs[i], names[i], kDefaultTextSize, TextAlign::Left, Style{col, 0});
  }
}

P3d& P3d::Rotate(const StrL3d& axis, Real degrees) {
  *this = Rotated(*this, axis, degrees);
  return *this;
}

namespace {
// A unit sphere of 6 rings and 10 sectors, made once: marks are drawn many times a frame.
const Mesh& UnitSphere() {
  static const Mesh sphere = [] {
    constexpr int kRings = 6, kSectors = 10;
    Mesh m;
    for (int i = 0; i <= kRings; ++i) {
      const Real phi = PI * i / kRings;
      for (int j = 0; j <= kSectors; ++j) {
        const Real theta = 2 * PI * j / kSectors;
        const V3d n(std::sin(phi) * std::cos(theta), std::sin(phi) * std::sin(theta), std::cos(phi));
        m.vertices.emplace_back(n);
        m.normals.push_back(n);
      }
    }
    for (std::uint32_t i = 0; i < kRings; ++i)
      for (std::uint32_t j = 0; j < kSectors; ++j) {
        const std::uint32_t a = i * (kSectors + 1) + j, b = a + kSectors + 1;
        m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
      }
    return m;
  }();
  return sphere;
}
}  // namespace

void P3d::Mark(const Color& col, Real r1, Real /*r2*/) const {
  // a small lit sphere: visible from every side and hidden properly by the z-buffer
  if (col.none || !(r1 > 0)) return;
  Mesh mesh = UnitSphere();
  for (P3d& v : mesh.vertices) v = *this + r1 * v.ToVector();
  mesh.style = Style{col, 0};
  mesh.shape = std::make_shared<const Shape>(Shape{SphereShape{*this, r1}, Mat4::Identity()});
  CurrentFrame().items.push_back(std::move(mesh));
}

}  // namespace og
