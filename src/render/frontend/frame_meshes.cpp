#include "frame_meshes.h"

#include <cmath>

namespace og::frontend {

namespace {

bool Finite(const P3d& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace

std::vector<MeshPart> DrawableMeshes(const Frame& frame) {
  std::vector<MeshPart> parts;
  for (const Primitive& item : frame.items) {
    const Mesh* mesh = std::get_if<Mesh>(&item);
    if (!mesh || mesh->style.color.none || !(mesh->style.color.a > 0)) continue;
    const std::size_t n = mesh->vertices.size();
    // Which vertices can be drawn, once, rather than three times a triangle.
    std::vector<bool> finite(n);
    for (std::size_t i = 0; i < n; ++i) finite[i] = Finite(mesh->vertices[i]);
    const std::size_t count = mesh->indices.size() - mesh->indices.size() % 3;
    const auto drawable = [&](std::size_t t) {
      const std::uint32_t a = mesh->indices[t], b = mesh->indices[t + 1], c = mesh->indices[t + 2];
      return a < n && b < n && c < n && finite[a] && finite[b] && finite[c];
    };
    std::size_t t = 0;
    while (t < count && drawable(t)) t += 3;
    MeshPart& part = parts.emplace_back();
    part.mesh = mesh;
    part.smooth = mesh->normals.size() == n;
    if (t == count) {  // all of them: no copy
      part.indices = std::span(mesh->indices.data(), count);
    } else {
      part.kept.assign(mesh->indices.begin(), mesh->indices.begin() + static_cast<std::ptrdiff_t>(t));
      for (; t < count; t += 3)
        if (drawable(t)) part.kept.insert(part.kept.end(), {mesh->indices[t], mesh->indices[t + 1], mesh->indices[t + 2]});
      part.indices = part.kept;
    }
    if (part.indices.empty()) parts.pop_back();
  }
  return parts;
}

std::size_t TriangleCount(const std::vector<MeshPart>& parts) {
  std::size_t n = 0;
  for (const MeshPart& p : parts) n += p.indices.size() / 3;
  return n;
}

V3d TriangleNormal(const P3d& a, const P3d& b, const P3d& c) {
  const V3d n = (b - a) ^ (c - a);
  const Real length = n.Length();
  return length > 0 && std::isfinite(length) ? n / length : V3d(0, 0, 0);
}

}  // namespace og::frontend
