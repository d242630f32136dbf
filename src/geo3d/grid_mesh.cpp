#include "grid_mesh.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "og/core/finite.h"

namespace og {

namespace {

// Keeps the vertices (normals, colours) that a triangle uses, renumbering the triangles.
void DropUnused(Mesh& mesh) {
  constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> renumbered(mesh.vertices.size(), kUnused);
  for (const std::uint32_t i : mesh.indices) renumbered[i] = 0;
  std::uint32_t kept = 0;
  for (std::size_t i = 0; i < renumbered.size(); ++i) {
    if (renumbered[i] == kUnused) continue;
    renumbered[i] = kept;
    mesh.vertices[kept] = mesh.vertices[i];
    if (!mesh.normals.empty()) mesh.normals[kept] = mesh.normals[i];
    if (!mesh.colors.empty()) mesh.colors[kept] = mesh.colors[i];
    ++kept;
  }
  mesh.vertices.resize(kept);
  if (!mesh.normals.empty()) mesh.normals.resize(kept);
  if (!mesh.colors.empty()) mesh.colors.resize(kept);
  for (std::uint32_t& i : mesh.indices) i = renumbered[i];
}

}  // namespace

void TriangulateGrid(Mesh& mesh, int m1, int m2) {
  const std::size_t count = mesh.vertices.size();
  bool all_finite = true;
  for (const P3d& p : mesh.vertices) all_finite = all_finite && Finite(p);
  for (V3d& n : mesh.normals)
    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) n = V3d(0, 0, 0);
  mesh.indices.reserve(mesh.indices.size() + 6 * count);
  for (int i = 0; i + 1 < m1; ++i)
    for (int j = 0; j + 1 < m2; ++j) {
      const auto a = static_cast<std::uint32_t>(i * m2 + j), b = a + static_cast<std::uint32_t>(m2);
      if (!all_finite && (!Finite(mesh.vertices[a]) || !Finite(mesh.vertices[b]) || !Finite(mesh.vertices[a + 1]) ||
                          !Finite(mesh.vertices[b + 1])))
        continue;
      mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  if (!all_finite) DropUnused(mesh);
}

}  // namespace og
