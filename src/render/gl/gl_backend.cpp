#include "gl_backend.h"

#include "og/core/error.h"
#include "og/render/headless_gl.h"

namespace og::gl {

namespace {

// The context is made by the first Open and resized by later ones: making it costs far more
// than a frame.
class GlBackend final : public Backend {
 public:
  void Open(int width, int height) override {
    if (!gl_) {
      gl_ = std::make_unique<HeadlessGl>(width, height);
    } else if (gl_->Width() != width || gl_->Height() != height) {
      gl_->Resize(width, height);
    }
  }
  void Render(const Frame& frame) override {
    if (!gl_) throw Error("HeadlessGl: Render before Open");
    gl_->Draw(frame);
  }
  Image ReadBack() override {
    if (!gl_) throw Error("HeadlessGl: ReadBack before Open");
    return gl_->ReadBack();
  }
  void Finish(const std::string& path) override { WritePng(ReadBack(), path); }
  void Close() override { gl_.reset(); }

 private:
  std::unique_ptr<HeadlessGl> gl_;
};

}  // namespace

std::unique_ptr<Backend> MakeBackend() { return std::make_unique<GlBackend>(); }

}  // namespace og::gl
