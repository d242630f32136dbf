// FileBackend: the common part of the exporters (glTF, mesh files, POV-Ray): keep the last frame
// and the size, and in Finish refuse a missing or 2D frame before anything is written, then write
// the whole file under a temporary name and rename it, naming the file in every error.
#pragma once
#include <string>
#include <utility>

#include "og/core/atomic_file.h"
#include "og/core/error.h"
#include "og/render/backend.h"

namespace og::frontend {

class FileBackend : public Backend {
 public:
  void Open(int width, int height) override {
    RequireImageSize("", width, height);
    width_ = width;
    height_ = height;
  }
  void Render(const Frame& frame) override { frame_ = &frame; }
  void Finish(const std::string& path) final {
    if (!frame_) throw Error("cannot write " + path + ": no frame was rendered");
    if (frame_->view.Is2d()) throw Error("cannot write " + path + ": " + what_ + " needs a 3D frame, and this one is 2D");
    AtomicFile file(path);
    try {
      Write(*frame_, width_, height_, file.TempPath());
    } catch (const Error& e) {
      throw Error("cannot write " + path + ": " + e.what());
    }
    file.Commit();
  }
  void Close() override { frame_ = nullptr; }

 protected:
  // `what`: the export's name in the 2D error, e.g. "glTF export".
  explicit FileBackend(std::string what) : what_(std::move(what)) {}
  // Writes the whole file to `temp_path`; throws og::Error with the reason (the file is then
  // removed, and the error names `path`).
  virtual void Write(const Frame& frame, int width, int height, const std::string& temp_path) = 0;

 private:
  std::string what_;
  int width_ = 0, height_ = 0;
  const Frame* frame_ = nullptr;
};

}  // namespace og::frontend
