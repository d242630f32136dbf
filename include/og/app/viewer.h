/// Viewer: the interactive window of the handbook (1.5) — the scene drawn with OpenGL under a menu
/// bar, a button bar and a status bar; animation, camera, light, export, restart, scene leafing.
#pragma once
#include <memory>

#include "og/app/scene_host.h"
#include "og/app/scene_info.h"
#include "og/app/scene_loader.h"

namespace og {

class Viewer {
 public:
  // Opens the window at `scene` (gallery neighbours for next/previous come from the
  // SceneRegistry). Throws og::Error("cannot open a window: <reason>") without a window. A
  // scene of a user's file runs in a worker process within `limits`: whatever it does, the
  // window stays and shows the last good frame with the error.
  explicit Viewer(const SceneInfo& scene, const SceneLimits& limits = {});
  // The scene of a user's file, reloaded on every save of it or of the files it includes
  // (SceneReloader): the status bar says "compiling…", the new scene comes in with the window's
  // camera and frame; a compile error is shown with its file and line while the old scene runs on.
  explicit Viewer(const LoadedSceneFile& file, const SceneLimits& limits = {});
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  // Runs until the user quits (Program → Quit, Ctrl+Q, Escape, closing the window).
  void Run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Whether a window can be opened at all: DISPLAY or WAYLAND_DISPLAY is set.
bool DisplayAvailable();

}  // namespace og
