/// Installation: where opengeom's own files are — the headers and the scene wrapper that user
/// scenes are compiled with, the gallery's scene files, and the data (models, pictures) scenes
/// read. An installed program finds them relative to its own prefix (PREFIX/bin/og →
/// PREFIX/share/opengeom), so a copied or moved prefix keeps working; a program of the build tree
/// finds them in the source tree it was built from.
#pragma once
#include <string>

namespace og {

struct Installation {
  bool installed = false;     // false: the build tree
  std::string prefix;         // installed: the prefix; else the build folder
  std::string include_dir;    // opengeom.h and og/…
  std::string scene_wrapper;  // scene_wrapper.cpp.in, which wraps a scene file for the registry
  std::string examples_dir;   // the gallery's scene files (handbook/, lecture/)
  std::string data_dir;       // the scenes' models and pictures
  std::string compiler;       // the C++ compiler user scenes are compiled with

  // A gallery scene's file, registered by its path under examples/: that path under examples_dir.
  // An absolute path (opengeom_add_scene's) in a tree's examples/ is the same file under
  // examples_dir for an installation (an installed og never reads its build tree), else itself.
  std::string SceneFile(const std::string& registered) const;

  // The installation of the running program, found once.
  static const Installation& Current();
  // A program that is not PREFIX/bin/… (a scene program built against an installed opengeom)
  // names its prefix; call it before the first Current().
  static void UsePrefix(const std::string& prefix);
  // The installation under `prefix` (its share/opengeom/scene_wrapper.cpp.in must exist), or the
  // build tree's when there is none.
  static Installation Find(const std::string& prefix);
};

}  // namespace og
