// CGAL's corefinement used plainly — Surface_mesh, corefine_and_compute_difference, no checks or
// repairs — as the peer of the solids benchmarks (solids_cgal_peer.cpp; CGAL stays in that file).
#pragma once
#include <benchmark/benchmark.h>

#include <array>
#include <memory>
#include <vector>

#include "og/solids/triangle_mesh.h"

namespace og::bench {

class PlainCgal {
 public:
  // The two operands as CGAL meshes on doubles (exact == false) or exact numbers.
  PlainCgal(const TriangleMesh& a, const TriangleMesh& b, bool exact);
  ~PlainCgal();
  // a minus b into a copy of a; the copies are made with the timer paused. Returns the triangles.
  std::size_t Difference(benchmark::State& state) const;

 private:
  struct Meshes;
  std::unique_ptr<Meshes> meshes_;
};

// The unit cube about the origin minus the boxes, then minus them turned about y and about x by
// 90° (coordinates swapped exactly), as Manifold's Menger sample: three corefinements. Returns
// the triangles of the result.
std::size_t PlainCgalMenger(const std::vector<std::array<P3d, 2>>& boxes, bool exact);

}  // namespace og::bench
