#include "povray_backend.h"

#include <filesystem>
#include <fstream>

#include "og/core/atomic_file.h"
#include "og/core/error.h"
#include "pov_scene.h"
#include "povray_program.h"

namespace og::povray {

namespace {

namespace fs = std::filesystem;

void WriteScene(const Frame& frame, int width, int height, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error("cannot open the file");
  WritePovScene(frame, width, height, out);
  out.close();
  if (!out) throw Error("the disk refused the file");
}

class PovBackend final : public Backend {
 public:
  explicit PovBackend(bool picture) : picture_(picture) {}

  void Open(int width, int height) override {
    RequireImageSize("", width, height);
    width_ = width;
    height_ = height;
  }
  void Render(const Frame& frame) override { frame_ = &frame; }
  void Finish(const std::string& path) override {
    if (!frame_) throw Error("cannot write " + path + ": no frame was rendered");
    // Checked before anything is written, so a 2D frame leaves no file at all.
    if (frame_->view.Is2d()) throw Error("cannot write " + path + ": POV-Ray export needs a 3D frame, and this one is 2D");
    AtomicFile file(path);
    try {
      if (!picture_) {
        WriteScene(*frame_, width_, height_, file.TempPath());
      } else {
        // povray writes next to the final file, under names that are removed whatever happens.
        const std::string scene = file.TempPath() + ".pov", png = file.TempPath() + ".png";
        struct Remove {
          std::string a, b;
          ~Remove() {
            std::error_code ignored;
            fs::remove(a, ignored);
            fs::remove(b, ignored);
          }
        } remove{scene, png};
        WriteScene(*frame_, width_, height_, scene);
        RunPovray(scene, png, width_, height_);
        fs::rename(png, file.TempPath());
      }
    } catch (const Error& e) {
      throw Error("cannot write " + path + ": " + e.what());
    } catch (const fs::filesystem_error& e) {
      throw Error("cannot write " + path + ": " + e.code().message());
    }
    file.Commit();
  }
  void Close() override { frame_ = nullptr; }

 private:
  bool picture_;
  int width_ = 0, height_ = 0;
  const Frame* frame_ = nullptr;
};

}  // namespace

std::unique_ptr<Backend> MakeSceneBackend() { return std::make_unique<PovBackend>(false); }
std::unique_ptr<Backend> MakePictureBackend() { return std::make_unique<PovBackend>(true); }

}  // namespace og::povray
