/// TriangleMesh: vertices and triangles, the plain form in which a Solid hands out its surface and
/// in which mesh files are read and written. Triangles index the vertices from 0 and run
/// counter-clockwise seen from outside.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "og/core/p3d.h"

namespace og {

struct TriangleMesh {
  using Triangle = std::array<std::uint32_t, 3>;
  std::vector<P3d> vertices;
  std::vector<Triangle> triangles;

  bool Empty() const { return triangles.empty(); }
};

}  // namespace og
