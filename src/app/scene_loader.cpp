#include "og/app/scene_loader.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

#include "og/app/scene_registry.h"
#include "og/core/error.h"
#include "og/core/installation.h"

namespace og {

namespace fs = std::filesystem;

namespace {

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path CacheFolder() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  fs::path base = xdg && *xdg ? fs::path(xdg) : home && *home ? fs::path(home) / ".cache" : fs::temp_directory_path();
  return base / "opengeom" / "scenes";
}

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

// The first line of the compiler's output that says "error", for a one-line message.
std::string FirstError(const std::string& log) {
  std::istringstream lines(log);
  std::string line;
  while (std::getline(lines, line))
    if (line.find("error") != std::string::npos) return line;
  return log.substr(0, log.find('\n'));
}

void Compile(const fs::path& wrapper, const fs::path& library, const fs::path& source) {
  const fs::path log = library.string() + ".log" + std::to_string(getpid());
  // Per process, so that two runs compiling the same scene do not write one file.
  const fs::path temp = library.string() + ".tmp" + std::to_string(getpid());
  const Installation& og = Installation::Current();
  const std::string command = "'" + og.compiler + "' -std=c++20 -O1 -fPIC -shared -w -I'" + og.include_dir + "' -I'" +
                              source.parent_path().string() + "' '" +
                              wrapper.string() + "' -o '" + temp.string() + "' > '" + log.string() + "' 2>&1";
  if (std::system(command.c_str()) != 0) {
    std::error_code ec;
    fs::remove(temp, ec);
    throw Error("cannot compile " + source.string() + ": " + FirstError(ReadFile(log)));
  }
  fs::rename(temp, library);
}

SceneInfo LoadFile(const fs::path& given) {
  std::error_code ec;
  if (!fs::is_regular_file(given, ec)) throw Error("cannot read " + given.string() + ": no such file");
  const fs::path file = fs::absolute(given);
  const std::string name = file.stem().string();
  const std::string source = ReadFile(file);
  // The key covers the scene, its path and this build or installation, so a rebuilt library
  // recompiles the scene.
  const std::size_t key =
      std::hash<std::string>{}(source + file.string() + Installation::Current().prefix + __DATE__ __TIME__);
  const fs::path folder = CacheFolder() / (name + "-" + std::to_string(key));
  fs::create_directories(folder, ec);
  if (ec) throw Error("cannot create the scene cache " + folder.string() + ": " + ec.message());
  const fs::path library = folder / "scene.so";
  if (!fs::exists(library)) {
    const fs::path wrapper = folder / ("scene" + std::to_string(getpid()) + ".cpp");
    std::ofstream(wrapper) << Wrapper(name, file);
    Compile(wrapper, library, file);
  }
  if (!dlopen(library.c_str(), RTLD_NOW | RTLD_GLOBAL)) throw Error("cannot load " + file.string() + ": " + dlerror());
  const SceneInfo* info = SceneRegistry::Instance().Find(name);
  if (!info) throw Error("cannot load " + file.string() + ": it registered no scene");
  return *info;
}

}  // namespace

SceneInfo LoadScene(const std::string& name_or_path) {
  if (name_or_path.size() > 4 && name_or_path.ends_with(".cpp")) return LoadFile(name_or_path);
  if (const SceneInfo* info = SceneRegistry::Instance().Find(name_or_path)) return *info;
  throw Error("unknown scene '" + name_or_path + "' (og list shows the scenes; a file must end in .cpp)");
}

}  // namespace og
