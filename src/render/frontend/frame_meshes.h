// FrameMeshes: the triangle meshes of a frame as the file exporters write them — each drawn mesh
// with the triangles that can be drawn (corners in range and finite), its colour, whether it
// has a normal a vertex — and the frame's lines, in world coordinates.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "og/draw/frame.h"

namespace og::frontend {

// Moved, never copied: `indices` refers to the mesh's own indices where all are drawable, and to
// `kept` otherwise.
struct MeshPart {
  const Mesh* mesh = nullptr;
  std::span<const std::uint32_t> indices;  // three a drawable triangle, into mesh->vertices
  std::vector<std::uint32_t> kept;
  bool smooth = false;  // mesh->normals has one normal a vertex

  MeshPart() = default;
  MeshPart(MeshPart&&) = default;
  MeshPart& operator=(MeshPart&&) = default;
};

// The meshes of visible colour that have at least one drawable triangle, in drawing order.
std::vector<MeshPart> DrawableMeshes(const Frame& frame);
std::size_t TriangleCount(const std::vector<MeshPart>& parts);

// The unit normal of the triangle a, b, c (counter-clockwise), or the zero vector if it has none.
V3d TriangleNormal(const P3d& a, const P3d& b, const P3d& c);

}  // namespace og::frontend
