// WriteGlb: a 3D frame as binary glTF 2.0 — every mesh with its positions, unit normals (smooth
// meshes; flat ones leave them to the viewer, as glTF asks) and a material of its colour
// (REFLECTING: glossier), lines as line primitives of unlit materials (KHR_materials_unlit),
// filled areas as unlit triangles, and the camera. glTF is y-up: world (x, y, z) is (x, z, −y).
#pragma once
#include <string>

#include "og/draw/frame.h"

namespace og::gltf {

// Throws og::Error in one line for a 2D frame, a frame with nothing to write, or more than a GLB
// file can hold (4 GiB).
void WriteGlb(const Frame& frame, int width, int height, const std::string& path);

}  // namespace og::gltf
