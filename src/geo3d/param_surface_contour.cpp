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

struct Sample {
  Real u, v, f;
};

std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

}  // namespace

std::vector<std::vector<P2d>> ParamSurface::ContourParameters(const Camera& camera) {
  if (!((camera.eye - camera.target).Length() > 0)) throw Error("ParamSurface::Contour: the eye point equals the target point");
  const Facing facing(camera);
  // Twice the shading grid, so that small folds of the silhouette are not missed.
  const int m1 = 2 * n1_ - 1, m2 = 2 * n2_ - 1;
  std::vector<Sample> grid(static_cast<std::size_t>(m1) * static_cast<std::size_t>(m2));
  for (int i = 0; i < m1; ++i)
    for (int j = 0; j < m2; ++j) {
      const Real u = u1 + (u2 - u1) * i / (m1 - 1), v = v1 + (v2 - v1) * j / (m2 - 1);
      const Real f = facing(Point(u, v), Normal(u, v));
      grid[static_cast<std::size_t>(i * m2 + j)] = {u, v, std::isfinite(f) ? f : 0};
    }
  // The zero of f on the edge a–b of the parameter grid, by the Illinois variant of regula falsi
  // on the surface itself (not on the interpolated grid).
  auto refine = [&](const Sample& a, const Sample& b) {
    Real s0 = 0, s1 = 1, f0 = a.f, f1 = b.f;
    int side = 0;
    for (int k = 0; k < 40 && std::fabs(s1 - s0) > 1e-13; ++k) {
      const Real s = (f1 - f0) != 0 ? s0 - f0 * (s1 - s0) / (f1 - f0) : 0.5 * (s0 + s1);
      const Real u = a.u + s * (b.u - a.u), v = a.v + s * (b.v - a.v);
      const Real f = facing(Point(u, v), Normal(u, v));
      if (!std::isfinite(f) || f == 0) {
        s0 = s1 = s;
        break;
      }
      if ((f > 0) == (f1 > 0)) {
        s1 = s;
        f1 = f;
        if (side == 1) f0 /= 2;
        side = 1;
      } else {
        s0 = s;
        f0 = f;
        if (side == -1) f1 /= 2;
        side = -1;
      }
    }
    const Real s = std::fabs(f0) < std::fabs(f1) ? s0 : s1;
    return P2d(a.u + s * (b.u - a.u), a.v + s * (b.v - a.v));
  };
  // Marching triangles: every triangle whose corners change sign holds one piece of the curve,
  // from one crossed edge to the other. Crossed edges are keyed so that pieces join into chains.
  std::unordered_map<std::uint64_t, std::size_t> point_of_edge;
  std::vector<P2d> points;
  std::vector<std::array<std::size_t, 2>> pieces;
  auto crossing = [&](std::uint32_t a, std::uint32_t b) {
    auto [it, fresh] = point_of_edge.try_emplace(EdgeKey(a, b), points.size());
    if (fresh) points.push_back(refine(grid[a], grid[b]));
    return it->second;
  };
  auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const bool pa = grid[a].f > 0, pb = grid[b].f > 0, pc = grid[c].f > 0;
    if (pa == pb && pb == pc) return;
    // The corner alone on its side and the two edges from it.
    const std::uint32_t lone = pa == pb ? c : pa == pc ? b : a;
    const std::uint32_t o1 = lone == a ? b : a, o2 = lone == c ? b : c;
    pieces.push_back({crossing(lone, o1), crossing(lone, o2)});
  };
  for (int i = 0; i + 1 < m1; ++i)
    for (int j = 0; j + 1 < m2; ++j) {
      const auto a = static_cast<std::uint32_t>(i * m2 + j), b = a + static_cast<std::uint32_t>(m2);
      triangle(a, b, a + 1);
      triangle(a + 1, b, b + 1);
    }
  // Join the pieces: each curve point belongs to at most two of them.
  std::vector<std::array<std::size_t, 2>> touching(points.size(), {SIZE_MAX, SIZE_MAX});
  for (std::size_t k = 0; k < pieces.size(); ++k)
    for (const std::size_t p : pieces[k]) (touching[p][0] == SIZE_MAX ? touching[p][0] : touching[p][1]) = k;
  std::vector<bool> used(pieces.size(), false);
  std::vector<std::vector<P2d>> chains;
  auto walk = [&](std::size_t piece, std::size_t from, std::vector<std::size_t>& out) {
    std::size_t at = from;
    while (piece != SIZE_MAX && !used[piece]) {
      used[piece] = true;
      at = pieces[piece][0] == at ? pieces[piece][1] : pieces[piece][0];
      out.push_back(at);
      piece = touching[at][0] == piece ? touching[at][1] : touching[at][0];
    }
  };
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (used[k]) continue;
    std::vector<std::size_t> forward{pieces[k][0]}, backward;
    walk(k, pieces[k][0], forward);
    // and from the start the other way, for chains that do not close
    const std::size_t start = pieces[k][0];
    const std::size_t other = touching[start][0] == k ? touching[start][1] : touching[start][0];
    walk(other, start, backward);
    std::vector<P2d> chain;
    for (auto it = backward.rbegin(); it != backward.rend(); ++it) chain.push_back(points[*it]);
    for (const std::size_t p : forward) chain.push_back(points[p]);
    chains.push_back(std::move(chain));
  }
  return chains;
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
