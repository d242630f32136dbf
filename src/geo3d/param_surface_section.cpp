// ParamSurface: sections with a plane (curves) and with a straight line (points).
#include <algorithm>
#include <cmath>
#include <string>

#include "og/core/error.h"
#include "og/core/finite.h"
#include "og/geo3d/param_surface.h"
#include "zero_set.h"

namespace og {

namespace {

Real DistanceToChord(const P3d& p, const P3d& a, const P3d& b) {
  const V3d ab = b - a;
  const Real length = ab.Length();
  if (!(length > 0)) return p.Distance(a);
  return ((p - a) ^ ab).Length() / length;
}

}  // namespace

std::vector<std::vector<P2d>> ParamSurface::SectionParameters(const Plane& plane, Real tolerance) {
  const Real size = Size();
  if (!(tolerance > 0)) tolerance = 1e-4 * size;
  auto f = [&](Real u, Real v) { return plane.OrientedDistance(Point(u, v)); };
  auto chains = detail::ZeroSetChains(f, u1, u2, v1, v2, 2 * n1_ - 1, 2 * n2_ - 1);
  // Newton's method in parameters along the gradient of the distance puts a point on the curve.
  const V3d n = plane.GetNormal();
  auto onto = [&](P2d q) {
    for (int k = 0; k < 12; ++k) {
      const Real g = f(q.x, q.y);
      if (!std::isfinite(g)) return q;
      if (std::fabs(g) <= 1e-13 * size) break;
      V3d su, sv;
      PlacedFirstDerivatives(q.x, q.y, su, sv);
      const V2d grad(n * su, n * sv);
      const Real g2 = grad.SquaredLength();
      if (!(g2 > 0)) break;
      q = q - (g / g2) * grad;
    }
    return q;
  };
  // Refined until every chord is within the tolerance of the curve between its ends.
  for (auto& chain : chains) {
    std::vector<P2d> fine;
    fine.reserve(chain.size());
    auto refine = [&](auto&& again, const P2d& a, const P3d& pa, const P2d& b, const P3d& pb, int depth) -> void {
      const P2d m = onto(P2d(0.5 * (a.x + b.x), 0.5 * (a.y + b.y)));
      const P3d pm = Point(m.x, m.y);
      if (depth < 10 && Finite(pm) && DistanceToChord(pm, pa, pb) > tolerance) {
        again(again, a, pa, m, pm, depth + 1);
        again(again, m, pm, b, pb, depth + 1);
        return;
      }
      fine.push_back(b);
    };
    if (chain.empty()) continue;
    fine.push_back(chain[0]);
    P3d previous = Point(chain[0].x, chain[0].y);
    for (std::size_t k = 1; k < chain.size(); ++k) {
      const P3d next = Point(chain[k].x, chain[k].y);
      refine(refine, chain[k - 1], previous, chain[k], next, 0);
      previous = next;
    }
    chain = std::move(fine);
  }
  // Chains that end where another begins on the surface (at a seam of a closed surface) are one.
  const Real same = 1e-9 * size;
  auto start = [&](const std::vector<P2d>& c) { return Point(c.front().x, c.front().y); };
  auto end = [&](const std::vector<P2d>& c) { return Point(c.back().x, c.back().y); };
  for (bool joined = true; joined;) {
    joined = false;
    for (std::size_t i = 0; i < chains.size() && !joined; ++i)
      for (std::size_t j = 0; j < chains.size() && !joined; ++j) {
        if (i == j || chains[i].empty() || chains[j].empty()) continue;
        auto& a = chains[i];
        auto& b = chains[j];
        if (end(a).Distance(start(b)) <= same) {
        } else if (end(a).Distance(end(b)) <= same) {
          std::reverse(b.begin(), b.end());
        } else if (start(a).Distance(start(b)) <= same) {
          std::reverse(a.begin(), a.end());
        } else {
          continue;
        }
        a.insert(a.end(), b.begin() + 1, b.end());
        chains.erase(chains.begin() + static_cast<std::ptrdiff_t>(j));
        joined = true;
      }
  }
  return chains;
}

std::vector<L3d> ParamSurface::SectionWithPlane(const Plane& plane, Real tolerance) {
  std::vector<L3d> curves;
  for (const auto& chain : SectionParameters(plane, tolerance)) {
    std::vector<P3d> points;
    points.reserve(chain.size());
    for (const P2d& q : chain) points.push_back(Point(q.x, q.y));
    L3d curve;
    curve.Def(color_, std::move(points));
    curves.push_back(std::move(curve));
  }
  return curves;
}

std::vector<LineHit> ParamSurface::LineHits(const StrL3d& line) {
  const Real size = Size();
  const P3d o = line.GetPoint();
  const V3d d = line.GetDir();
  const int m1 = 2 * n1_ - 1, m2 = 2 * n2_ - 1;
  std::vector<P3d> grid(static_cast<std::size_t>(m1 * m2));
  auto u_at = [&](int i) { return u1 + (u2 - u1) * i / (m1 - 1); };
  auto v_at = [&](int j) { return v1 + (v2 - v1) * j / (m2 - 1); };
  for (int i = 0; i < m1; ++i)
    for (int j = 0; j < m2; ++j) grid[static_cast<std::size_t>(i * m2 + j)] = Point(u_at(i), v_at(j));
  std::vector<LineHit> hits;
  // Newton's method on S( u, v ) − ( o + t d ) = 0, the Jacobian [su sv −d].
  auto polish = [&](LineHit h) -> bool {
    for (int k = 0; k < 40; ++k) {
      const P3d p = Point(h.u, h.v);
      if (!Finite(p)) return false;
      const V3d r = p - (o + h.t * d);
      if (r.Length() <= 1e-13 * size) break;
      V3d su, sv;
      PlacedFirstDerivatives(h.u, h.v, su, sv);
      const V3d nd = -1.0 * d;
      const Real det = su * (sv ^ nd);
      if (!(std::fabs(det) > 0)) return false;
      // Cramer's rule for [su sv −d] · (du, dv, dt) = −r.
      h.u -= r * (sv ^ nd) / det;
      h.v -= su * (r ^ nd) / det;
      h.t -= su * (sv ^ r) / det;
    }
    const Real slack = 1e-9;
    if (h.u < u1 - slack * (u2 - u1) || h.u > u2 + slack * (u2 - u1) || h.v < v1 - slack * (v2 - v1) ||
        h.v > v2 + slack * (v2 - v1))
      return false;
    h.point = Point(h.u, h.v);
    if (!Finite(h.point) || (h.point - (o + h.t * d)).Length() > 1e-9 * size) return false;
    for (const LineHit& known : hits)
      if (known.point.Distance(h.point) <= 1e-8 * size) return false;
    hits.push_back(h);
    return true;
  };
  // Each grid triangle the line pierces (a little enlarged, not to miss hits on its edges) gives
  // a starting point.
  auto triangle = [&](int ia, int ja, int ib, int jb, int ic, int jc) {
    const P3d& a = grid[static_cast<std::size_t>(ia * m2 + ja)];
    const P3d& b = grid[static_cast<std::size_t>(ib * m2 + jb)];
    const P3d& c = grid[static_cast<std::size_t>(ic * m2 + jc)];
    const V3d e1 = b - a, e2 = c - a, q = d ^ e2;
    const Real det = e1 * q;
    if (!(std::fabs(det) > 0) || !std::isfinite(det)) return;
    const V3d s = o - a;
    const Real beta = (s * q) / det;
    const V3d r = s ^ e1;
    const Real gamma = (d * r) / det;
    if (beta < -0.1 || gamma < -0.1 || beta + gamma > 1.2) return;
    LineHit h;
    h.t = (e2 * r) / det;
    h.u = u_at(ia) + beta * (u_at(ib) - u_at(ia)) + gamma * (u_at(ic) - u_at(ia));
    h.v = v_at(ja) + beta * (v_at(jb) - v_at(ja)) + gamma * (v_at(jc) - v_at(ja));
    polish(h);
  };
  for (int i = 0; i + 1 < m1; ++i)
    for (int j = 0; j + 1 < m2; ++j) {
      triangle(i, j, i + 1, j, i, j + 1);
      triangle(i, j + 1, i + 1, j, i + 1, j + 1);
    }
  std::sort(hits.begin(), hits.end(), [](const LineHit& a, const LineHit& b) { return a.t < b.t; });
  return hits;
}

std::vector<P3d> ParamSurface::SectionWithStraightLine(const StrL3d& line) {
  std::vector<P3d> points;
  for (const LineHit& h : LineHits(line)) points.push_back(h.point);
  return points;
}

}  // namespace og
