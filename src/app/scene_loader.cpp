#include "og/app/scene_loader.h"

#include <filesystem>
#include <regex>

#include "og/app/scene_compiler.h"
#include "og/app/scene_registry.h"
#include "og/core/error.h"
#include "og/core/installation.h"
#include "og/core/read_file.h"

namespace og {

namespace fs = std::filesystem;

namespace {

std::string Replace(std::string text, const std::string& key, const std::string& value) {
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
    text.replace(at, key.size(), value);
  return text;
}

// The same wrapper the gallery's scenes get from CMake, from the same template.
std::string Wrapper(const std::string& name, const fs::path& file) {
  std::string id = std::regex_replace(name, std::regex("[^A-Za-z0-9_]"), "_");
  std::string text = ReadFile(Installation::Current().scene_wrapper);
  text = Replace(text, "@SCENE_FILE@", file.string());
  text = Replace(text, "@SCENE_ID@", "user_" + id);
  text = Replace(text, "@SCENE_NAME@", name);
  text = Replace(text, "@SCENE_MODULE@", "user");
  text = Replace(text, "@SCENE_SECTION@", "");
  text = Replace(text, "@SCENE_IS3D@", "false");
  text = Replace(text, "@SCENE_DESCRIPTION@", "");
  return Replace(text, "@SCENE_FRAMES@", "1");
}

}  // namespace

LoadedSceneFile LoadSceneFile(const std::string& path, SceneCompiler& compiler) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw Error("cannot read " + path + ": no such file");
  const fs::path file = fs::absolute(path).lexically_normal();
  const std::string name = file.stem().string();
  const CompiledScene compiled = compiler.Compile(file.string(), name, Wrapper(name, file));
  // The scene is loaded by the worker process that runs it (SceneWorker), not here: its global
  // objects are constructed there, so that not even they can take og down.
  LoadedSceneFile loaded;
  loaded.info.name = name;
  loaded.info.module = "user";
  loaded.info.source = file.string();
  loaded.info.library = compiled.library;
  loaded.includes = compiled.includes;
  loaded.cached = compiled.cached;
  loaded.manifest = compiled.manifest;
  loaded.compile_seconds = compiled.compile_seconds;
  loaded.link_seconds = compiled.link_seconds;
  loaded.cpu_seconds = compiled.cpu_seconds;
  return loaded;
}

SceneInfo LoadScene(const std::string& name_or_path) {
  if (name_or_path.size() > 4 && name_or_path.ends_with(".cpp")) {
    SceneCompiler compiler;
    return LoadSceneFile(name_or_path, compiler).info;
  }
  if (const SceneInfo* info = SceneRegistry::Instance().Find(name_or_path)) return *info;
  throw Error("unknown scene '" + name_or_path + "' (og list shows the scenes; a file must end in .cpp)");
}

}  // namespace og
