// A shaded unit sphere for the tests of the vector writers' smooth surfaces.
#pragma once
#include <cmath>
#include <cstdint>

#include "og/core/real.h"
#include "og/draw/frame.h"

namespace og::vector_tools {

// A unit sphere of `rings` × 2·`rings` quads about the pole `w` (`u`, `v` unit vectors with
// u × v = w), orange; normals at the vertices (SMOOTH) unless `flat`.
inline Mesh SphereMesh(int rings, const V3d& w, const V3d& u, const V3d& v, bool flat = false) {
  Mesh mesh;
  const int segments = 2 * rings;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= segments; ++j) {
      const Real theta = PI * i / rings, phi = 2 * PI * j / segments;
      const V3d n = std::cos(theta) * w + std::sin(theta) * (std::cos(phi) * u + std::sin(phi) * v);
      mesh.vertices.push_back(P3d(n));
      if (!flat) mesh.normals.push_back(n);
    }
  const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * (segments + 1) + j); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      if (i > 0) mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i, j + 1)});
      if (i + 1 < rings) mesh.indices.insert(mesh.indices.end(), {at(i, j + 1), at(i + 1, j), at(i + 1, j + 1)});
    }
  mesh.style.color = Color(0.9f, 0.5f, 0.2f);
  return mesh;
}

}  // namespace og::vector_tools
