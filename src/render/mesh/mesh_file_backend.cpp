#include "mesh_file_backend.h"

#include "../frontend/file_backend.h"
#include "og/core/error.h"

namespace og::mesh {

namespace {

class MeshFileBackend final : public frontend::FileBackend {
 public:
  explicit MeshFileBackend(MeshFormat format) : FileBackend("mesh export"), format_(format) {}

 private:
  void Write(const Frame& frame, int /*width*/, int /*height*/, const std::string& temp_path) override {
    const std::vector<frontend::MeshPart> parts = frontend::DrawableMeshes(frame);
    if (parts.empty()) throw Error("the frame has no meshes");
    WriteMeshFile(parts, format_, temp_path);
  }

  MeshFormat format_;
};

}  // namespace

std::unique_ptr<Backend> MakeBackend(MeshFormat format) { return std::make_unique<MeshFileBackend>(format); }

}  // namespace og::mesh
