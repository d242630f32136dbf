#include "og/descriptive/shadow.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "../geo3d/zero_set.h"
#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/drawing3d.h"
#include "og/geo3d/param_surface.h"

namespace og {

namespace {

std::string Str(const P3d& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%g, %g, %g)", p.x, p.y, p.z);
  return text;
}

// Unit vectors e1, e2 spanning the plane, e1 × e2 = n.
void PlaneBasis(const V3d& n, V3d& e1, V3d& e2) {
  const V3d helper = std::fabs(n.x) < 0.6 ? V3d(1, 0, 0) : V3d(0, 1, 0);
  e1 = (helper ^ n).Normalized();
  e2 = n ^ e1;
}

// The convex hull of points in a plane (Andrew's monotone chain), counter-clockwise about n.
std::vector<P3d> ConvexHull(const std::vector<P3d>& points, const V3d& n) {
  V3d e1, e2;
  PlaneBasis(n, e1, e2);
  struct Item {
    Real x, y;
    P3d p;
  };
  std::vector<Item> items;
  for (const P3d& p : points) items.push_back({p.ToVector() * e1, p.ToVector() * e2, p});
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  const auto cross = [](const Item& o, const Item& a, const Item& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<Item> hull(2 * items.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], items[i]) <= 0) --k;
    hull[k++] = items[i];
  }
  for (std::size_t i = items.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], items[i]) <= 0) --k;
    hull[k++] = items[i];
  }
  std::vector<P3d> outline;
  for (std::size_t i = 0; i + 1 < k; ++i) outline.push_back(hull[i].p);
  return outline;
}

}  // namespace

Shadow::Shadow(const ShadowLight& light, const Plane& receiver) : light_(light), receiver_(receiver) {
  const V3d n = receiver.GetNormal();
  if (!light.central) {
    if (!(light.direction.Length() > 0)) throw Error("Shadow: the parallel light has no direction");
    if (std::fabs(n * light.direction.Normalized()) < 1e-9)
      throw Error("Shadow: the light rays are parallel to the receiving plane, which then gets no shadow");
  } else if (receiver.Distance(light.position) < 1e-9 * (1 + light.position.ToVector().Length())) {
    throw Error("Shadow: the central light " + Str(light.position) + " lies on the receiving plane");
  }
}

P3d Shadow::OfPoint(const P3d& p) const {
  const V3d n = receiver_.GetNormal();
  const auto shadow = light_.OnPlane(p, n, n * receiver_.GetPoint().ToVector());
  if (!shadow)
    throw Error("Shadow::OfPoint: the point " + Str(p) + " does not lie between the light and the receiving plane");
  return *shadow;
}

std::array<P3d, 2> Shadow::OfSegment(const P3d& a, const P3d& b) const { return {OfPoint(a), OfPoint(b)}; }

std::vector<P3d> Shadow::OfPolygon(const std::vector<P3d>& polygon) const {
  std::vector<P3d> shadow;
  shadow.reserve(polygon.size());
  for (const P3d& p : polygon) shadow.push_back(OfPoint(p));
  return shadow;
}

std::vector<P3d> Shadow::OfPolyhedron(const O3d& solid) const {
  if (solid.Vertices().empty()) throw Error("Shadow::OfPolyhedron: the polyhedron has no vertices");
  if (light_.central && IsInside(solid, light_.position))
    throw Error("Shadow::OfPolyhedron: the central light " + Str(light_.position) +
                " lies inside the polyhedron, which then darkens everything");
  return ConvexHull(OfPolygon(solid.Vertices()), receiver_.GetNormal());
}

Conic3d Shadow::OfSphere(const P3d& center, Real radius, const Color& col, int points) const {
  if (!(radius > 0) || !std::isfinite(radius)) throw Error("Shadow::OfSphere: the radius must be positive");
  // The contour of the sphere seen from the light: a great circle normal to the light (parallel)
  // or the circle where the tangent cone from the light point touches it (central).
  P3d contour_center = center;
  Real contour_radius = radius;
  V3d axis = light_.direction.Normalized();
  if (light_.central) {
    const V3d d = center - light_.position;
    const Real distance = d.Length();
    if (!(distance > radius))
      throw Error("Shadow::OfSphere: the central light " + Str(light_.position) + " lies inside the sphere");
    axis = -1.0 * d / distance;
    // The touching circle lies where the tangents from the light meet the sphere: r²/distance
    // from the centre toward the light, with radius r·sqrt(1 − r²/distance²).
    contour_center = center + (radius * radius / distance) * axis;
    contour_radius = radius * std::sqrt(1 - radius * radius / (distance * distance));
  }
  V3d e1, e2;
  PlaneBasis(axis, e1, e2);
  P3d five[5];
  for (int k = 0; k < 5; ++k) {
    const Real angle = 2 * PI * k / 5;
    five[k] = OfPoint(contour_center + contour_radius * (std::cos(angle) * e1 + std::sin(angle) * e2));
  }
  Conic3d conic;
  conic.Def(col, points, five);
  return conic;
}

void Shadow::Shade(const std::vector<P3d>& shadow, const Color& col) const {
  if (shadow.size() < 3 || col.none) return;
  // A little toward the light's side, so that the receiver's own face does not cover it.
  const V3d n = receiver_.GetNormal();
  const V3d up = light_.TowardLight(shadow.front()) * n > 0 ? n : -1.0 * n;
  std::vector<P3d> lifted;
  for (const P3d& p : shadow) lifted.push_back(p + (2 * DefaultOffset()) * up);
  CurrentFrame().AddPolygon(std::move(lifted), Style{col});
}

bool IsInside(const O3d& solid, const P3d& p) {
  Real total = 0;
  const auto& v = solid.Vertices();
  for (const O3d::Face& face : solid.Faces())
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      total += SolidAngle(v[face[0]] - p, v[face[k]] - p, v[face[k + 1]] - p);
  return std::fabs(total) > 2 * PI;  // 4π inside, 0 outside
}

namespace {

// n · (the unit direction toward the light) at (u, v): zero on the self-shadow boundary.
Real Facing(ParamSurface& surface, const ShadowLight& light, Real u, Real v) {
  const P3d p = surface.Point(u, v);
  return surface.Normal(u, v) * light.TowardLight(p);
}

// Newton steps along the gradient of the facing function, from a point the grid search found.
P2d Refine(ParamSurface& surface, const ShadowLight& light, P2d uv) {
  const Real hu = 1e-6 * (surface.u2 - surface.u1), hv = 1e-6 * (surface.v2 - surface.v1);
  for (int step = 0; step < 8; ++step) {
    const Real f = Facing(surface, light, uv.x, uv.y);
    if (std::fabs(f) < 1e-14) break;
    const Real fu = (Facing(surface, light, uv.x + hu, uv.y) - Facing(surface, light, uv.x - hu, uv.y)) / (2 * hu);
    const Real fv = (Facing(surface, light, uv.x, uv.y + hv) - Facing(surface, light, uv.x, uv.y - hv)) / (2 * hv);
    const Real g = fu * fu + fv * fv;
    if (!(g > 0) || !std::isfinite(g)) break;
    const P2d next(std::clamp(uv.x - f * fu / g, surface.u1, surface.u2), std::clamp(uv.y - f * fv / g, surface.v1, surface.v2));
    if (!std::isfinite(next.x) || !std::isfinite(next.y)) break;
    uv = next;
  }
  return uv;
}

}  // namespace

std::vector<std::vector<P2d>> SelfShadowBoundary(ParamSurface& surface, const ShadowLight& light) {
  auto chains = detail::ZeroSetChains([&](Real u, Real v) { return Facing(surface, light, u, v); }, surface.u1,
                                      surface.u2, surface.v1, surface.v2, 2 * surface.GetN1() - 1,
                                      2 * surface.GetN2() - 1);
  for (auto& chain : chains)
    for (P2d& uv : chain) uv = Refine(surface, light, uv);
  return chains;
}

std::vector<std::vector<P3d>> SelfShadowBoundaryPoints(ParamSurface& surface, const ShadowLight& light) {
  std::vector<std::vector<P3d>> result;
  for (const auto& chain : SelfShadowBoundary(surface, light)) {
    std::vector<P3d> points;
    points.reserve(chain.size());
    for (const P2d& uv : chain) points.push_back(surface.Point(uv.x, uv.y));
    result.push_back(std::move(points));
  }
  return result;
}

void DrawSelfShadowBoundary(ParamSurface& surface, const ShadowLight& light, const Color& col, ThinOrThick weight) {
  if (col.none) return;
  Style style{col, static_cast<float>(weight)};
  style.offset = static_cast<float>(10 * DefaultOffset());
  for (auto& chain : SelfShadowBoundaryPoints(surface, light)) CurrentFrame().AddPolyline(std::move(chain), false, style);
}

}  // namespace og
