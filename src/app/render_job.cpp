#include "og/app/render_job.h"

#include <cstdio>
#include <filesystem>
#include <regex>

#include "og/app/video_writer.h"
#include "og/core/error.h"
#include "og/render/image.h"

namespace og {

namespace fs = std::filesystem;

ImageSize ParseImageSize(const std::string& text) {
  std::smatch m;
  if (!std::regex_match(text, m, std::regex(R"((\d{1,6})x(\d{1,6}))")))
    throw Error("invalid size '" + text + "': write it as WIDTHxHEIGHT, e.g. 1280x720");
  const int w = std::stoi(m[1]), h = std::stoi(m[2]);
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    throw Error("invalid size '" + text + "': width and height must be between 1 and " + std::to_string(kMaxImageSide));
  return {w, h};
}

namespace {

void ShowProgress(int done, int total) {
  const int width = 30, filled = done * width / total;
  std::fprintf(stderr, "\r[%s%s] %d/%d", std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), done, total);
  if (done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

std::string NumberedName(const std::string& scene, int frame, OutputFormat format) {
  char name[32];
  std::snprintf(name, sizeof name, "_%04d.", frame);
  return scene + name + Extension(format);
}

}  // namespace

std::vector<std::string> RenderJob::Run() const {
  if (frame_count < 1) throw Error("the number of frames must be at least 1");
  if (first_frame < 1) throw Error("frames count from 1");
  if (!keys.empty() && static_cast<int>(keys.size()) > first_frame + frame_count - 1)
    throw Error("--keys gives " + std::to_string(keys.size()) + " keys but only " +
                std::to_string(first_frame + frame_count - 1) + " frames are shown (one key a frame)");
  std::vector<std::string> written;
  const std::unique_ptr<SceneHost> host = OpenScene(scene, limits);
  SceneHost& runner = *host;
  runner.SetKeys(keys);
  runner.SetImageSize(size.width, size.height);
  runner.Start();
  if (IsVideo(format)) return RunVideo(runner);
  std::error_code ec;
  if (frame_count == 1) {
    std::string path = out.empty() ? scene.name + "." + Extension(format) : out;
    if (fs::is_directory(path, ec)) path = (fs::path(path) / (scene.name + "." + Extension(format))).string();
    WriteFrame(runner.DrawFrame(first_frame), format, size.width, size.height, path, renderer);
    written.push_back(path);
    return written;
  }
  const fs::path folder = out.empty() ? fs::path(scene.name + "_frames") : fs::path(out);
  fs::create_directories(folder, ec);
  if (!fs::is_directory(folder, ec)) throw Error("cannot create folder " + folder.string());
  for (int i = 0; i < frame_count; ++i) {
    const int k = first_frame + i;
    const std::string path = (folder / NumberedName(scene.name, k, format)).string();
    WriteFrame(runner.DrawFrame(k), format, size.width, size.height, path, renderer);
    written.push_back(path);
    if (progress) ShowProgress(i + 1, frame_count);
  }
  return written;
}

std::string RenderJob::VideoPath() const {
  std::string path = out.empty() ? scene.name + "." + Extension(format) : out;
  std::error_code ec;
  if (fs::is_directory(path, ec)) path = (fs::path(path) / (scene.name + "." + Extension(format))).string();
  return path;
}

// All frames into one file: rendered one by one and piped to ffmpeg, so no frame files are made.
std::vector<std::string> RenderJob::RunVideo(SceneHost& runner) const {
  const std::string path = VideoPath();
  VideoWriter video(path, format == OutputFormat::Mp4 ? VideoFormat::Mp4 : VideoFormat::Gif, size.width, size.height,
                    fps);
  for (int i = 0; i < frame_count; ++i) {
    const PixelRenderer pixels = renderer == PixelRenderer::Cpu ? PixelRenderer::Cpu : PixelRenderer::Gl;
    video.Add(RenderImage(runner.DrawFrame(first_frame + i), size.width, size.height, pixels));
    if (progress && frame_count > 1) ShowProgress(i + 1, frame_count);
  }
  video.Finish();
  return {path};
}

}  // namespace og
