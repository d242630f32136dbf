#include "mesh_topology.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "og/core/error.h"

namespace og::solids_detail {

namespace {

V3d NewellNormal(const std::vector<P3d>& v, const std::vector<std::uint32_t>& f) {
  V3d n;
  for (std::size_t k = 0; k < f.size(); ++k) {
    const P3d& a = v[f[k]];
    const P3d& b = v[f[(k + 1) % f.size()]];
    n += V3d((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  return n;
}

// Ear clipping in the plane that drops the normal's largest coordinate.
void ClipEars(const std::vector<P3d>& v, const std::vector<std::uint32_t>& f, const V3d& n,
              std::vector<TriangleMesh::Triangle>& out) {
  const int drop = std::fabs(n.x) >= std::fabs(n.y) && std::fabs(n.x) >= std::fabs(n.z) ? 0 : std::fabs(n.y) >= std::fabs(n.z) ? 1 : 2;
  const Real sign = (drop == 0 ? n.x : drop == 1 ? n.y : n.z) > 0 ? 1 : -1;
  auto uv = [&](std::uint32_t i) {
    const P3d& p = v[i];
    return drop == 0 ? P2d(p.y, p.z) : drop == 1 ? P2d(p.z, p.x) : P2d(p.x, p.y);
  };
  auto cross = [&](const P2d& a, const P2d& b, const P2d& c) { return sign * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)); };
  std::vector<std::uint32_t> ring = f;
  std::size_t guard = 0;
  while (ring.size() > 3 && guard++ < 4 * f.size() * f.size()) {
    bool clipped = false;
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const std::size_t i0 = (k + ring.size() - 1) % ring.size(), i2 = (k + 1) % ring.size();
      const P2d a = uv(ring[i0]), b = uv(ring[k]), c = uv(ring[i2]);
      if (cross(a, b, c) <= 0) continue;  // a reflex or flat corner is no ear
      bool empty = true;
      for (std::size_t j = 0; j < ring.size() && empty; ++j) {
        if (j == i0 || j == k || j == i2) continue;
        const P2d p = uv(ring[j]);
        empty = !(cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0);
      }
      if (!empty) continue;
      out.push_back({ring[i0], ring[k], ring[i2]});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
      break;
    }
    if (!clipped) break;
  }
  if (ring.size() == 3) out.push_back({ring[0], ring[1], ring[2]});
}

bool IsConvex(const std::vector<P3d>& v, const std::vector<std::uint32_t>& f, const V3d& n) {
  for (std::size_t k = 0; k < f.size(); ++k) {
    const P3d& a = v[f[k]];
    const P3d& b = v[f[(k + 1) % f.size()]];
    const P3d& c = v[f[(k + 2) % f.size()]];
    if (((b - a) ^ (c - b)) * n < 0) return false;
  }
  return true;
}

}  // namespace

std::vector<TriangleMesh::Triangle> TriangulatePolygons(const std::vector<P3d>& vertices,
                                                        const std::vector<std::vector<std::uint32_t>>& polygons,
                                                        std::vector<std::uint16_t>& parts, const std::string& who) {
  std::vector<TriangleMesh::Triangle> out;
  std::vector<std::uint16_t> out_parts;
  out.reserve(polygons.size() * 2);
  for (std::size_t p = 0; p < polygons.size(); ++p) {
    const auto& f = polygons[p];
    for (const std::uint32_t i : f)
      if (i >= vertices.size())
        throw Error(who + ": a face uses vertex " + std::to_string(i + 1) + " of only " + std::to_string(vertices.size()));
    if (f.size() < 3) throw Error(who + ": a face has fewer than three vertices");
    const std::size_t before = out.size();
    if (f.size() == 3) {
      out.push_back({f[0], f[1], f[2]});
    } else {
      const V3d n = NewellNormal(vertices, f);
      if (!(n.Length() > 0)) continue;  // no area: nothing to bound
      if (IsConvex(vertices, f, n)) {
        for (std::size_t k = 1; k + 1 < f.size(); ++k) out.push_back({f[0], f[k], f[k + 1]});
      } else {
        ClipEars(vertices, f, n, out);
        if (out.size() - before != f.size() - 2) throw Error(who + ": a face of " + std::to_string(f.size()) + " vertices cannot be triangulated");
      }
    }
    out_parts.insert(out_parts.end(), out.size() - before, parts.empty() ? 0 : parts[p]);
  }
  parts = std::move(out_parts);
  return out;
}

namespace {

struct PointHash {
  std::size_t operator()(const P3d& p) const {
    const std::hash<Real> h;
    return h(p.x) ^ (h(p.y) * 0x9e3779b97f4a7c15ull) ^ (h(p.z) * 0xc2b2ae3d27d4eb4full);
  }
};

// Merges vertices of equal coordinates and drops the triangles that collapse.
void Weld(TriangleMesh& mesh, std::vector<std::uint16_t>& parts) {
  std::unordered_map<P3d, std::uint32_t, PointHash> index;
  index.reserve(mesh.vertices.size());
  std::vector<std::uint32_t> remap(mesh.vertices.size());
  std::vector<P3d> vertices;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto [it, fresh] = index.try_emplace(mesh.vertices[i], static_cast<std::uint32_t>(vertices.size()));
    if (fresh) vertices.push_back(mesh.vertices[i]);
    remap[i] = it->second;
  }
  std::size_t kept = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    TriangleMesh::Triangle t = mesh.triangles[f];
    for (auto& i : t) i = remap[i];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) continue;
    mesh.triangles[kept] = t;
    if (!parts.empty()) parts[kept] = parts[f];
    ++kept;
  }
  mesh.triangles.resize(kept);
  if (!parts.empty()) parts.resize(kept);
  mesh.vertices = std::move(vertices);
}

struct HalfEdge {
  std::uint64_t key;  // (min, max) vertex pair
  std::uint32_t face;
  std::uint8_t k;     // the edge from corner k to corner k + 1
  bool operator<(const HalfEdge& o) const { return key < o.key || (key == o.key && face < o.face) || (key == o.key && face == o.face && k < o.k); }
};

}  // namespace

void MakeManifold(TriangleMesh& mesh, std::vector<std::uint16_t>& parts, const std::string& who, bool weld,
                  std::vector<std::uint32_t>* origin) {
  if (weld) Weld(mesh, parts);
  const auto& tris = mesh.triangles;
  const std::size_t nt = tris.size();
  std::vector<HalfEdge> edges;
  edges.reserve(3 * nt);
  for (std::size_t f = 0; f < nt; ++f)
    for (std::uint8_t k = 0; k < 3; ++k) {
      std::uint32_t a = tris[f][k], b = tris[f][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      edges.push_back({(std::uint64_t(a) << 32) | b, static_cast<std::uint32_t>(f), k});
    }
  std::sort(edges.begin(), edges.end());
  // twin[3f + k]: the half-edge (3g + j) across the edge from corner k of triangle f.
  std::vector<std::uint32_t> twin(3 * nt, UINT32_MAX);
  std::size_t border = 0, unpaired = 0;
  auto from = [&](const HalfEdge& h) { return tris[h.face][h.k]; };
  auto opposite = [&](const HalfEdge& h) { return tris[h.face][(h.k + 2) % 3]; };
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].key == edges[i].key) ++j;
    const std::uint32_t u = static_cast<std::uint32_t>(edges[i].key >> 32);
    std::size_t forward = 0;
    for (std::size_t m = i; m < j; ++m) forward += from(edges[m]) == u;
    const std::size_t count = j - i;
    if (forward * 2 != count) {
      // More triangles run one way through the edge than the other: a hole or a bad orientation.
      if (count == 1) ++border;
      else ++unpaired;
    } else if (count == 2) {
      twin[3 * edges[i].face + edges[i].k] = 3 * edges[i + 1].face + edges[i + 1].k;
      twin[3 * edges[i + 1].face + edges[i + 1].k] = 3 * edges[i].face + edges[i].k;
    } else {
      // Several parts meet at the edge: sort the triangles around it and pair each one that runs
      // v → u with the next one (which runs u → v): the two bound one wedge of material.
      const std::uint32_t v = static_cast<std::uint32_t>(edges[i].key & 0xffffffffu);
      const P3d& pu = mesh.vertices[u];
      const V3d e = (mesh.vertices[v] - pu).Normalized();
      const V3d r1 = (std::fabs(e.x) < 0.9 ? V3d(1, 0, 0) ^ e : V3d(0, 1, 0) ^ e).Normalized(), r2 = e ^ r1;
      struct Around {
        Real angle;
        bool forward;  // runs u → v
        std::size_t m;
      };
      std::vector<Around> around;
      for (std::size_t m = i; m < j; ++m) {
        const V3d w = mesh.vertices[opposite(edges[m])] - pu;
        around.push_back({std::atan2(w * r2, w * r1), from(edges[m]) == u, m});
      }
      // Triangles folded onto each other (two parts that share a face there) have one angle: the
      // one running u → v, whose material lies at smaller angles, comes first.
      std::sort(around.begin(), around.end(), [](const Around& x, const Around& y) {
        if (std::fabs(x.angle - y.angle) > 1e-12) return x.angle < y.angle;
        return x.forward > y.forward;
      });
      bool ok = true;
      for (std::size_t s = 0; s < count; ++s) {
        const HalfEdge& h = edges[around[s].m];
        if (from(h) == u) continue;  // runs u → v: paired by its predecessor
        const HalfEdge& g = edges[around[(s + 1) % count].m];
        if (from(g) != u) {
          ok = false;
          break;
        }
        twin[3 * h.face + h.k] = 3 * g.face + g.k;
        twin[3 * g.face + g.k] = 3 * h.face + h.k;
      }
      if (!ok) ++unpaired;
    }
    i = j;
  }
  if (border > 0 || unpaired > 0) {
    std::string what;
    if (border > 0) what = std::to_string(border) + " border edge" + (border == 1 ? "" : "s");
    if (unpaired > 0)
      what += (what.empty() ? "" : " and ") + std::to_string(unpaired) + " edge" + (unpaired == 1 ? "" : "s") +
              " whose triangles do not agree in orientation";
    throw Error(who + " is not closed: " + what);
  }
  // Corners joined across twin edges form the fans around each vertex; one vertex a fan.
  std::vector<std::uint32_t> parent(3 * nt);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  for (std::uint32_t h = 0; h < 3 * nt; ++h) {
    const std::uint32_t g = twin[h];
    // Half-edge h runs from corner h to corner h + 1 of its triangle; g runs back, so corner h
    // meets corner g + 1 and corner h + 1 meets corner g.
    const std::uint32_t f = h / 3, k = h % 3, gf = g / 3, gk = g % 3;
    parent[find(3 * f + k)] = find(3 * gf + (gk + 1) % 3);
    parent[find(3 * f + (k + 1) % 3)] = find(3 * gf + gk);
  }
  std::vector<std::uint32_t> vertex_of_fan(3 * nt, UINT32_MAX), first_fan(mesh.vertices.size(), UINT32_MAX);
  std::vector<P3d> vertices = mesh.vertices;
  std::vector<std::uint32_t> made_from(mesh.vertices.size());
  std::iota(made_from.begin(), made_from.end(), 0u);
  for (std::uint32_t c = 0; c < 3 * nt; ++c) {
    const std::uint32_t root = find(c), v = tris[c / 3][c % 3];
    if (vertex_of_fan[root] == UINT32_MAX) {
      if (first_fan[v] == UINT32_MAX) {
        first_fan[v] = root;
        vertex_of_fan[root] = v;
      } else {
        vertex_of_fan[root] = static_cast<std::uint32_t>(vertices.size());  // a pinched vertex: a copy a fan
        vertices.push_back(mesh.vertices[v]);
        made_from.push_back(v);
      }
    }
  }
  // Only the vertices the triangles use, in the order they are first used.
  std::vector<std::uint32_t> compact(vertices.size(), UINT32_MAX);
  mesh.vertices.clear();
  if (origin) origin->clear();
  for (std::uint32_t c = 0; c < 3 * nt; ++c) {
    const std::uint32_t v = vertex_of_fan[find(c)];
    if (compact[v] == UINT32_MAX) {
      compact[v] = static_cast<std::uint32_t>(mesh.vertices.size());
      mesh.vertices.push_back(vertices[v]);
      if (origin) origin->push_back(made_from[v]);
    }
    mesh.triangles[c / 3][c % 3] = compact[v];
  }
}

std::vector<std::uint32_t> PieceOfTriangle(const TriangleMesh& mesh, int& count) {
  std::vector<std::uint32_t> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& t : mesh.triangles) {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  std::vector<std::uint32_t> label(mesh.vertices.size(), UINT32_MAX), piece(mesh.triangles.size());
  count = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const std::uint32_t r = find(mesh.triangles[f][0]);
    if (label[r] == UINT32_MAX) label[r] = static_cast<std::uint32_t>(count++);
    piece[f] = label[r];
  }
  return piece;
}

}  // namespace og::solids_detail
