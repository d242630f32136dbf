#include "cpu_backend.h"

#include "og/core/error.h"
#include "og/render/cpu_renderer.h"

namespace og::cpu {

namespace {

// Keeps one renderer (its glyph atlas and image mipmaps) for every frame it is given.
class CpuBackend final : public Backend {
 public:
  void Open(int width, int height) override {
    RequireImageSize("CpuRenderer: ", width, height);
    width_ = width;
    height_ = height;
  }
  void Render(const Frame& frame) override {
    if (width_ == 0) throw Error("CpuRenderer: Render before Open");
    image_ = renderer_.Render(frame, width_, height_);
  }
  Image ReadBack() override { return image_; }
  void Finish(const std::string& path) override { WritePng(image_, path); }
  void Close() override { image_ = Image(); }

 private:
  CpuRenderer renderer_;
  int width_ = 0, height_ = 0;
  Image image_;
};

}  // namespace

std::unique_ptr<Backend> MakeBackend() { return std::make_unique<CpuBackend>(); }

}  // namespace og::cpu
