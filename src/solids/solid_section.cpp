// Sections of a solid with a plane: the cut polygons (SectionWithPlane), the two parts
// (SplitByPlane), and how a section is drawn.
#include "og/solids/solid_section.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "draw_cache.h"
#include "mesh_kernel.h"
#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/drawing3d.h"
#include "og/solids/solid.h"

namespace og {

namespace {

// Twice the signed area of a loop about the normal n (Newell).
Real TwiceArea(const std::vector<P3d>& loop, const V3d& n) {
  V3d sum;
  for (std::size_t k = 0; k < loop.size(); ++k) sum += loop[k].ToVector() ^ loop[(k + 1) % loop.size()].ToVector();
  return sum * n;
}

// The loops as they are drawn: coordinates at the renderers' precision, each loop from its least
// point, the loops in the order of those points — the same picture whatever order the solid's
// triangles come in (see DrawCache).
std::vector<std::vector<P3d>> DrawnLoops(const std::vector<std::vector<P3d>>& loops) {
  using solids_detail::DrawnCoordinate;
  auto less = [](const P3d& p, const P3d& q) { return p.x < q.x || (p.x == q.x && (p.y < q.y || (p.y == q.y && p.z < q.z))); };
  std::vector<std::vector<P3d>> drawn;
  for (const auto& loop : loops) {
    std::vector<P3d> d;
    for (const P3d& p : loop) d.push_back(P3d(DrawnCoordinate(p.x), DrawnCoordinate(p.y), DrawnCoordinate(p.z)));
    std::rotate(d.begin(), std::min_element(d.begin(), d.end(), less), d.end());
    drawn.push_back(std::move(d));
  }
  std::sort(drawn.begin(), drawn.end(), [&](const std::vector<P3d>& a, const std::vector<P3d>& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), less);
  });
  return drawn;
}

}  // namespace

Real SolidSection::Area() const {
  Real area = 0;
  for (const auto& loop : loops_) area += TwiceArea(loop, plane_.GetNormal()) / 2;
  return area;
}

void SolidSection::Draw(const Color& col, ThinOrThick weight, Real offset) const {
  Style style{col, static_cast<float>(weight)};
  style.offset = static_cast<float>(offset < 0 ? 10 * DefaultOffset() : offset);
  for (auto& loop : DrawnLoops(loops_)) CurrentFrame().AddPolyline(std::move(loop), true, style);
}

void SolidSection::Shade(const Color& col) const {
  if (col.none || loops_.empty()) return;
  const TriangleMesh cut = solids_detail::TriangulatePolygons(DrawnLoops(loops_), plane_.GetNormal());
  Mesh mesh;
  mesh.vertices = cut.vertices;
  mesh.normals.assign(cut.vertices.size(), plane_.GetNormal());
  for (const auto& t : cut.triangles) mesh.indices.insert(mesh.indices.end(), t.begin(), t.end());
  mesh.style = Style{col, 0};
  CurrentFrame().items.push_back(std::move(mesh));
}

void SolidSection::ShadeWithContour(const Color& fill, const Color& line, ThinOrThick weight) const {
  Shade(fill);
  Draw(line, weight);
}

SolidSection Solid::SectionWithPlane(const Plane& plane) const {
  const TriangleMesh& mesh = Mesh();
  const V3d& n = plane.GetNormal();
  const Real d = n * plane.GetPoint().ToVector();
  // Which side each vertex is on; a vertex in the plane counts as in front (a symbolic push
  // forward), so every triangle crosses cleanly and the loops close.
  std::vector<Real> height(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) height[i] = n * mesh.vertices[i].ToVector() - d;
  auto front = [&](std::uint32_t v) { return height[v] >= 0; };
  auto key = [](std::uint32_t a, std::uint32_t b) { return a < b ? (std::uint64_t(a) << 32) | b : (std::uint64_t(b) << 32) | a; };
  // Each crossed triangle links the crossing of its edge from front to back to the crossing of its
  // edge from back to front: the cut's interior lies to the left, seen from the normal's side.
  std::unordered_map<std::uint64_t, std::uint64_t> next;
  std::unordered_map<std::uint64_t, P3d> point;
  auto crossing = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint64_t k = key(a, b);
    if (!point.count(k)) {
      const Real ha = height[a], hb = height[b];
      const P3d &pa = mesh.vertices[a], &pb = mesh.vertices[b];
      // From the end in front, so that a vertex in the plane is its own crossing.
      point[k] = ha >= 0 ? pa + (ha / (ha - hb)) * (pb - pa) : pb + (hb / (hb - ha)) * (pa - pb);
    }
    return k;
  };
  for (const auto& t : mesh.triangles) {
    std::uint64_t out = 0, in = 0;
    int crossings = 0;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      if (front(a) && !front(b)) out = crossing(a, b), ++crossings;
      if (!front(a) && front(b)) in = crossing(a, b), ++crossings;
    }
    if (crossings == 2) next[out] = in;
  }
  std::vector<std::vector<P3d>> loops;
  std::unordered_map<std::uint64_t, bool> done;
  for (const auto& [start, unused] : next) {
    if (done.count(start)) continue;
    std::vector<P3d> loop;
    std::uint64_t k = start;
    while (!done.count(k)) {
      done[k] = true;
      const P3d& p = point.at(k);
      if (loop.empty() || p != loop.back()) loop.push_back(p);
      const auto it = next.find(k);
      if (it == next.end()) break;
      k = it->second;
    }
    while (loop.size() > 1 && loop.front() == loop.back()) loop.pop_back();
    // Where the solid only touches the plane the loop has no area.
    if (loop.size() >= 3 && std::fabs(TwiceArea(loop, n)) > 0) loops.push_back(std::move(loop));
  }
  return SolidSection(plane, std::move(loops));
}

void Solid::SplitByPlane(const Plane& plane, Solid& front, Solid& back) const {
  if (IsEmpty()) {
    front = back = *this;
    return;
  }
  // A box on the front side of the plane, one of its faces in the plane, beyond the solid.
  P3d lo, hi;
  GetBoundingBox(lo, hi);
  const P3d c = plane.NormalProjectionOfPoint(0.5 * (lo + hi));
  const Real r = 2 * (hi - lo).Length() + (0.5 * (lo + hi)).Distance(c) + 1;
  const V3d& n = plane.GetNormal();
  const V3d u = (std::fabs(n.x) < 0.9 ? V3d(1, 0, 0) ^ n : V3d(0, 1, 0) ^ n).Normalized(), v = n ^ u;
  TriangleMesh box;
  for (int i = 0; i < 8; ++i)
    box.vertices.push_back(c + ((i & 1) ? r : -r) * u + ((i & 2) ? r : -r) * v + ((i & 4) ? r : 0.0) * n);
  // (u, v, n) is right-handed: the corner order of Box, faces counter-clockwise from outside.
  static const int kFaces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : kFaces) {
    box.triangles.push_back({std::uint32_t(f[0]), std::uint32_t(f[1]), std::uint32_t(f[2])});
    box.triangles.push_back({std::uint32_t(f[0]), std::uint32_t(f[2]), std::uint32_t(f[3])});
  }
  Solid half;
  half.Def(GetColor(), std::move(box), "the half space of SplitByPlane");
  front = Intersection(half);
  back = Difference(half);
}

}  // namespace og
