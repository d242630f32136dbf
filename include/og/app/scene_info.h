/// SceneInfo: what the gallery knows of one scene — its name, where it comes from, its entry points.
#pragma once
#include <string>

namespace og {

struct SceneInfo {
  std::string name;     // e.g. "circumference"
  std::string module;   // e.g. "handbook"
  std::string section;  // handbook section, e.g. "1.4"
  std::string source;   // path of the scene file
  bool is3d = false;
  int frames = 1;       // frames worth rendering (1 for a still picture)
  void (*init)() = nullptr;
  void (*draw)() = nullptr;
  void (*animate)() = nullptr;
  void (*cleanup)() = nullptr;
  void (*projection)() = nullptr;
  std::string description;  // one line from the registry, e.g. "the angle at the periphery stays constant"
  // A user's scene file compiled into a shared object: it runs in a worker process, which loads
  // it (the functions above stay null in og itself).
  std::string library;
};

}  // namespace og
