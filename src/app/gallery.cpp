#include "og/app/gallery.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "og/app/gallery_page.h"
#include "og/app/scene_loader.h"
#include "og/app/scene_registry.h"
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

GalleryCard RenderCard(const SceneInfo& scene, const fs::path& folder, const GalleryOptions& o) {
  GalleryCard card{scene.name, scene.module, scene.section, scene.description, scene.is3d, {}, {}, {}, {}, ReadSource(scene), {}};
  try {
    card.picture = scene.name + ".png";
    card.vector = scene.name + ".svg";
    Render(scene, OutputFormat::Png, o.size, 1, folder / card.picture);
    Render(scene, OutputFormat::Svg, o.size, 1, folder / card.vector);
    if (scene.frames > 1 && o.loop_frames > 0) {
      card.loop = scene.name + ".mp4";
      Render(scene, OutputFormat::Mp4, o.loop_size, std::min(scene.frames, o.loop_frames), folder / card.loop);
    }
    if (const std::string model = GalleryModelFormat(); scene.is3d && !model.empty()) {
      card.model = scene.name + "." + model;
      Render(scene, OutputFormat{model}, o.size, 1, folder / card.model);
    }
  } catch (const Error& e) {
    card.error = e.what();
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
  GalleryPage page;
  int written = 0, failed = 0;
  for (const SceneInfo& scene : Chosen(options)) {
    GalleryCard card = RenderCard(scene, folder, options);
    if (card.error.empty()) {
      ++written;
      std::printf("%s\n", scene.name.c_str());
    } else {
      ++failed;
      std::fprintf(stderr, "og: error: %s\n", card.error.c_str());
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
