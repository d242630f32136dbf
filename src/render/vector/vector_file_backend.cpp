#include "vector_file_backend.h"

#include "og/core/error.h"

namespace og::vector {

namespace {

class VectorFileBackend final : public Backend {
 public:
  explicit VectorFileBackend(VectorFormat format) : format_(format) {}

  void Open(int width, int height) override {
    RequireImageSize("", width, height);
    width_ = width;
    height_ = height;
  }
  void Render(const Frame& frame) override { frame_ = &frame; }
  void Finish(const std::string& path) override {
    if (!frame_) throw Error("cannot write " + path + ": no frame was rendered");
    WriteVector(*frame_, width_, height_, format_, path);
  }
  void Close() override { frame_ = nullptr; }

 private:
  VectorFormat format_;
  int width_ = 0, height_ = 0;
  const Frame* frame_ = nullptr;
};

}  // namespace

std::unique_ptr<Backend> MakeBackend(VectorFormat format) { return std::make_unique<VectorFileBackend>(format); }

}  // namespace og::vector
