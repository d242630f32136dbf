// The volume of a closed polyhedron with outward faces, for the solid and model tests.
#pragma once
#include "og/geo3d/o3d.h"

namespace og::test {

// The divergence theorem over fan triangles of the faces.
inline Real Volume(const O3d& o) {
  Real v = 0;
  for (const auto& f : o.Faces())
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
      v += o.Vertices()[f[0]].ToVector() * (o.Vertices()[f[k]].ToVector() ^ o.Vertices()[f[k + 1]].ToVector()) / 6;
  return v;
}

}  // namespace og::test
