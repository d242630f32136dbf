// WriteStl, WriteObj, WritePly: the frame's triangle meshes as mesh files for other programs —
// binary STL (triangles with their normals), Wavefront OBJ (shared positions and normals, vertex
// colours, one object a mesh) and binary PLY (positions, normals, colours, one list of faces).
// World coordinates, z up, as the frame has them; lines, labels and pictures are not meshes and
// are left out. Each throws og::Error in one line for a frame without meshes or with more than
// the format can hold; the caller writes through AtomicFile.
#pragma once
#include <string>
#include <vector>

#include "../frontend/frame_meshes.h"

namespace og::mesh {

enum class MeshFormat { Stl, Obj, Ply };

void WriteMeshFile(const std::vector<frontend::MeshPart>& parts, MeshFormat format, const std::string& path);

}  // namespace og::mesh
