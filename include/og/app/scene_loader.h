// SceneLoader: finds a scene by gallery name, or compiles a user's handbook-style .cpp file
// against this build's headers into a shared object (SceneCompiler: cached by content, so the
// second run is instant) for a worker process to load and run (SceneWorker).
#pragma once
#include <string>
#include <vector>

#include "og/app/scene_info.h"

namespace og {

class SceneCompiler;

// A gallery name or the path of a .cpp file (the result's `library` then names the compiled
// scene); throws og::Error naming the problem (unknown scene, unreadable file, the first
// compiler error as file:line:column: message).
SceneInfo LoadScene(const std::string& name_or_path);

/// A user's .cpp file compiled by `compiler`, with the files it was made from: the scene file and
/// the user's headers it includes, which a live reload watches.
struct LoadedSceneFile {
  SceneInfo info;
  std::vector<std::string> includes;
  bool cached = false;  // found compiled: no compiler ran
  std::string manifest;  // what it was compiled from (CompiledScene::manifest)
  double compile_seconds = 0, link_seconds = 0, cpu_seconds = 0;  // CompiledScene's: 0 when cached
};
LoadedSceneFile LoadSceneFile(const std::string& path, SceneCompiler& compiler);

}  // namespace og
