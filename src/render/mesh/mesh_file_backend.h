// The mesh files (STL, OBJ, PLY) behind the Backend interface: Render keeps the frame, Finish
// writes its meshes.
#pragma once
#include <memory>

#include "mesh_files.h"
#include "og/render/backend.h"

namespace og::mesh {

std::unique_ptr<Backend> MakeBackend(MeshFormat format);

}  // namespace og::mesh
