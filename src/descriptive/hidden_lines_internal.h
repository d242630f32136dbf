// The records and the image map behind HiddenLines (hidden_lines.cpp, hidden_lines_compute.cpp).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "og/descriptive/hidden_lines.h"

namespace og {

// A point of the image: x, y (y up) and the nearness q, larger toward the eye. For every view the
// map is projective, so segments stay segments and planes stay planes in (x, y, q): q is 1 / depth
// for a perspective, minus the depth for a parallel projection.
struct ImagePoint {
  Real x = 0, y = 0, q = 0;
};

struct HiddenLines::Projector {
  // Homogeneous rows: x = rx·P / rw·P and so on, P = (x, y, z, 1).
  std::array<Real, 4> rx{}, ry{}, rq{}, rw{};
  bool perspective = false;
  Real W(const P3d& p) const { return rw[0] * p.x + rw[1] * p.y + rw[2] * p.z + rw[3]; }
  ImagePoint operator()(const P3d& p) const {
    const Real w = W(p);
    auto dot = [&](const std::array<Real, 4>& r) { return (r[0] * p.x + r[1] * p.y + r[2] * p.z + r[3]) / w; };
    return {dot(rx), dot(ry), dot(rq)};
  }
  // The parameter along the segment AB in space of the point at image parameter s.
  Real SpaceParameter(Real s, Real wa, Real wb) const {
    if (!perspective) return s;
    return s * wa / ((1 - s) * wb + s * wa);
  }
  static Projector For(const Camera& camera);
  static Projector Parallel(const V3d& direction, const V3d& right, const V3d& up);
};

struct HiddenLines::Object {
  enum Kind { POLYHEDRON, POLYGON, SURFACE, LINE };
  Kind kind = POLYHEDRON;
  Color col = Black;
  float weight = 1;
  // Polyhedra and polygons: the faces and their triangles (vertex indices), the face normals.
  std::vector<P3d> vertices;
  std::vector<std::vector<std::uint32_t>> faces;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> triangle_face;
  std::vector<V3d> normals;
  bool closed = false;
  Real cos_crease = 0.866;
  // Surfaces: evaluated when the view is known.
  ParamSurface* surface = nullptr;
  int n1 = 120, n2 = 60;
  bool border = true;
  // Free lines.
  std::vector<P3d> points;
  bool line_closed = false;
};

struct HiddenLines::Line {
  Color col = Black;
  float weight = 1;
};

}  // namespace og
