#include "og/geo3d/reg_dodecahedron.h"

#include <algorithm>
#include <cmath>

#include "og/core/error.h"

namespace og {

RegDodecahedron& RegDodecahedron::Def(const Color& col, Real side) {
  if (!(side > 0) || !std::isfinite(side)) throw Error("RegDodecahedron::Def: the side length must be positive");
  const Real phi = (1 + std::sqrt(5.0)) / 2, iphi = 1 / phi;
  // The cube's corners and three golden rectangles: edge length 2/φ.
  std::vector<P3d> v;
  for (int i = 0; i < 8; ++i) v.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  for (const Real s : {-1.0, 1.0})
    for (const Real t : {-1.0, 1.0}) {
      v.emplace_back(0, s * iphi, t * phi);
      v.emplace_back(s * iphi, t * phi, 0);
      v.emplace_back(s * phi, 0, t * iphi);
    }
  // A face for each of the twelve directions (0, ±φ, ±1) and their cyclic permutations: the
  // five vertices farthest along it, ordered counter-clockwise about it.
  std::vector<Face> faces;
  for (const Real s : {-1.0, 1.0})
    for (const Real t : {-1.0, 1.0})
      for (const V3d& n : {V3d(0, s * phi, t), V3d(t, 0, s * phi), V3d(s * phi, t, 0)}) {
        Real best = -1e300;
        for (const P3d& p : v) best = std::max(best, n * p.ToVector());
        Face face;
        for (std::size_t i = 0; i < v.size(); ++i)
          if (n * v[i].ToVector() > best - 1e-9) face.push_back(static_cast<std::uint32_t>(i));
        const V3d u = n.Normalized(), e1 = (v[face[0]].ToVector() - (v[face[0]].ToVector() * u) * u).Normalized(), e2 = u ^ e1;
        std::sort(face.begin(), face.end(), [&](std::uint32_t a, std::uint32_t b) {
          return std::atan2(v[a].ToVector() * e2, v[a].ToVector() * e1) < std::atan2(v[b].ToVector() * e2, v[b].ToVector() * e1);
        });
        faces.push_back(face);
      }
  // Turned so that a face lies on top: its normal (0, φ, 1) to z.
  RotMatrix r;
  r.FromDirection(V3d(0, phi, 1));
  const RotMatrix to_top = r.Transposed();
  for (P3d& p : v) p = P3d((side * phi / 2) * (to_top * p).ToVector());
  SetGeometry("RegDodecahedron::Def", std::move(v), std::move(faces));
  color_ = col;
  crease_degrees_ = 10;  // every edge is sharp (116.6° between faces)
  return *this;
}

}  // namespace og
