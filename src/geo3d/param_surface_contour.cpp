// ParamSurface::Contour: the silhouette, where the surface normal is perpendicular to the view ray.
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/drawing3d.h"
#include "og/geo3d/param_surface.h"
#include "zero_set.h"

namespace og {

namespace {

// The contour condition n · (eye − p) = 0 (perspective) or n · d = 0 (orthographic, d toward the
// eye); positive on the side of the surface that faces the eye.
struct Facing {
  bool ortho;
  P3d eye;
  V3d toward_eye;
  explicit Facing(const Camera& c) : ortho(c.ortho), eye(c.eye), toward_eye((c.eye - c.target).Normalized()) {}
  Real operator()(const P3d& p, const V3d& n) const { return ortho ? n * toward_eye : n * (eye - p).Normalized(); }
};

}  // namespace

std::vector<std::vector<P2d>> ParamSurface::ContourParameters(const Camera& camera) {
  if (!((camera.eye - camera.target).Length() > 0)) throw Error("ParamSurface::Contour: the eye point equals the target point");
  const Facing facing(camera);
  // Twice the shading grid, so that small folds of the silhouette are not missed.
  return detail::ZeroSetChains([&](Real u, Real v) { return facing(Point(u, v), Normal(u, v)); }, u1, u2, v1, v2,
                               2 * n1_ - 1, 2 * n2_ - 1);
}

std::vector<std::vector<P3d>> ParamSurface::ContourPoints(const Camera& camera) {
  std::vector<std::vector<P3d>> chains;
  for (const auto& parameters : ContourParameters(camera)) {
    std::vector<P3d> chain;
    chain.reserve(parameters.size());
    for (const P2d& uv : parameters) chain.push_back(Point(uv.x, uv.y));
    chains.push_back(std::move(chain));
  }
  return chains;
}

// A contour line drawn centred on the silhouette would lose its inner half: there the surface
// bulges toward the eye by about sqrt( 2 R δ ), far more than any depth offset. So each point
// moves outward in the image — along the normal, to the side the surface does not cover — by half
// the line width, and the whole line shows beside the outline.
P3d ParamSurface::OutlinePoint(const Camera& camera, Real u, Real v, Real half_width_reference) {
  const P3d p = Point(u, v);
  V3d n = Normal(u, v);
  const V3d ray = camera.ortho ? (camera.target - camera.eye).Normalized() : (p - camera.eye).Normalized();
  // The surface's direction along the ray, in parameters (least squares from the partials).
  const Real hu = 1e-5 * (u2 - u1), hv = 1e-5 * (v2 - v1);
  const V3d su = (Point(u + hu, v) - Point(u - hu, v)) / (2 * hu), sv = (Point(u, v + hv) - Point(u, v - hv)) / (2 * hv);
  const Real a = su * su, b = su * sv, c = sv * sv, det = a * c - b * b;
  if (!(std::fabs(det) > 0) || !(n.Length() > 0)) return p;
  const Real du = (c * (su * ray) - b * (sv * ray)) / det, dv = (a * (sv * ray) - b * (su * ray)) / det;
  // Step a little along it: the surface bends to one side of the silhouette, the outline's inside.
  const Real step = 1e-3 * std::max(u2 - u1, v2 - v1) / std::max(std::hypot(du, dv), 1e-300);
  const Real side = ((Point(u + step * du, v + step * dv) - p) + (Point(u - step * du, v - step * dv) - p)) * n;
  if (side > 0) n = -1.0 * n;
  Real near, far;
  camera.NearFar(near, far);
  const Real depth = camera.ortho ? 1.0 : std::max((p - camera.eye) * (camera.target - camera.eye).Normalized(), near);
  const Real world_per_reference = camera.ortho ? camera.ortho_height / kReferenceHeight
                                                : 2 * depth * std::tan(Arc(camera.fov_degrees) / 2) / kReferenceHeight;
  return p + (half_width_reference * world_per_reference) * n;
}

void ParamSurface::Contour(const Color& col, ThinOrThick weight, Real offset) {
  if (col.none) return;
  Frame& frame = CurrentFrame();
  if (frame.view.Is2d()) throw Error("ParamSurface::Contour: the scene has a 2D view, no camera");
  const Camera& camera = frame.view.camera;
  Style style{col, static_cast<float>(weight)};
  style.offset = static_cast<float>(offset < 0 ? 10 * DefaultOffset() : offset);
  for (const auto& parameters : ContourParameters(camera)) {
    std::vector<P3d> chain;
    chain.reserve(parameters.size());
    // a little less than half the width: the line overlaps the polygonal outline of the shading
    for (const P2d& uv : parameters) chain.push_back(OutlinePoint(camera, uv.x, uv.y, 0.4 * weight));
    frame.AddPolyline(std::move(chain), false, style);
  }
}

void ParamSurface::ShadeWithContour(const Color& col, ThinOrThick weight, ShadeMode mode, Reflection reflection) {
  Shade(mode, reflection);
  Contour(col, weight);
}

}  // namespace og
