#include "shadow_polygons.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include "polygon_tessellator.h"

namespace og::frontend {

namespace {

constexpr float kAmbient = 0.3f;  // the shaders' ambient term

// The plane of a mesh all of whose vertices lie on one (within 1e-9 of its size), with its unit
// normal; nothing for a curved or empty mesh.
struct MeshPlane {
  V3d n;
  Real d;
};

std::optional<MeshPlane> PlaneOf(const Mesh& mesh) {
  if (mesh.indices.size() < 3 || mesh.vertices.size() < 3) return std::nullopt;
  // Newell's normal over all triangles: robust for any triangulation.
  V3d normal;
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const P3d &a = mesh.vertices[mesh.indices[i]], &b = mesh.vertices[mesh.indices[i + 1]], &c = mesh.vertices[mesh.indices[i + 2]];
    normal += (b - a) ^ (c - a);
  }
  if (!(normal.Length() > 0) || !std::isfinite(normal.Length())) return std::nullopt;
  normal /= normal.Length();
  const P3d& o = mesh.vertices.front();
  Real size = 0;
  for (const P3d& p : mesh.vertices) size = std::max(size, (p - o).Length());
  const Real d = normal * o.ToVector();
  for (const P3d& p : mesh.vertices)
    if (std::fabs(normal * p.ToVector() - d) > 1e-9 * size) return std::nullopt;
  return MeshPlane{normal, d};
}

bool IsOpaqueSurface(const Primitive& item) {
  const Mesh* mesh = std::get_if<Mesh>(&item);
  return mesh && mesh->style.zbuffer && !mesh->style.color.none && mesh->style.color.a >= 1;
}

// A directed edge between two vertex indices, and how often it occurs uncancelled.
using EdgeCounts = std::map<std::pair<std::uint32_t, std::uint32_t>, int>;

// Adds the triangle's edges (counter-clockwise about the plane's normal) to `edges`, cancelling
// each against an opposite one: what remains is the boundary of the union of the triangles.
void AddTriangle(EdgeCounts& edges, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  for (const auto& [p, q] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
    auto opposite = edges.find({q, p});
    if (opposite != edges.end()) {
      if (--opposite->second == 0) edges.erase(opposite);
    } else {
      ++edges[{p, q}];
    }
  }
}

// The remaining edges as closed loops of points: every vertex has as many edges in as out, so
// walking from any edge along unused ones always comes back.
void AppendLoops(EdgeCounts& edges, const std::vector<P3d>& points, std::vector<std::vector<P3d>>& loops) {
  std::multimap<std::uint32_t, std::uint32_t> out;
  for (const auto& [edge, count] : edges)
    for (int k = 0; k < count; ++k) out.emplace(edge.first, edge.second);
  while (!out.empty()) {
    auto it = out.begin();
    const std::uint32_t start = it->first;
    std::vector<P3d> loop;
    std::uint32_t at = start;
    while (it != out.end()) {
      loop.push_back(points[at]);
      at = it->second;
      out.erase(it);
      if (at == start) break;
      it = out.find(at);
    }
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  edges.clear();
}

// The shadow of one caster on the plane: its triangles cast from the light, each turned
// counter-clockwise about n; triangles not between the light and the plane cast none here.
void AddCaster(const Mesh& caster, const ShadowLight& light, const MeshPlane& plane, std::vector<std::vector<P3d>>& loops) {
  std::vector<P3d> shadow(caster.vertices.size());
  std::vector<char> has(caster.vertices.size(), 0), above(caster.vertices.size(), 0);
  const Real eps = 1e-7 * (1 + std::fabs(plane.d));
  for (std::size_t i = 0; i < caster.vertices.size(); ++i)
    if (const auto s = light.OnPlane(caster.vertices[i], plane.n, plane.d)) {
      shadow[i] = *s;
      has[i] = 1;
      above[i] = plane.n * caster.vertices[i].ToVector() - plane.d > eps;
    }
  EdgeCounts edges;
  for (std::size_t i = 0; i + 2 < caster.indices.size(); i += 3) {
    const std::uint32_t a = caster.indices[i], b = caster.indices[i + 1], c = caster.indices[i + 2];
    if (a >= shadow.size() || b >= shadow.size() || c >= shadow.size() || !has[a] || !has[b] || !has[c]) continue;
    if (!above[a] && !above[b] && !above[c]) continue;  // lying on the receiver: its own shadow is nothing
    const Real turn = ((shadow[b] - shadow[a]) ^ (shadow[c] - shadow[a])) * plane.n;
    if (!(std::fabs(turn) > 0)) continue;  // edge-on to the light: no area
    if (turn > 0) AddTriangle(edges, a, b, c);
    else AddTriangle(edges, a, c, b);
  }
  AppendLoops(edges, shadow, loops);
}

// The receiver's own outline, counter-clockwise about n.
std::vector<std::vector<P3d>> OutlineOf(const Mesh& receiver, const MeshPlane& plane) {
  EdgeCounts edges;
  for (std::size_t i = 0; i + 2 < receiver.indices.size(); i += 3) {
    const std::uint32_t a = receiver.indices[i], b = receiver.indices[i + 1], c = receiver.indices[i + 2];
    const auto& v = receiver.vertices;
    if (a >= v.size() || b >= v.size() || c >= v.size()) continue;
    const Real turn = ((v[b] - v[a]) ^ (v[c] - v[a])) * plane.n;
    if (!(std::fabs(turn) > 0)) continue;
    if (turn > 0) AddTriangle(edges, a, b, c);
    else AddTriangle(edges, a, c, b);
  }
  std::vector<std::vector<P3d>> loops;
  AppendLoops(edges, receiver.vertices, loops);
  return loops;
}

}  // namespace

bool IsPlaneMesh(const Mesh& mesh) { return PlaneOf(mesh).has_value(); }

Color InTheShade(const Color& base) {
  return {base.r * kAmbient, base.g * kAmbient, base.b * kAmbient, base.a};
}

std::vector<ShadowPolygon> ShadowPolygons(const Frame& frame) {
  std::vector<ShadowPolygon> result;
  if (!frame.shadows || frame.view.Is2d()) return result;
  const ShadowLight light = frame.Light();
  PolygonTessellator tessellator;
  for (std::size_t r = 0; r < frame.items.size(); ++r) {
    if (!IsOpaqueSurface(frame.items[r])) continue;
    const Mesh& receiver = std::get<Mesh>(frame.items[r]);
    if (!receiver.colors.empty()) continue;  // one colour in the shade: the receiver must have one
    std::optional<MeshPlane> plane = PlaneOf(receiver);
    if (!plane) continue;
    // Orient the plane toward the light; a light in the plane, or rays along it, cast nothing on it.
    const P3d& o = receiver.vertices.front();
    const Real toward = light.central ? plane->n * (light.position - o) : plane->n * light.direction;
    if (!(std::fabs(toward) > 1e-9)) continue;
    if (toward < 0) *plane = {-1.0 * plane->n, -plane->d};
    // The side the camera sees turned away from the light is dark already: no shadow to add.
    const Camera& camera = frame.view.camera;
    const V3d to_eye = camera.ortho ? camera.eye - camera.target : camera.eye - o;
    if (plane->n * to_eye < 0) continue;
    std::vector<std::vector<P3d>> loops;
    for (std::size_t c = 0; c < frame.items.size(); ++c)
      if (c != r && IsOpaqueSurface(frame.items[c])) AddCaster(std::get<Mesh>(frame.items[c]), light, *plane, loops);
    if (loops.empty()) continue;
    std::vector<std::vector<P3d>> shadow, on_receiver;
    tessellator.Outline(loops, plane->n, 1, shadow);
    if (shadow.empty()) continue;
    // Cut to the receiver: the union's loops (winding one) with the receiver's, where both cover.
    for (auto& loop : OutlineOf(receiver, *plane)) shadow.push_back(std::move(loop));
    tessellator.Outline(shadow, plane->n, 2, on_receiver);
    if (on_receiver.empty()) continue;
    Style style = receiver.style;
    style.color = InTheShade(receiver.style.color);
    result.push_back({r, FilledPolygon{std::move(on_receiver), style}});
  }
  return result;
}

}  // namespace og::frontend
