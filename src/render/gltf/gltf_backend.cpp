#include "gltf_backend.h"

#include "../frontend/file_backend.h"
#include "glb_file.h"

namespace og::gltf {

namespace {

class GltfBackend final : public frontend::FileBackend {
 public:
  GltfBackend() : FileBackend("glTF export") {}

 private:
  void Write(const Frame& frame, int width, int height, const std::string& temp_path) override {
    WriteGlb(frame, width, height, temp_path);
  }
};

}  // namespace

std::unique_ptr<Backend> MakeBackend() { return std::make_unique<GltfBackend>(); }

}  // namespace og::gltf
