// Solids of curved shapes: closed parametrised surfaces, extrusions of closed polygons and curves,
// solids of revolution — each triangulated to a tolerance and made valid by MakeSolid.

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "mesh_kernel.h"
#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo2d/l2d.h"
#include "og/geo2d/param_curve2d.h"
#include "og/solids/solid.h"

namespace og {

namespace {

// The tolerance in world units at a point: pixels become lengths with the current view's camera
// (or the default camera before any Projection::Def), as seen at that point.
Real ToleranceLength(const MeshTolerance& tol, const P3d& at, const char* who) {
  if (!(tol.value > 0) || !std::isfinite(tol.value)) throw Error(std::string(who) + ": the tolerance must be positive");
  if (!tol.in_pixels) return tol.value;
  const View& view = CurrentFrame().view;
  const Camera camera = view.Is2d() ? Camera() : view.camera;
  Real half_height;  // of the view, in world units at the point's depth
  if (camera.ortho) {
    half_height = camera.ortho_height / 2;
  } else {
    const V3d forward = (camera.target - camera.eye).Normalized();
    const Real depth = std::max((at - camera.eye) * forward, 1e-3 * camera.eye.Distance(camera.target));
    half_height = depth * std::tan(Arc(camera.fov_degrees) / 2);
  }
  return tol.value * 2 * half_height / kReferenceHeight;
}

// Welds points closer than eps: a grid of cells of that size, each point compared with the
// points of its 27 neighbouring cells.
std::vector<std::uint32_t> WeldClose(const std::vector<P3d>& points, Real eps, std::vector<P3d>& welded) {
  struct Key {
    long long x, y, z;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      return std::hash<long long>()(k.x) ^ (std::hash<long long>()(k.y) * 0x9e3779b97f4a7c15ull) ^ (std::hash<long long>()(k.z) * 0xc2b2ae3d27d4eb4full);
    }
  };
  std::unordered_map<Key, std::vector<std::uint32_t>, Hash> cells;
  std::vector<std::uint32_t> index(points.size());
  welded.clear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const P3d& p = points[i];
    const Key k{static_cast<long long>(std::floor(p.x / eps)), static_cast<long long>(std::floor(p.y / eps)),
                static_cast<long long>(std::floor(p.z / eps))};
    std::uint32_t found = UINT32_MAX;
    for (long long dx = -1; dx <= 1 && found == UINT32_MAX; ++dx)
      for (long long dy = -1; dy <= 1 && found == UINT32_MAX; ++dy)
        for (long long dz = -1; dz <= 1 && found == UINT32_MAX; ++dz) {
          const auto it = cells.find(Key{k.x + dx, k.y + dy, k.z + dz});
          if (it == cells.end()) continue;
          for (const std::uint32_t w : it->second)
            if (welded[w].Distance(p) <= eps) {
              found = w;
              break;
            }
        }
    if (found == UINT32_MAX) {
      found = static_cast<std::uint32_t>(welded.size());
      welded.push_back(p);
      cells[k].push_back(found);
    }
    index[i] = found;
  }
  return index;
}

// The triangles of a grid of rows × columns points (row-major), two a quad along the shorter
// diagonal, those that a weld collapsed left out.
std::vector<std::vector<std::uint32_t>> GridTriangles(const std::vector<P3d>& points, const std::vector<std::uint32_t>& index,
                                                       int rows, int columns) {
  std::vector<std::vector<std::uint32_t>> faces;
  auto at = [&](int i, int j) { return index[static_cast<std::size_t>(i) * static_cast<std::size_t>(columns) + static_cast<std::size_t>(j)]; };
  auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (a != b && b != c && c != a) faces.push_back({a, b, c});
  };
  for (int i = 0; i + 1 < rows; ++i)
    for (int j = 0; j + 1 < columns; ++j) {
      const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (points[a].Distance(points[c]) <= points[b].Distance(points[d])) {
        add(a, b, c);
        add(a, c, d);
      } else {
        add(a, b, d);
        add(b, c, d);
      }
    }
  return faces;
}

// How many steps over a parameter interval keep chords within `length` of a curve whose second
// differences over steps of `h` are at most `second` (a chord of step s deviates by about
// |x''| s² / 8 = second / h² · s² / 8).
int Steps(Real interval, Real h, Real second, Real length, int at_least) {
  if (!(second > 0)) return at_least;
  const Real s = h * std::sqrt(8 * length / second);
  return std::clamp(static_cast<int>(std::ceil(interval / s)), at_least, 4096);
}

}  // namespace

Solid& Solid::Def(const Color& col, ParamSurface& surface, MeshTolerance tol) {
  const std::string who = "Solid::Def: the " + surface.Name();
  const Real u1 = surface.u1, u2 = surface.u2, v1 = surface.v1, v2 = surface.v2;
  if (!(u1 < u2) || !(v1 < v2)) throw Error(who + " has empty parameter intervals");
  // A first look on a 33 × 33 grid: the size and place of the surface, its second differences.
  constexpr int kSample = 33;
  std::vector<P3d> sample(kSample * kSample);
  for (int i = 0; i < kSample; ++i)
    for (int j = 0; j < kSample; ++j) {
      const P3d p = surface.Point(u1 + (u2 - u1) * i / (kSample - 1), v1 + (v2 - v1) * j / (kSample - 1));
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw Error(who + " has a non-finite point at u = " + std::to_string(u1 + (u2 - u1) * i / (kSample - 1)) +
                    ", v = " + std::to_string(v1 + (v2 - v1) * j / (kSample - 1)));
      sample[static_cast<std::size_t>(i * kSample + j)] = p;
    }
  P3d lo = sample.front(), hi = sample.front();
  for (const P3d& p : sample) {
    lo = P3d(std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z));
    hi = P3d(std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z));
  }
  const Real length = ToleranceLength(tol, 0.5 * (lo + hi), "Solid::Def");
  Real du = 0, dv = 0, duv = 0;
  auto s = [&](int i, int j) { return sample[static_cast<std::size_t>(i * kSample + j)].ToVector(); };
  for (int i = 1; i + 1 < kSample; ++i)
    for (int j = 1; j + 1 < kSample; ++j) {
      du = std::max(du, (s(i - 1, j) - 2 * s(i, j) + s(i + 1, j)).Length());
      dv = std::max(dv, (s(i, j - 1) - 2 * s(i, j) + s(i, j + 1)).Length());
      duv = std::max(duv, (s(i + 1, j + 1) - s(i + 1, j - 1) - s(i - 1, j + 1) + s(i - 1, j - 1)).Length() / 4);
    }
  const int nu = Steps(1, 1.0 / (kSample - 1), std::max(du, duv), length, 8);
  const int nv = Steps(1, 1.0 / (kSample - 1), std::max(dv, duv), length, 8);
  if (static_cast<long>(nu + 1) * (nv + 1) > 4'000'000) throw Error(who + ": the tolerance asks for too many triangles");
  std::vector<Real> us(static_cast<std::size_t>(nu + 1)), vs(static_cast<std::size_t>(nv + 1));
  for (int i = 0; i <= nu; ++i) us[static_cast<std::size_t>(i)] = u1 + (u2 - u1) * i / nu;
  for (int j = 0; j <= nv; ++j) vs[static_cast<std::size_t>(j)] = v1 + (v2 - v1) * j / nv;
  std::vector<P3d> grid(us.size() * vs.size());
  surface.GridPoints(us, vs, grid.data(), nullptr);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    grid[k] = surface.Place(grid[k]);
    if (!std::isfinite(grid[k].x) || !std::isfinite(grid[k].y) || !std::isfinite(grid[k].z))
      throw Error(who + " has a non-finite point at u = " + std::to_string(us[k / vs.size()]) + ", v = " + std::to_string(vs[k % vs.size()]));
  }
  // Where the grid closes — a seam, a pole — its points meet; weld what lies within a millionth
  // of the smallest step.
  const Real size = std::max((hi - lo).Length(), 1e-300);
  std::vector<P3d> vertices;
  const std::vector<std::uint32_t> index = WeldClose(grid, 1e-9 * size, vertices);
  const auto faces = GridTriangles(vertices, index, nu + 1, nv + 1);
  SetData(solids_detail::MakeSolid(std::move(vertices), faces, std::vector<std::uint16_t>(faces.size(), 0), who));
  colors_ = {col};
  return *this;
}

namespace {

// A closed polygon's points without a repeated first point, counter-clockwise.
std::vector<P2d> ClosedPolygon(std::vector<P2d> p, const std::string& who) {
  while (p.size() > 1 && p.front() == p.back()) p.pop_back();
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) throw Error(who + ": the base needs at least three points");
  for (const P2d& q : p)
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) throw Error(who + ": the base has a non-finite point");
  Real area = 0;
  for (std::size_t k = 0; k < p.size(); ++k) area += p[k].x * p[(k + 1) % p.size()].y - p[(k + 1) % p.size()].x * p[k].y;
  if (!(std::fabs(area) > 0)) throw Error(who + ": the base encloses no area");
  if (area < 0) std::reverse(p.begin(), p.end());
  return p;
}

// Samples a curve from u1 to u2 so that every chord stays within `length` of it (bisection).
std::vector<P2d> SampleCurve(ParamCurve2d& curve, Real length, const std::string& who) {
  const Real a = curve.u1, b = curve.u2;
  if (!(a < b)) throw Error(who + ": the curve's interval is empty");
  std::vector<std::pair<Real, P2d>> points;
  auto point = [&](Real u) {
    const P2d p = curve.CurvePoint(u);
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw Error(who + ": the curve has a non-finite point at u = " + std::to_string(u));
    return p;
  };
  constexpr int kFirst = 32;
  for (int k = 0; k <= kFirst; ++k) {
    const Real u = a + (b - a) * k / kFirst;
    points.emplace_back(u, point(u));
  }
  std::vector<P2d> out{points.front().second};
  std::vector<std::pair<std::pair<Real, P2d>, int>> stack;
  for (std::size_t k = 1; k < points.size(); ++k) {
    // Each interval of the first sampling, refined depth first.
    stack.push_back({points[k], 0});
    std::pair<Real, P2d> from = points[k - 1];
    while (!stack.empty()) {
      const auto [to, depth] = stack.back();
      const Real m = 0.5 * (from.first + to.first);
      const P2d pm = point(m);
      const V2d chord = to.second - from.second;
      const Real off = chord.Length() > 0 ? std::fabs(chord.x * (pm.y - from.second.y) - chord.y * (pm.x - from.second.x)) / chord.Length()
                                          : pm.Distance(from.second);
      if (off > length && depth < 20) {
        stack.push_back({{m, pm}, depth + 1});
        continue;
      }
      out.push_back(to.second);
      from = to;
      stack.pop_back();
    }
  }
  return out;
}

}  // namespace

Solid& Solid::DefByExtrusion(const Color& col, const L2d& base, const V3d& direction) {
  const std::string who = "Solid::DefByExtrusion";
  if (!std::isfinite(direction.x) || !std::isfinite(direction.y) || !std::isfinite(direction.z) || !(direction.z != 0))
    throw Error(who + ": the direction of the extrusion must not be parallel to the base's plane");
  const std::vector<P2d> p = ClosedPolygon(base.Points(), who);
  const auto n = static_cast<std::uint32_t>(p.size());
  std::vector<P3d> vertices;
  for (const P2d& q : p) vertices.emplace_back(q.x, q.y, 0);
  for (const P2d& q : p) vertices.push_back(P3d(q.x, q.y, 0) + direction);
  std::vector<std::vector<std::uint32_t>> faces;
  std::vector<std::uint32_t> bottom, top;
  for (std::uint32_t k = 0; k < n; ++k) {
    bottom.push_back(n - 1 - k);
    top.push_back(n + k);
    faces.push_back({k, (k + 1) % n, n + (k + 1) % n, n + k});
  }
  faces.push_back(bottom);
  faces.push_back(top);
  // Extruded downward, the faces run clockwise from outside: MakeSolid turns the solid outward.
  SetData(solids_detail::MakeSolid(std::move(vertices), faces, std::vector<std::uint16_t>(faces.size(), 0), who));
  colors_ = {col};
  return *this;
}

Solid& Solid::DefByExtrusion(const Color& col, const L2d& base, Real height) {
  if (!(height != 0) || !std::isfinite(height)) throw Error("Solid::DefByExtrusion: the height must be finite and not zero");
  return DefByExtrusion(col, base, V3d(0, 0, height));
}

Solid& Solid::DefByExtrusion(const Color& col, ParamCurve2d& base, Real height, MeshTolerance tol) {
  const std::string who = "Solid::DefByExtrusion";
  if (!(height != 0) || !std::isfinite(height)) throw Error(who + ": the height must be finite and not zero");
  const P2d a = base.CurvePoint(base.u1), b = base.CurvePoint(base.u2);
  const Real length = ToleranceLength(tol, P3d(a.x, a.y, height / 2), who.c_str());
  if (a.Distance(b) > length) throw Error(who + ": the curve is not closed (its end points are " + std::to_string(a.Distance(b)) + " apart)");
  L2d polygon;
  polygon.Def(Black, SampleCurve(base, length, who));
  return DefByExtrusion(col, polygon, V3d(0, 0, height));
}

Solid& Solid::DefByRevolution(const Color& col, const L2d& profile, int n, const StrL3d& axis) {
  const std::string who = "Solid::DefByRevolution";
  if (n < 3) throw Error(who + ": at least 3 steps around the axis are needed");
  std::vector<P2d> p = profile.Points();
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 2) throw Error(who + ": the profile needs at least two points");
  for (const P2d& q : p) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) throw Error(who + ": the profile has a non-finite point");
    if (q.x < 0) throw Error(who + ": the profile must not cross the axis (a point has x < 0)");
  }
  const bool closed = p.size() >= 3 && p.front() == p.back();
  if (closed) {
    p.pop_back();
    for (const P2d& q : p)
      if (!(q.x > 0)) throw Error(who + ": a closed profile must not touch the axis");
  } else if (p.front().x != 0 || p.back().x != 0) {
    throw Error(who + ": an open profile must begin and end on the axis (x = 0)");
  }
  const V3d d = axis.GetDir();
  const V3d e1 = (std::fabs(d.x) < 0.9 ? V3d(1, 0, 0) ^ d : V3d(0, 1, 0) ^ d).Normalized(), e2 = d ^ e1;
  const P3d o = axis.GetPoint();
  // Rows: the profile's points; columns: the angles. Points on the axis are one vertex.
  const std::size_t rows = p.size();
  std::vector<P3d> vertices;
  std::vector<std::uint32_t> index(rows * static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < rows; ++i) {
    const P3d centre = o + p[i].y * d;
    if (p[i].x == 0) {
      const auto v = static_cast<std::uint32_t>(vertices.size());
      vertices.push_back(centre);
      for (int j = 0; j < n; ++j) index[i * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)] = v;
      continue;
    }
    for (int j = 0; j < n; ++j) {
      const Real phi = 2 * PI * j / n;
      index[i * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)] = static_cast<std::uint32_t>(vertices.size());
      vertices.push_back(centre + p[i].x * (std::cos(phi) * e1 + std::sin(phi) * e2));
    }
  }
  std::vector<std::vector<std::uint32_t>> faces;
  const std::size_t segments = closed ? rows : rows - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const std::size_t i2 = (i + 1) % rows;
    for (int j = 0; j < n; ++j) {
      const int j2 = (j + 1) % n;
      const std::uint32_t a = index[i * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)],
                          b = index[i2 * static_cast<std::size_t>(n) + static_cast<std::size_t>(j)],
                          c = index[i2 * static_cast<std::size_t>(n) + static_cast<std::size_t>(j2)],
                          e = index[i * static_cast<std::size_t>(n) + static_cast<std::size_t>(j2)];
      std::vector<std::uint32_t> f{a, e, c, b};  // counter-clockwise about the outward normal for a profile going up at x > 0
      f.erase(std::unique(f.begin(), f.end()), f.end());
      if (f.size() > 1 && f.front() == f.back()) f.pop_back();
      if (f.size() >= 3) faces.push_back(f);
    }
  }
  SetData(solids_detail::MakeSolid(std::move(vertices), faces, std::vector<std::uint16_t>(faces.size(), 0), who));
  colors_ = {col};
  return *this;
}

Solid& Solid::DefByRevolution(const Color& col, ParamCurve2d& profile, MeshTolerance tol, const StrL3d& axis) {
  const std::string who = "Solid::DefByRevolution";
  const P2d a = profile.CurvePoint(profile.u1);
  const Real length = ToleranceLength(tol, axis.GetPoint() + a.y * axis.GetDir(), who.c_str());
  std::vector<P2d> p = SampleCurve(profile, length, who);
  Real radius = 0;
  for (const P2d& q : p) radius = std::max(radius, q.x);
  // The ends on the axis, or the profile closed, within the tolerance.
  if (p.front().Distance(p.back()) <= length) p.back() = p.front();
  if (p.front() != p.back()) {
    if (std::fabs(p.front().x) <= length) p.front().x = 0;
    if (std::fabs(p.back().x) <= length) p.back().x = 0;
  }
  const int n = radius > length ? std::clamp(static_cast<int>(std::ceil(PI / std::acos(1 - length / radius))), 8, 4096) : 8;
  L2d polygon;
  polygon.Def(Black, std::move(p));
  return DefByRevolution(col, polygon, n, axis);
}

}  // namespace og
