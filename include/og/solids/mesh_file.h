// Mesh files of triangle meshes: STL (binary), OBJ, PLY (binary) and OFF, chosen by the extension.
// Reading goes through assimp (Cad3Data's reader, which keeps single precision) after a check that
// the file holds what its header counts; writing (doubles, except STL's floats) is atomic: a
// temporary file renamed into place.
#pragma once
#include <string>

#include "og/solids/triangle_mesh.h"

namespace og {

// Throws og::Error (one line naming the file) for an unknown extension or a folder that cannot be
// written; nothing is left behind then.
void WriteMeshFile(const TriangleMesh& mesh, const std::string& path);

// The triangles of a model file, coordinates times `scale`, vertices of equal coordinates merged;
// a relative path is looked for as Cad3Data::ReadNewMember does. og::Error (one line naming the
// file) when it is missing, unreadable, truncated or holds fewer items than its header says.
TriangleMesh ReadMeshFile(const std::string& path, Real scale = 1);

}  // namespace og
