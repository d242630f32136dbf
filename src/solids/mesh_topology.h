// Combinatorics of triangle meshes without CGAL: polygons into triangles, and the closed 2-manifold
// an oriented triangle soup bounds — edges where several parts meet are paired around the edge so
// that each pair encloses one wedge of material, and vertices where the surface pinches are split.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "og/solids/triangle_mesh.h"

namespace og::solids_detail {

// Planar polygons (counter-clockwise from outside) as triangles: a fan where the polygon is
// convex, ear clipping in its plane otherwise; `parts` (one a polygon) becomes one a triangle.
// Polygons without area are left out. og::Error (naming `who`) for a polygon that cannot be cut.
std::vector<TriangleMesh::Triangle> TriangulatePolygons(const std::vector<P3d>& vertices,
                                                        const std::vector<std::vector<std::uint32_t>>& polygons,
                                                        std::vector<std::uint16_t>& parts, const std::string& who);

// Merges vertices of equal coordinates, drops triangles with two equal vertices, then pairs the
// edges and splits pinched vertices as described above. og::Error naming `who` when the surface is
// not closed ("12 border edges") or its triangles do not agree in orientation.
// Without `weld` the vertices are taken as they are; `origin`, when given, receives for every
// vertex of the result the index of the vertex it was made from.
void MakeManifold(TriangleMesh& mesh, std::vector<std::uint16_t>& parts, const std::string& who, bool weld = true,
                  std::vector<std::uint32_t>* origin = nullptr);

// The connected pieces: a label a triangle, and their number.
std::vector<std::uint32_t> PieceOfTriangle(const TriangleMesh& mesh, int& count);

}  // namespace og::solids_detail
