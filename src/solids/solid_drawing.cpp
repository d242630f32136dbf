// Solid's drawing: shading (smooth across edges flatter than the crease angle), the contour
// (sharp edges and the silhouette for the current camera) and the wire frame.
#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "draw_cache.h"
#include "og/draw/frame.h"
#include "og/geo3d/drawing3d.h"
#include "og/solids/solid.h"
#include "solid_data.h"

namespace og {

using solids_detail::DrawCache;

namespace solids_detail {

namespace {

V3d TriangleNormal(const TriangleMesh& m, const TriangleMesh::Triangle& t) {
  const V3d n = (m.vertices[t[1]] - m.vertices[t[0]]) ^ (m.vertices[t[2]] - m.vertices[t[0]]);
  const Real length = n.Length();
  return length > 0 && std::isfinite(length) ? n / length : V3d(0, 0, 0);
}

// The angle of the triangle at its corner k: the weight of its normal in the vertex normal, so
// that the long thin triangles of a Boolean's cut do not tilt the normals of their vertices.
Real CornerAngle(const TriangleMesh& m, const TriangleMesh::Triangle& t, int k) {
  const P3d& p = m.vertices[t[static_cast<std::size_t>(k)]];
  const V3d u = m.vertices[t[static_cast<std::size_t>((k + 1) % 3)]] - p, w = m.vertices[t[static_cast<std::size_t>((k + 2) % 3)]] - p;
  return std::atan2((u ^ w).Length(), u * w);
}

// The triangles renumbered in an order that depends on the surface only: vertices sorted by their
// (drawn) coordinates — those at one drawn point made one, as exact results can have two that
// round to the same point —, each triangle turned to begin at its lowest vertex, triangles sorted;
// triangles left with a repeated vertex are dropped (they have no area to draw).
void Canonical(const TriangleMesh& in, const std::vector<std::uint16_t>& in_part, TriangleMesh& out, std::vector<std::uint16_t>& out_part) {
  const std::size_t nv = in.vertices.size(), nt = in.triangles.size();
  std::vector<P3d> drawn(nv);
  for (std::size_t v = 0; v < nv; ++v) drawn[v] = P3d(DrawnCoordinate(in.vertices[v].x), DrawnCoordinate(in.vertices[v].y), DrawnCoordinate(in.vertices[v].z));
  std::vector<std::uint32_t> order(nv);
  for (std::uint32_t v = 0; v < nv; ++v) order[v] = v;
  auto less = [&](std::uint32_t a, std::uint32_t b) {
    const P3d &p = drawn[a], &q = drawn[b];
    return p.x < q.x || (p.x == q.x && (p.y < q.y || (p.y == q.y && p.z < q.z)));
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<std::uint32_t> rank(nv);
  out.vertices.clear();
  for (std::size_t i = 0; i < nv; ++i) {
    if (i == 0 || !(drawn[order[i]] == out.vertices.back())) out.vertices.push_back(drawn[order[i]]);
    rank[order[i]] = static_cast<std::uint32_t>(out.vertices.size() - 1);
  }
  struct Keyed {
    TriangleMesh::Triangle t;
    std::uint16_t part;
    bool operator<(const Keyed& o) const { return t < o.t || (t == o.t && part < o.part); }
  };
  std::vector<Keyed> keyed;
  keyed.reserve(nt);
  for (std::size_t f = 0; f < nt; ++f) {
    TriangleMesh::Triangle t{rank[in.triangles[f][0]], rank[in.triangles[f][1]], rank[in.triangles[f][2]]};
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) continue;
    while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
    keyed.push_back({t, in_part.empty() ? std::uint16_t(0) : in_part[f]});
  }
  std::sort(keyed.begin(), keyed.end());
  out.triangles.resize(keyed.size());
  out_part.resize(in_part.empty() ? 0 : keyed.size());
  for (std::size_t f = 0; f < keyed.size(); ++f) {
    out.triangles[f] = keyed[f].t;
    if (!in_part.empty()) out_part[f] = keyed[f].part;
  }
}

}  // namespace

DrawCache DrawCache::Make(const TriangleMesh& solid_mesh, const std::vector<std::uint16_t>& solid_part, Real crease_degrees) {
  DrawCache cache;
  cache.crease_degrees = crease_degrees;
  Canonical(solid_mesh, solid_part, cache.mesh, cache.part);
  const TriangleMesh& mesh = cache.mesh;
  const std::vector<std::uint16_t>& part = cache.part;
  const std::size_t nt = mesh.triangles.size(), nv = mesh.vertices.size();
  cache.face_normals.resize(nt);
  for (std::size_t f = 0; f < nt; ++f) cache.face_normals[f] = TriangleNormal(mesh, mesh.triangles[f]);
  const Real cos_crease = std::cos(Arc(crease_degrees));

  // Edges: the two triangles of every edge, from the sorted directed edges.
  struct Directed {
    std::uint64_t key;  // (min, max) of the vertices
    std::uint32_t tri;
    bool operator<(const Directed& o) const { return key < o.key || (key == o.key && tri < o.tri); }
  };
  std::vector<Directed> directed;
  directed.reserve(3 * nt);
  for (std::size_t f = 0; f < nt; ++f)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = mesh.triangles[f][static_cast<std::size_t>(k)], b = mesh.triangles[f][static_cast<std::size_t>((k + 1) % 3)];
      if (a > b) std::swap(a, b);
      directed.push_back({(std::uint64_t(a) << 32) | b, static_cast<std::uint32_t>(f)});
    }
  std::sort(directed.begin(), directed.end());
  for (std::size_t i = 0; i < directed.size();) {
    std::size_t j = i + 1;
    while (j < directed.size() && directed[j].key == directed[i].key) ++j;
    const std::uint32_t f1 = directed[i].tri, f2 = j - i >= 2 ? directed[i + 1].tri : directed[i].tri;
    const bool sharp = j - i != 2 || cache.face_normals[f1] * cache.face_normals[f2] < cos_crease;
    cache.edges.push_back({static_cast<std::uint32_t>(directed[i].key >> 32), static_cast<std::uint32_t>(directed[i].key & 0xffffffffu),
                           f1, f2, sharp});
    i = j;
  }

  // The corners around each vertex (compressed rows).
  std::vector<std::uint32_t> first(nv + 1, 0), corner(3 * nt);
  for (const auto& t : mesh.triangles)
    for (const std::uint32_t v : t) ++first[v + 1];
  for (std::size_t v = 0; v < nv; ++v) first[v + 1] += first[v];
  {
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::size_t f = 0; f < nt; ++f)
      for (std::uint32_t k = 0; k < 3; ++k) corner[fill[mesh.triangles[f][k]]++] = static_cast<std::uint32_t>(3 * f + k);
  }
  // Each corner's normal: the angle-weighted normals of the triangles at its vertex that are within
  // the crease angle of its own; corners of a vertex with equal normals share one drawn vertex.
  std::vector<V3d> corner_normal(3 * nt);
  std::vector<std::uint32_t> group(3 * nt);
  for (std::size_t v = 0; v < nv; ++v) {
    for (std::uint32_t i = first[v]; i < first[v + 1]; ++i) {
      const std::uint32_t c = corner[i], f = c / 3;
      const V3d& nf = cache.face_normals[f];
      V3d sum;
      for (std::uint32_t j = first[v]; j < first[v + 1]; ++j) {
        const std::uint32_t g = corner[j] / 3;
        if (cache.face_normals[g] * nf >= cos_crease) sum += CornerAngle(mesh, mesh.triangles[g], static_cast<int>(corner[j] % 3)) * cache.face_normals[g];
      }
      corner_normal[c] = sum.Length() > 0 ? sum.Normalized() : nf;
      group[c] = c;
      for (std::uint32_t j = first[v]; j < i; ++j)
        if (corner_normal[corner[j]] * corner_normal[c] > 1 - 1e-12) {
          group[c] = group[corner[j]];
          break;
        }
    }
  }

  // One mesh a part.
  for (const std::uint16_t p : part) {
    if (std::find(cache.parts.begin(), cache.parts.end(), p) == cache.parts.end()) cache.parts.push_back(p);
  }
  if (part.empty() && nt > 0) cache.parts.push_back(0);
  std::sort(cache.parts.begin(), cache.parts.end());
  std::vector<std::uint32_t> smooth_index(3 * nt, UINT32_MAX), flat_index(nv, UINT32_MAX);
  for (const std::uint16_t p : cache.parts) {
    Mesh smooth, flat;
    for (std::size_t f = 0; f < nt; ++f) {
      if (!part.empty() && part[f] != p) continue;
      if (!(cache.face_normals[f].Length() > 0)) continue;  // degenerate: nothing to see
      for (std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t c = static_cast<std::uint32_t>(3 * f + k), g = group[c], v = mesh.triangles[f][k];
        if (smooth_index[g] == UINT32_MAX) {
          smooth_index[g] = static_cast<std::uint32_t>(smooth.vertices.size());
          smooth.vertices.push_back(mesh.vertices[v]);
          smooth.normals.push_back(corner_normal[g]);
        }
        smooth.indices.push_back(smooth_index[g]);
        if (flat_index[v] == UINT32_MAX) {
          flat_index[v] = static_cast<std::uint32_t>(flat.vertices.size());
          flat.vertices.push_back(mesh.vertices[v]);
        }
        flat.indices.push_back(flat_index[v]);
      }
    }
    // The next part numbers its vertices afresh.
    std::fill(smooth_index.begin(), smooth_index.end(), UINT32_MAX);
    std::fill(flat_index.begin(), flat_index.end(), UINT32_MAX);
    cache.smooth.push_back(std::move(smooth));
    cache.flat.push_back(std::move(flat));
  }
  return cache;
}

}  // namespace solids_detail

namespace {

// Whether a point's side of a face with normal n looks toward the eye of the current view.
struct EyeTest {
  bool ortho = true;
  P3d eye;
  V3d toward_eye{0, 0, 1};
  explicit EyeTest(const View& view) {
    if (view.Is2d()) return;
    ortho = view.camera.ortho;
    eye = view.camera.eye;
    const V3d d = view.camera.eye - view.camera.target;
    if (d.Length() > 0) toward_eye = d.Normalized();
  }
  Real operator()(const P3d& p, const V3d& n) const { return n * (ortho ? toward_eye : eye - p); }
};

// Joins segments (vertex pairs) into as few polylines as possible and records them: long chains
// are one primitive each instead of thousands, for every backend.
void AddChains(const TriangleMesh& mesh, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& segments, const Style& style) {
  if (segments.empty()) return;
  // Segments at each vertex.
  std::vector<std::uint32_t> vertices;
  vertices.reserve(2 * segments.size());
  for (const auto& [a, b] : segments) {
    vertices.push_back(a);
    vertices.push_back(b);
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  auto slot = [&](std::uint32_t v) { return static_cast<std::size_t>(std::lower_bound(vertices.begin(), vertices.end(), v) - vertices.begin()); };
  std::vector<std::uint32_t> first(vertices.size() + 1, 0), at(2 * segments.size());
  for (const auto& [a, b] : segments) {
    ++first[slot(a) + 1];
    ++first[slot(b) + 1];
  }
  for (std::size_t i = 0; i < vertices.size(); ++i) first[i + 1] += first[i];
  {
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::size_t s = 0; s < segments.size(); ++s) {
      at[fill[slot(segments[s].first)]++] = static_cast<std::uint32_t>(s);
      at[fill[slot(segments[s].second)]++] = static_cast<std::uint32_t>(s);
    }
  }
  std::vector<bool> used(segments.size(), false);
  auto walk = [&](std::uint32_t start_vertex, std::uint32_t s) {
    std::vector<P3d> points{mesh.vertices[start_vertex]};
    std::uint32_t v = start_vertex;
    while (true) {
      used[s] = true;
      v = segments[s].first == v ? segments[s].second : segments[s].first;
      points.push_back(mesh.vertices[v]);
      const std::size_t i = slot(v);
      if (first[i + 1] - first[i] != 2) break;  // an end or a branch point
      const std::uint32_t next = at[first[i]] == s ? at[first[i] + 1] : at[first[i]];
      if (used[next]) break;
      s = next;
    }
    const bool closed = points.size() > 3 && points.front() == points.back();
    if (closed) points.pop_back();
    CurrentFrame().AddPolyline(std::move(points), closed, style);
  };
  // Chains from their ends and branch points first, then the closed loops that remain.
  for (std::size_t i = 0; i < vertices.size(); ++i)
    if (first[i + 1] - first[i] != 2)
      for (std::uint32_t j = first[i]; j < first[i + 1]; ++j)
        if (!used[at[j]]) walk(vertices[i], at[j]);
  for (std::size_t s = 0; s < segments.size(); ++s)
    if (!used[s]) walk(segments[s].first, static_cast<std::uint32_t>(s));
}

Style LineStyle(const Color& col, ThinOrThick weight, Real offset) {
  Style style{col, static_cast<float>(weight)};
  style.offset = static_cast<float>(offset < 0 ? 10 * DefaultOffset() : offset);
  return style;
}

}  // namespace

const DrawCache& Solid::Cache() const {
  if (!cache_ || cache_->crease_degrees != crease_degrees_)
    cache_ = std::make_shared<const DrawCache>(DrawCache::Make(data_->mesh, data_->part, crease_degrees_));
  return *cache_;
}

void Solid::Shade(ShadeMode mode, Reflection reflection) const {
  if (IsEmpty()) return;
  const DrawCache& cache = Cache();
  if (std::any_of(colors_.begin(), colors_.end(), [](const Color& c) { return !c.none && c.a >= 1; }))
    CheckLampOutside(CurrentFrame(), cache.smooth, "Solid::Shade");
  for (std::size_t k = 0; k < cache.parts.size(); ++k) {
    const Color& col = colors_[std::min<std::size_t>(cache.parts[k], colors_.size() - 1)];
    if (col.none) continue;
    og::Mesh mesh = mode == SMOOTH ? cache.smooth[k] : cache.flat[k];
    mesh.reflecting = reflection == REFLECTING;
    mesh.style = Style{col, 0};
    CurrentFrame().items.push_back(std::move(mesh));
  }
}

void Solid::Contour(const Color& col, ThinOrThick weight, Real offset) const {
  if (col.none || IsEmpty()) return;
  const DrawCache& cache = Cache();
  const EyeTest facing(CurrentFrame().view);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> segments;
  for (const DrawCache::Edge& e : cache.edges) {
    bool show = e.sharp;
    if (!show) {
      const P3d m = 0.5 * (cache.mesh.vertices[e.a] + cache.mesh.vertices[e.b]);
      show = (facing(m, cache.face_normals[e.f1]) > 0) != (facing(m, cache.face_normals[e.f2]) > 0);
    }
    if (show) segments.emplace_back(e.a, e.b);
  }
  AddChains(cache.mesh, segments, LineStyle(col, weight, offset));
}

void Solid::ShadeWithContour(const Color& col, ThinOrThick weight, ShadeMode mode, Reflection reflection) const {
  Shade(mode, reflection);
  Contour(col, weight);
}

void Solid::WireFrame(const Color& col, ThinOrThick weight, Real offset) const {
  if (col.none || IsEmpty()) return;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> segments;
  const DrawCache& cache = Cache();
  for (const DrawCache::Edge& e : cache.edges) segments.emplace_back(e.a, e.b);
  AddChains(cache.mesh, segments, LineStyle(col, weight, offset));
}

}  // namespace og
