#include "povray_backend.h"

#include <filesystem>
#include <fstream>

#include "../frontend/file_backend.h"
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

class PovBackend final : public frontend::FileBackend {
 public:
  explicit PovBackend(bool picture) : FileBackend("POV-Ray export"), picture_(picture) {}

 private:
  void Write(const Frame& frame, int width, int height, const std::string& temp_path) override {
    if (!picture_) return WriteScene(frame, width, height, temp_path);
    // povray writes next to the final file, under names that are removed whatever happens.
    const std::string scene = temp_path + ".pov", png = temp_path + ".png";
    struct Remove {
      std::string a, b;
      ~Remove() {
        std::error_code ignored;
        fs::remove(a, ignored);
        fs::remove(b, ignored);
      }
    } remove{scene, png};
    WriteScene(frame, width, height, scene);
    RunPovray(scene, png, width, height);
    try {
      fs::rename(png, temp_path);
    } catch (const fs::filesystem_error& e) {
      throw Error(e.code().message());
    }
  }

  bool picture_;
};

}  // namespace

std::unique_ptr<Backend> MakeSceneBackend() { return std::make_unique<PovBackend>(false); }
std::unique_ptr<Backend> MakePictureBackend() { return std::make_unique<PovBackend>(true); }

}  // namespace og::povray
