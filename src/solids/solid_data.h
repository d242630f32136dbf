// SolidData: what the copies of a Solid share — its triangles, which part of the operands each
// triangle came from (for its colour), and CGAL's form of the same surface, kept for the next
// Boolean operation. Immutable once made; private to src/solids (no CGAL here: KernelMesh is
// opaque, defined in cgal_types.h).
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "og/solids/triangle_mesh.h"

namespace og::solids_detail {

struct KernelMesh;

// p → m·p + shift, with any invertible m.
struct Affine {
  std::array<std::array<Real, 3>, 3> m{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  V3d shift{0, 0, 0};
  P3d operator()(const P3d& p) const {
    return P3d(m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + shift.x, m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + shift.y,
               m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + shift.z);
  }
  Real Determinant() const {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }
};

struct SolidData {
  TriangleMesh mesh;  // the coordinates rounded to doubles: what is drawn, measured and written
  // One entry a triangle: the index of the colour it is drawn in (the Solid keeps the colours).
  std::vector<std::uint16_t> part;
  // The same surface as CGAL holds it (exact numbers after a step that needed them); null when it
  // is to be made from `mesh`, or from `source` and `motions`.
  std::shared_ptr<const KernelMesh> kernel;
  // After a motion whose rounding might not keep the surface valid: its exact coordinates are
  // those of `source` moved by `motions` in turn, computed exactly when a Boolean needs them.
  std::shared_ptr<const SolidData> source;
  std::vector<Affine> motions;
  // Made by a step that needed exact constructions (rounded intersection points made triangles
  // cross): the next step starts with them.
  bool exact_prone = false;
};

}  // namespace og::solids_detail
