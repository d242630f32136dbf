#include "og/app/gallery.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "og/app/gallery_page.h"
#include "og/app/scene_host.h"
#include "og/app/scene_loader.h"
#include "og/app/scene_registry.h"
#include "og/app/video_writer.h"
#include "og/core/error.h"
#include "og/core/installation.h"
#include "og/render/backend.h"

namespace og {

namespace fs = std::filesystem;

namespace {

std::string ReadSource(const SceneInfo& scene) {
  std::ifstream in(Installation::Current().SceneFile(scene.source));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void Render(const SceneInfo& scene, const OutputFormat& format, ImageSize size, int frames, const fs::path& path) {
  RenderJob job;
  job.scene = scene;
  job.size = size;
  job.format = format;
  job.frame_count = frames;
  job.progress = false;
  job.out = path.string();
  job.Run();
}

// A 3D scene whose first frame draws nothing (the template minimal3d) has no model to show.
bool DrawsSomething(const SceneInfo& scene) {
  const std::unique_ptr<SceneHost> host = OpenScene(scene);
  host->Start();
  return !host->DrawFrame(1).items.empty();
}

// The pictures, then the loop and the model: when only these fail the card keeps its pictures
// and `problems` says what is missing.
GalleryCard RenderCard(const SceneInfo& scene, const fs::path& folder, const GalleryOptions& o, bool loops,
                       std::vector<std::string>& problems) {
  GalleryCard card{scene.name, scene.module, scene.section, scene.description, scene.is3d, {}, {}, {}, {}, ReadSource(scene), {}};
  try {
    Render(scene, OutputFormat::Png, o.size, 1, folder / (scene.name + ".png"));
    Render(scene, OutputFormat::Svg, o.size, 1, folder / (scene.name + ".svg"));
    card.picture = scene.name + ".png";
    card.vector = scene.name + ".svg";
  } catch (const Error& e) {
    card.error = e.what();
    problems.push_back(card.error);
    return card;
  }
  try {
    if (scene.frames > 1 && loops) {
      Render(scene, OutputFormat::Mp4, o.loop_size, std::min(scene.frames, o.loop_frames), folder / (scene.name + ".mp4"));
      card.loop = scene.name + ".mp4";
    }
    if (const std::string model = GalleryModelFormat(); scene.is3d && !model.empty() && DrawsSomething(scene)) {
      Render(scene, OutputFormat{model}, o.size, 1, folder / (scene.name + "." + model));
      card.model = scene.name + "." + model;
    }
  } catch (const Error& e) {
    problems.push_back(e.what());
  }
  return card;
}

std::vector<SceneInfo> Chosen(const GalleryOptions& o) {
  if (o.scenes.empty()) return SceneRegistry::Instance().Sorted();
  std::vector<SceneInfo> chosen;
  for (const std::string& name : o.scenes) chosen.push_back(LoadScene(name));
  return chosen;
}

}  // namespace

std::string GalleryModelFormat() {
  for (const char* format : {"glb", "gltf"})
    if (FindBackendForFormat(format)) return format;
  return "";
}

int WriteGallery(const std::string& folder_name, const GalleryOptions& options, int* failures) {
  const fs::path folder(folder_name);
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (!fs::is_directory(folder, ec)) throw Error("cannot create folder " + folder.string());
  // Without ffmpeg the animated scenes are shown by their first frame.
  const bool loops = options.loop_frames > 0 && !FindFfmpeg().empty();
  if (options.loop_frames > 0 && !loops)
    std::fprintf(stderr, "og gallery: no ffmpeg on the PATH: no video loops (apt-get install ffmpeg)\n");
  GalleryPage page;
  int written = 0, failed = 0;
  for (const SceneInfo& scene : Chosen(options)) {
    std::vector<std::string> problems;
    GalleryCard card = RenderCard(scene, folder, options, loops, problems);
    if (problems.empty()) {
      ++written;
      std::printf("%s\n", scene.name.c_str());
    } else {
      ++failed;
      for (const std::string& problem : problems) std::fprintf(stderr, "og: error: %s\n", problem.c_str());
    }
    page.Add(std::move(card));
  }
  page.Write(folder.string());
  if (failures) *failures = failed;
  return written;
}

int WriteGallery(const std::string& folder, ImageSize size, int* failures) {
  GalleryOptions options;
  options.size = size;
  return WriteGallery(folder, options, failures);
}

}  // namespace og
