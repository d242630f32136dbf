// The registry of backends: one line a backend. A new output is a folder of src/render with a
// factory, and its line here.
#include "og/render/backend.h"

#include <algorithm>

#include "cpu/cpu_backend.h"
#include "gl/gl_backend.h"
#include "gltf/gltf_backend.h"
#include "mesh/mesh_file_backend.h"
#include "og/core/error.h"
#include "povray/povray_backend.h"
#include "vector/vector_file_backend.h"

namespace og {

Image Backend::ReadBack() { throw Error("this backend writes files and makes no picture to read back"); }

const std::vector<BackendInfo>& Backends() {
  static const std::vector<BackendInfo> backends = {
      {"cpu", "png", "png", "pictures by the CPU rasteriser", true, &cpu::MakeBackend},
      {"gl", "png", "png", "pictures by OpenGL (EGL, no display)", true, &gl::MakeBackend},
      {"svg", "svg", "svg", "SVG", false, +[] { return vector::MakeBackend(VectorFormat::Svg); }},
      {"pdf", "pdf", "pdf", "PDF", false, +[] { return vector::MakeBackend(VectorFormat::Pdf); }},
      {"eps", "eps", "eps", "Encapsulated PostScript", false, +[] { return vector::MakeBackend(VectorFormat::Eps); }},
      {"pov", "pov", "pov", "POV-Ray scene (3D frames)", false, &povray::MakeSceneBackend},
      {"pov-png", "pov-png", "png", "picture rendered by povray (3D frames)", false, &povray::MakePictureBackend},
      {"glb", "glb", "glb", "binary glTF 2.0: meshes, lines, camera (3D frames)", false, &gltf::MakeBackend},
      {"obj", "obj", "obj", "Wavefront OBJ of the meshes (3D frames)", false, +[] { return mesh::MakeBackend(mesh::MeshFormat::Obj); }},
      {"stl", "stl", "stl", "binary STL of the meshes (3D frames)", false, +[] { return mesh::MakeBackend(mesh::MeshFormat::Stl); }},
      {"ply", "ply", "ply", "binary PLY of the meshes (3D frames)", false, +[] { return mesh::MakeBackend(mesh::MeshFormat::Ply); }},
  };
  return backends;
}

const BackendInfo* FindBackend(std::string_view name) {
  const auto& all = Backends();
  const auto found = std::find_if(all.begin(), all.end(), [&](const BackendInfo& b) { return b.name == name; });
  return found == all.end() ? nullptr : &*found;
}

const BackendInfo* FindBackendForFormat(std::string_view format) {
  const auto& all = Backends();
  const auto found = std::find_if(all.begin(), all.end(), [&](const BackendInfo& b) { return b.format == format; });
  return found == all.end() ? nullptr : &*found;
}

std::vector<std::string_view> BackendFormats() {
  std::vector<std::string_view> formats;
  for (const BackendInfo& b : Backends())
    if (std::find(formats.begin(), formats.end(), b.format) == formats.end()) formats.push_back(b.format);
  return formats;
}

}  // namespace og
