#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Surface_mesh.h>

#include "solids_peer.h"

namespace og::bench {

namespace PMP = CGAL::Polygon_mesh_processing;
using FastMesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using ExactMesh = CGAL::Surface_mesh<CGAL::Epeck::Point_3>;

namespace {

template <class Mesh>
Mesh ToMesh(const TriangleMesh& m) {
  Mesh mesh;
  for (const P3d& p : m.vertices) mesh.add_vertex(typename Mesh::Point(p.x, p.y, p.z));
  for (const auto& t : m.triangles)
    mesh.add_face(typename Mesh::Vertex_index(t[0]), typename Mesh::Vertex_index(t[1]), typename Mesh::Vertex_index(t[2]));
  return mesh;
}

template <class Mesh>
void AddBox(Mesh& mesh, const P3d& lo, const P3d& hi, int turn) {
  typename Mesh::Vertex_index v[8];
  for (int i = 0; i < 8; ++i) {
    const double c[3] = {i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z};
    // Turned by 90° about y (turn 1: x ← z, z ← −x) or about x (turn 2: y ← −z, z ← y).
    const double p[3] = {turn == 1 ? c[2] : c[0], turn == 2 ? -c[2] : c[1], turn == 1 ? -c[0] : turn == 2 ? c[1] : c[2]};
    v[i] = mesh.add_vertex(typename Mesh::Point(p[0], p[1], p[2]));
  }
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    mesh.add_face(v[f[0]], v[f[1]], v[f[2]]);
    mesh.add_face(v[f[0]], v[f[2]], v[f[3]]);
  }
}

template <class Mesh>
std::size_t Menger(const std::vector<std::array<P3d, 2>>& boxes) {
  Mesh sponge;
  AddBox(sponge, P3d(-0.5, -0.5, -0.5), P3d(0.5, 0.5, 0.5), 0);
  for (int turn = 0; turn < 3; ++turn) {
    Mesh holes;
    for (const auto& b : boxes) AddBox(holes, b[0], b[1], turn);
    PMP::corefine_and_compute_difference(sponge, holes, sponge);
  }
  return sponge.number_of_faces();
}

}  // namespace

struct PlainCgal::Meshes {
  bool exact;
  FastMesh fast_a, fast_b;
  ExactMesh exact_a, exact_b;
};

PlainCgal::PlainCgal(const TriangleMesh& a, const TriangleMesh& b, bool exact) : meshes_(std::make_unique<Meshes>()) {
  meshes_->exact = exact;
  if (exact) {
    meshes_->exact_a = ToMesh<ExactMesh>(a);
    meshes_->exact_b = ToMesh<ExactMesh>(b);
  } else {
    meshes_->fast_a = ToMesh<FastMesh>(a);
    meshes_->fast_b = ToMesh<FastMesh>(b);
  }
}

PlainCgal::~PlainCgal() = default;

std::size_t PlainCgal::Difference(benchmark::State& state) const {
  auto run = [&](auto a, auto b) {  // copies: corefinement changes both operands
    state.ResumeTiming();
    PMP::corefine_and_compute_difference(a, b, a);
    state.PauseTiming();
    return a.number_of_faces();
  };
  state.PauseTiming();
  const std::size_t faces = meshes_->exact ? run(meshes_->exact_a, meshes_->exact_b) : run(meshes_->fast_a, meshes_->fast_b);
  state.ResumeTiming();
  return faces;
}

std::size_t PlainCgalMenger(const std::vector<std::array<P3d, 2>>& boxes, bool exact) {
  return exact ? Menger<ExactMesh>(boxes) : Menger<FastMesh>(boxes);
}

}  // namespace og::bench
