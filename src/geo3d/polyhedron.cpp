#include "og/geo3d/polyhedron.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "og/core/error.h"
#include "og/geo3d/box.h"

namespace og {

namespace {

using Face = O3d::Face;
using EdgeKey = std::pair<std::uint32_t, std::uint32_t>;

EdgeKey Key(std::uint32_t a, std::uint32_t b) { return {std::min(a, b), std::max(a, b)}; }

V3d FaceNormalOf(const std::vector<P3d>& v, const Face& face) {
  V3d n;
  for (std::size_t k = 0; k < face.size(); ++k) {
    const P3d& a = v[face[k]];
    const P3d& b = v[face[(k + 1) % face.size()]];
    n += V3d((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  return n.Length() > 0 ? n.Normalized() : n;
}

// The side of a vertex: a vertex on the plane counts as lying on its positive side, so that every
// crossing lies strictly inside an edge or at its positive end (a consistent perturbation).
bool Below(Real d) { return d < 0; }

struct Crossing {
  EdgeKey edge;
  P3d point;
};

// Where the plane crosses the boundary of one face: pairs (entering, leaving) along the
// direction n × n_face, the cap's counter-clockwise sense seen from the normal's side.
std::vector<std::pair<Crossing, Crossing>> FaceSection(const std::vector<P3d>& v, const std::vector<Real>& d,
                                                       const Face& face, const V3d& plane_normal) {
  std::vector<std::pair<Crossing, Crossing>> out;
  const V3d dir = plane_normal ^ FaceNormalOf(v, face);
  if (!(dir.Length() > 1e-12)) return out;  // the face lies in (or parallel to) the plane
  std::vector<std::pair<Real, Crossing>> points;
  for (std::size_t k = 0; k < face.size(); ++k) {
    const std::uint32_t a = face[k], b = face[(k + 1) % face.size()];
    if (Below(d[a]) == Below(d[b])) continue;
    const Real t = d[a] / (d[a] - d[b]);
    const P3d p = v[a] + t * (v[b] - v[a]);
    points.push_back({p.ToVector() * dir, {Key(a, b), p}});
  }
  std::sort(points.begin(), points.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (std::size_t k = 0; k + 1 < points.size(); k += 2) out.push_back({points[k].second, points[k + 1].second});
  return out;
}

std::vector<Real> Distances(const std::vector<P3d>& v, const Plane& plane) {
  std::vector<Real> d(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) d[k] = plane.OrientedDistance(v[k]);
  return d;
}

// Joins segments given by keyed ends into loops (each key starts one segment).
template <class Key, class Point>
std::vector<std::vector<Point>> JoinByKeys(const std::vector<std::pair<std::pair<Key, Point>, std::pair<Key, Point>>>& segments) {
  std::map<Key, std::size_t> starting;
  for (std::size_t k = 0; k < segments.size(); ++k) starting[segments[k].first.first] = k;
  std::vector<bool> used(segments.size(), false);
  std::vector<std::vector<Point>> loops;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    if (used[k]) continue;
    std::vector<Point> loop;
    std::size_t i = k;
    while (!used[i]) {
      used[i] = true;
      loop.push_back(segments[i].first.second);
      const auto next = starting.find(segments[i].second.first);
      if (next == starting.end()) {
        loop.push_back(segments[i].second.second);  // an open chain (the object is not closed)
        break;
      }
      i = next->second;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

void DropRepeats(std::vector<P3d>& loop, Real tolerance) {
  std::vector<P3d> out;
  for (const P3d& p : loop)
    if (out.empty() || out.back().Distance(p) > tolerance) out.push_back(p);
  while (out.size() > 1 && out.front().Distance(out.back()) <= tolerance) out.pop_back();
  loop = std::move(out);
}

Real SizeOf(const std::vector<P3d>& v) {
  Real s = 1;
  for (const P3d& p : v) s = std::max({s, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  return s;
}

}  // namespace

Polyhedron& Polyhedron::Def(const Color& col, std::vector<P3d> vertices, std::vector<Face> faces) {
  SetGeometry("Polyhedron::Def", std::move(vertices), std::move(faces));
  color_ = col;
  return *this;
}

Polyhedron& Polyhedron::Def(const Color& col, const O3d& solid) { return Def(col, solid.Vertices(), solid.Faces()); }

Polyhedron& Polyhedron::Def(const Color& col, const Box& box) {
  // Corner i has x, y, z from bits 0, 1, 2 of i; the faces run counter-clockwise from outside.
  static constexpr std::uint32_t kFaces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<Face> faces;
  for (const auto& f : kFaces) faces.push_back({f[0], f[1], f[2], f[3]});
  return Def(col, std::vector<P3d>(box.Corners().begin(), box.Corners().end()), std::move(faces));
}

Polyhedron& Polyhedron::DefPrism(const Color& col, const std::vector<P2d>& base, Real height) {
  if (base.size() < 3) throw Error("Polyhedron::DefPrism: the base needs at least three vertices");
  if (!(std::fabs(height) > 0) || !std::isfinite(height)) throw Error("Polyhedron::DefPrism: the height must be finite and not zero");
  Real area = 0;
  for (std::size_t k = 0; k < base.size(); ++k) area += Cross(base[k] - Origin2d, base[(k + 1) % base.size()] - Origin2d);
  std::vector<P2d> b = base;
  if ((area < 0) != (height < 0)) std::reverse(b.begin(), b.end());  // the bottom must face down
  const auto n = static_cast<std::uint32_t>(b.size());
  std::vector<P3d> v;
  for (const P2d& p : b) v.emplace_back(p.x, p.y, 0);
  for (const P2d& p : b) v.emplace_back(p.x, p.y, height);
  std::vector<Face> faces;
  Face bottom, top;
  for (std::uint32_t k = 0; k < n; ++k) bottom.push_back(n - 1 - k), top.push_back(n + k);
  faces.push_back(bottom);
  faces.push_back(top);
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::uint32_t k1 = (k + 1) % n;
    faces.push_back({k, k1, n + k1, n + k});
  }
  return Def(col, std::move(v), std::move(faces));
}

Polyhedron& Polyhedron::CutByPlane(const Plane& plane) {
  const std::vector<Real> d = Distances(vertices_, plane);
  const Real tolerance = 1e-12 * SizeOf(vertices_);
  std::vector<P3d> v;
  std::map<std::uint32_t, std::uint32_t> kept;   // old vertex → new
  std::map<EdgeKey, std::uint32_t> crossing;     // edge → new vertex at its crossing
  auto old_vertex = [&](std::uint32_t i) {
    auto [it, fresh] = kept.try_emplace(i, static_cast<std::uint32_t>(v.size()));
    if (fresh) v.push_back(vertices_[i]);
    return it->second;
  };
  auto crossing_vertex = [&](std::uint32_t a, std::uint32_t b) {
    auto [it, fresh] = crossing.try_emplace(Key(a, b), static_cast<std::uint32_t>(v.size()));
    if (fresh) v.push_back(vertices_[a] + (d[a] / (d[a] - d[b])) * (vertices_[b] - vertices_[a]));
    return it->second;
  };
  std::vector<Face> faces;
  for (const Face& face : faces_) {
    Face clipped;  // Sutherland–Hodgman: keep what lies below the plane
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::uint32_t a = face[k], b = face[(k + 1) % face.size()];
      if (Below(d[a])) clipped.push_back(old_vertex(a));
      if (Below(d[a]) != Below(d[b])) clipped.push_back(crossing_vertex(a, b));
    }
    if (clipped.size() >= 3) faces.push_back(clipped);
  }
  if (faces.empty()) throw Error("Polyhedron::CutByPlane: nothing of the polyhedron lies on the kept side of the plane");
  // The caps: the section loops, by the crossing vertices of their edges.
  std::vector<std::pair<std::pair<EdgeKey, std::uint32_t>, std::pair<EdgeKey, std::uint32_t>>> segments;
  for (const Face& face : faces_)
    for (const auto& [a, b] : FaceSection(vertices_, d, face, plane.GetNormal()))
      segments.push_back({{a.edge, crossing.at(a.edge)}, {b.edge, crossing.at(b.edge)}});
  for (auto& loop : JoinByKeys<EdgeKey, std::uint32_t>(segments))
    if (loop.size() >= 3) faces.push_back(loop);
  // Equal points (crossings at a vertex on the plane) become one vertex; faces lose repeats.
  std::vector<std::uint32_t> weld(v.size());
  std::vector<P3d> welded;
  for (std::size_t k = 0; k < v.size(); ++k) {
    std::size_t j = 0;
    while (j < welded.size() && welded[j].Distance(v[k]) > tolerance) ++j;
    if (j == welded.size()) welded.push_back(v[k]);
    weld[k] = static_cast<std::uint32_t>(j);
  }
  std::vector<Face> result;
  for (Face& face : faces) {
    Face f;
    for (std::uint32_t i : face)
      if (f.empty() || f.back() != weld[i]) f.push_back(weld[i]);
    while (f.size() > 1 && f.front() == f.back()) f.pop_back();
    if (f.size() >= 3) result.push_back(f);
  }
  SetGeometry("Polyhedron::CutByPlane", std::move(welded), std::move(result));
  return *this;
}

std::vector<std::vector<P3d>> SectionWithPlane(const O3d& solid, const Plane& plane) {
  const auto& v = solid.Vertices();
  const std::vector<Real> d = Distances(v, plane);
  std::vector<std::pair<std::pair<EdgeKey, P3d>, std::pair<EdgeKey, P3d>>> segments;
  for (const Face& face : solid.Faces())
    for (const auto& [a, b] : FaceSection(v, d, face, plane.GetNormal())) segments.push_back({{a.edge, a.point}, {b.edge, b.point}});
  auto loops = JoinByKeys<EdgeKey, P3d>(segments);
  const Real tolerance = 1e-12 * SizeOf(v);
  std::vector<std::vector<P3d>> out;
  for (auto& loop : loops) {
    DropRepeats(loop, tolerance);
    if (loop.size() >= 2) out.push_back(std::move(loop));
  }
  return out;
}

namespace {

// The parameter intervals along the line (point p, direction dir) in which the face meets the
// plane it is cut by.
std::vector<std::pair<Real, Real>> Intervals(const std::vector<P3d>& v, const Face& face, const Plane& cutting, const P3d& p,
                                             const V3d& dir) {
  std::vector<Real> d(v.size(), 0);
  for (std::uint32_t i : face) d[i] = cutting.OrientedDistance(v[i]);
  std::vector<Real> t;
  for (std::size_t k = 0; k < face.size(); ++k) {
    const std::uint32_t a = face[k], b = face[(k + 1) % face.size()];
    if (Below(d[a]) == Below(d[b])) continue;
    const P3d x = v[a] + (d[a] / (d[a] - d[b])) * (v[b] - v[a]);
    t.push_back((x - p) * dir);
  }
  std::sort(t.begin(), t.end());
  std::vector<std::pair<Real, Real>> out;
  for (std::size_t k = 0; k + 1 < t.size(); k += 2) out.push_back({t[k], t[k + 1]});
  return out;
}

void FaceBox(const std::vector<P3d>& v, const Face& f, P3d& lo, P3d& hi) {
  lo = hi = v[f[0]];
  for (std::uint32_t i : f) {
    const P3d& p = v[i];
    lo = P3d(std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z));
    hi = P3d(std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z));
  }
}

}  // namespace

std::vector<std::vector<P3d>> Penetration(const O3d& a, const O3d& b) {
  const auto& va = a.Vertices();
  const auto& vb = b.Vertices();
  const Real tolerance = 1e-9 * std::max(SizeOf(va), SizeOf(vb));
  std::vector<std::pair<P3d, P3d>> segments;
  for (const Face& fa : a.Faces()) {
    P3d alo, ahi;
    FaceBox(va, fa, alo, ahi);
    const Plane pa(va[fa[0]], FaceNormalOf(va, fa));
    for (const Face& fb : b.Faces()) {
      P3d blo, bhi;
      FaceBox(vb, fb, blo, bhi);
      if (alo.x > bhi.x + tolerance || blo.x > ahi.x + tolerance || alo.y > bhi.y + tolerance || blo.y > ahi.y + tolerance ||
          alo.z > bhi.z + tolerance || blo.z > ahi.z + tolerance)
        continue;
      const Plane pb(vb[fb[0]], FaceNormalOf(vb, fb));
      const auto line = pa.SectionWithPlane(pb);
      if (!line) continue;
      const auto ia = Intervals(va, fa, pb, line->GetPoint(), line->GetDir());
      const auto ib = Intervals(vb, fb, pa, line->GetPoint(), line->GetDir());
      for (const auto& [a0, a1] : ia)
        for (const auto& [b0, b1] : ib) {
          const Real t0 = std::max(a0, b0), t1 = std::min(a1, b1);
          if (t1 - t0 > tolerance) segments.push_back({line->InBetweenPoint(t0), line->InBetweenPoint(t1)});
        }
    }
  }
  // Join segments whose ends meet into chains (either orientation).
  std::vector<std::vector<P3d>> chains;
  std::vector<bool> used(segments.size(), false);
  for (std::size_t k = 0; k < segments.size(); ++k) {
    if (used[k]) continue;
    used[k] = true;
    std::vector<P3d> chain{segments[k].first, segments[k].second};
    for (bool grown = true; grown;) {
      grown = false;
      for (std::size_t j = 0; j < segments.size(); ++j) {
        if (used[j]) continue;
        const auto& [p, q] = segments[j];
        if (chain.back().Distance(p) <= tolerance) chain.push_back(q);
        else if (chain.back().Distance(q) <= tolerance) chain.push_back(p);
        else if (chain.front().Distance(q) <= tolerance) chain.insert(chain.begin(), p);
        else if (chain.front().Distance(p) <= tolerance) chain.insert(chain.begin(), q);
        else continue;
        used[j] = true;
        grown = true;
      }
    }
    chains.push_back(std::move(chain));
  }
  return chains;
}

}  // namespace og
