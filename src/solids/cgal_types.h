// CGAL's types as src/solids uses them: the two kernels, their surface meshes and the KernelMesh a
// SolidData keeps. Included only by the two CGAL translation units (mesh_boolean.cpp,
// mesh_repair.cpp): CGAL is heavy to compile and stays out of every other file.
#pragma once
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solid_data.h"

namespace og::solids_detail {

// Exact predicates on doubles (the fast kernel) and exact, lazily evaluated constructions.
using FastKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FastMesh = CGAL::Surface_mesh<FastKernel::Point_3>;
using ExactMesh = CGAL::Surface_mesh<ExactKernel::Point_3>;

// CGAL's form of a solid: vertex i and face f are vertex i and triangle f of SolidData::mesh.
// `exact` is set when the coordinates are exact numbers whose rounding would not be valid;
// otherwise `fast` holds the doubles.
struct KernelMesh {
  std::optional<FastMesh> fast;
  std::optional<ExactMesh> exact;
};

// A copy of the solid's surface for CGAL to change: exact when `exact` (or when the solid's own
// coordinates are exact), else on doubles; its faces carry their parts in "f:og_part".
// `parts` (one a triangle) replaces the solid's own parts when given.
KernelMesh KernelCopy(const SolidData& solid, bool exact, const std::vector<std::uint16_t>* parts = nullptr);
bool HasExactCoordinates(const SolidData& solid);

// The mesh of the arrays (vertex and face indices as in them).
FastMesh ToFastMesh(const TriangleMesh& mesh);
ExactMesh ToExactMesh(const TriangleMesh& mesh);
ExactMesh ToExactMesh(const FastMesh& mesh);

// The arrays of a garbage-free mesh (the parts from its "f:og_part" property when present).
template <class Mesh>
void FromMesh(const Mesh& mesh, TriangleMesh& out, std::vector<std::uint16_t>* parts);

// The first pair of faces that cross (as CGAL's self-intersection test has it) among `faces` and
// all faces of the mesh; false when there is none. Every face when `faces` is null.
template <class Mesh>
bool FindCrossing(const Mesh& mesh, const std::vector<typename Mesh::Face_index>* faces, std::string* which);

}  // namespace og::solids_detail
