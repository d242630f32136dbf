// SceneLoader: finds a scene by gallery name, or compiles a user's handbook-style .cpp file
// against this build's headers into a shared object (cached by content, so the second run is
// instant) for a worker process to load and run (SceneWorker).
#pragma once
#include <string>

#include "og/app/scene_info.h"

namespace og {

// A gallery name or the path of a .cpp file (the result's `library` then names the compiled
// scene); throws og::Error naming the problem (unknown scene, unreadable file, the first
// compiler error).
SceneInfo LoadScene(const std::string& name_or_path);

}  // namespace og
