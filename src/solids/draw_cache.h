// DrawCache: what drawing a Solid needs that does not change with the camera — the shaded meshes
// of its parts (smooth normals split at sharp edges, or flat) and its edges with their two
// triangles — made once for a solid and a crease angle. It works on its own copy of the triangles
// in a canonical order (vertices by their coordinates, triangles by their vertices): CGAL's
// corefinement breaks ties between equal boxes by their addresses in memory, so the same Boolean
// can number its result differently from one run to the next, and a picture must not change.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "og/draw/frame.h"
#include "og/solids/triangle_mesh.h"

namespace og::solids_detail {

// A coordinate rounded to 24 bits, the precision the renderers draw with (float), and without the
// sign of a zero: the same Boolean may place an intersection point an ulp of a double apart from
// one run to the next (the point is rounded from another pair of triangles), which must not change
// a picture. std::round, not the current rounding mode (which CGAL's interval arithmetic changes).
inline Real DrawnCoordinate(Real x) {
  if (x == 0 || !std::isfinite(x)) return x == 0 ? 0.0 : x;
  int e = 0;
  std::frexp(x, &e);
  return std::ldexp(std::round(std::ldexp(x, 24 - e)), e - 24);
}

struct DrawCache {
  struct Edge {
    std::uint32_t a, b;    // vertices
    std::uint32_t f1, f2;  // triangles on either side
    bool sharp;            // their normals differ by more than the crease angle
  };
  Real crease_degrees = 30;
  TriangleMesh mesh;                 // the solid's triangles in the canonical order
  std::vector<std::uint16_t> part;   // their parts (empty: all part 0)
  std::vector<std::uint16_t> parts;  // the parts present, in order
  std::vector<Mesh> smooth;          // one a part in `parts`, normals a vertex
  std::vector<Mesh> flat;            // one a part, normals left to the renderer
  std::vector<V3d> face_normals;
  std::vector<Edge> edges;

  static DrawCache Make(const TriangleMesh& mesh, const std::vector<std::uint16_t>& part, Real crease_degrees);
};

}  // namespace og::solids_detail
