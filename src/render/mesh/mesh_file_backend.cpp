#include "mesh_file_backend.h"

#include "og/core/atomic_file.h"
#include "og/core/error.h"

namespace og::mesh {

namespace {

class MeshFileBackend final : public Backend {
 public:
  explicit MeshFileBackend(MeshFormat format) : format_(format) {}

  void Open(int width, int height) override { RequireImageSize("", width, height); }
  void Render(const Frame& frame) override { frame_ = &frame; }
  void Finish(const std::string& path) override {
    if (!frame_) throw Error("cannot write " + path + ": no frame was rendered");
    if (frame_->view.Is2d()) throw Error("cannot write " + path + ": mesh export needs a 3D frame, and this one is 2D");
    const std::vector<frontend::MeshPart> parts = frontend::DrawableMeshes(*frame_);
    if (parts.empty()) throw Error("cannot write " + path + ": the frame has no meshes");
    AtomicFile file(path);
    try {
      WriteMeshFile(parts, format_, file.TempPath());
    } catch (const Error& e) {
      throw Error("cannot write " + path + ": " + e.what());
    }
    file.Commit();
  }
  void Close() override { frame_ = nullptr; }

 private:
  MeshFormat format_;
  const Frame* frame_ = nullptr;
};

}  // namespace

std::unique_ptr<Backend> MakeBackend(MeshFormat format) { return std::make_unique<MeshFileBackend>(format); }

}  // namespace og::mesh
