// EncodeMesh2: a triangle mesh as a compact POV-Ray mesh2 — positions and normals shared (welded
// after rounding), integer coordinates in the mesh's own frame placed by one scale and
// translation, and the triangles' indices as small differences, unpacked by a loop of POV-Ray's
// language where that is shorter than writing them out. A smooth surface of a few thousand
// triangles takes about 15 bytes a triangle, where plain "%.6f" text takes 55.
#pragma once
#include <optional>
#include <string>

#include "og/core/p3d.h"
#include "og/draw/frame.h"

namespace og::povray {

// POV-Ray's axes: left-handed with y up, so world (x, y, z) is POV-Ray's <x, z, y>.
inline P3d ToPov(const P3d& p) { return {p.x, p.z, p.y}; }
inline V3d ToPov(const V3d& v) { return {v.x, v.z, v.y}; }

struct Mesh2 {
  std::string body;       // "mesh2{…}" in integer coordinates
  P3d origin;             // POV-Ray coordinates of the integer frame's origin
  Real unit = 1;          // the length of one integer step
  std::size_t triangles = 0;
};

// The mesh's triangles with finite corners that stay triangles after rounding; nullopt when none
// does. Smooth meshes (a normal a vertex) keep their normals, flat ones are written without.
std::optional<Mesh2> EncodeMesh2(const Mesh& mesh);

}  // namespace og::povray
