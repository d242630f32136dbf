/// RenderJob: renders frames of a scene to files — the work behind `og render` and `og gallery`.
#pragma once
#include <string>
#include <vector>

#include "og/app/output_format.h"
#include "og/app/scene_host.h"
#include "og/app/scene_info.h"

namespace og {
/// The size of a picture in pixels.
struct ImageSize {
  int width = 1280, height = 720;
};

// "1280x720" → {1280, 720}; throws og::Error for anything else or a side outside 1..16384.
ImageSize ParseImageSize(const std::string& text);

struct RenderJob {
  SceneInfo scene;
  int first_frame = 1;
  int frame_count = 1;  // more than one: numbered files in a folder
  ImageSize size;
  OutputFormat format = OutputFormat::Png;
  std::string out;      // a file for one frame, a folder for several; empty: a name from the scene
  bool progress = true; // a progress bar on stderr for more than one frame
  std::vector<int> keys; // scripted keys, one a frame from frame 1 (SceneRunner::SetKeys)
  int fps = 30;          // frames a second of a video
  // What makes the pixels of PNG files; videos use OpenGL unless Cpu is asked for.
  PixelRenderer renderer = PixelRenderer::Auto;
  SceneLimits limits;  // for a scene of a user's file (OpenScene)

  // Writes the files and returns their paths. Mp4 and Gif: all frames into one video file.
  std::vector<std::string> Run() const;

 private:
  std::string VideoPath() const;
  std::vector<std::string> RunVideo(SceneHost& runner) const;
};

}  // namespace og
