#include "gltf_backend.h"

#include "glb_file.h"
#include "og/core/atomic_file.h"
#include "og/core/error.h"

namespace og::gltf {

namespace {

class GltfBackend final : public Backend {
 public:
  void Open(int width, int height) override {
    RequireImageSize("", width, height);
    width_ = width;
    height_ = height;
  }
  void Render(const Frame& frame) override { frame_ = &frame; }
  void Finish(const std::string& path) override {
    if (!frame_) throw Error("cannot write " + path + ": no frame was rendered");
    if (frame_->view.Is2d()) throw Error("cannot write " + path + ": glTF export needs a 3D frame, and this one is 2D");
    AtomicFile file(path);
    try {
      WriteGlb(*frame_, width_, height_, file.TempPath());
    } catch (const Error& e) {
      throw Error("cannot write " + path + ": " + e.what());
    }
    file.Commit();
  }
  void Close() override { frame_ = nullptr; }

 private:
  int width_ = 0, height_ = 0;
  const Frame* frame_ = nullptr;
};

}  // namespace

std::unique_ptr<Backend> MakeBackend() { return std::make_unique<GltfBackend>(); }

}  // namespace og::gltf
