// The interface of the CGAL translation units (mesh_boolean.cpp, mesh_repair.cpp) to the rest of
// src/solids: Boolean operations, making valid solids from polygons, CGAL's checks, and the
// triangulation of cut faces. Nothing of CGAL is visible here.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "og/core/p3d.h"
#include "solid_data.h"

namespace og::solids_detail {

enum class BooleanOp { Union, Intersection, Difference };

// The solids' coordinates lie on multiples of 2^-32 where they are smaller than 2^20, so that faces
// meant to lie in one plane — the sides of boxes computed from different corners, the caps of
// prisms made from one cosine — do lie in it exactly, and the Boolean operations see them as
// coplanar instead of a hair apart. The move is at most 1.2·10^-10 units.
inline Real Snap(Real x) {
  constexpr Real kGrid = 4294967296.0;  // 2^32
  return std::fabs(x) < 1048576.0 ? std::nearbyint(x * kGrid) / kGrid : x;
}

// The solid moved by t (faces turned back outward when t reflects); the exact coordinates, where
// the solid keeps them, are moved exactly.
std::shared_ptr<const SolidData> Transformed(const std::shared_ptr<const SolidData>& solid, const Affine& t);

// The solid bounded by the result of `op` on a and b, b's triangles in the parts `b_parts` (one a
// triangle of b). Computed with CGAL's corefinement on doubles with exact predicates; when that
// result is not valid (rounded intersection points that make triangles cross), the step is done
// again with exact constructions, and the exact coordinates are kept when their rounding is not
// valid either.
std::shared_ptr<const SolidData> Boolean(const std::shared_ptr<const SolidData>& a, const std::shared_ptr<const SolidData>& b,
                                         const std::vector<std::uint16_t>& b_parts, BooleanOp op);

// Polygons (counter-clockwise from outside, vertices from 0) with a part a polygon, made into a
// valid solid: faces triangulated, non-manifold edges and vertices of parts that share them
// separated, each closed part turned outward unless it is a cavity, and parts that overlap or
// touch united. Throws og::Error naming `who` for a non-finite coordinate, border edges ("12
// border edges"), a part that intersects itself, and degenerate input.
std::shared_ptr<const SolidData> MakeSolid(std::vector<P3d> vertices, const std::vector<std::vector<std::uint32_t>>& polygons,
                                           const std::vector<std::uint16_t>& parts, const std::string& who);

// A mesh already known to be closed, oriented and free of self-intersections (transformed copies).
std::shared_ptr<const SolidData> TrustedSolid(TriangleMesh mesh, std::vector<std::uint16_t> parts);

// CGAL's checks of a solid (of its exact coordinates where it keeps them): empty when valid, else
// the first fault.
std::string Diagnose(const SolidData& solid);

// The triangles of the polygons with holes (even-odd) in a plane of the given normal.
TriangleMesh TriangulatePolygons(const std::vector<std::vector<P3d>>& loops, const V3d& normal);

// How long the last Boolean took in each stage (processor seconds), for the benchmarks' account of
// where the time goes. Large operands are copied into CGAL's meshes on two threads at once (the
// longer copy counts), and the result's triangles are copied out beside its check.
struct BooleanTimes {
  double to_kernel = 0;  // making CGAL's meshes from the operands
  double fast = 0;       // corefinement with rounded constructions
  double check = 0;      // the validity check of the result (of a large one, the half scanned here)
  double exact = 0;      // the step again with exact constructions (0 when not needed)
  double from_kernel = 0;  // the result's triangles (beside the check on large operands)
  double step = 0;         // a step kept on doubles: the stages along the longer thread
  std::size_t rounded_points = 0;  // vertices of the result on doubles whose intersection point was rounded
  bool used_exact = false;
  bool kept_exact = false;
};
const BooleanTimes& LastBooleanTimes();

}  // namespace og::solids_detail
