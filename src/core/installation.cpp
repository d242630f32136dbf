#include "og/core/installation.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <system_error>

// The build tree's paths come from src/CMakeLists.txt, for this file only.
#ifndef OG_SOURCE_DIR
#define OG_SOURCE_DIR ""
#endif
#ifndef OG_BINARY_DIR
#define OG_BINARY_DIR ""
#endif
#ifndef OG_CXX_COMPILER
#define OG_CXX_COMPILER "c++"
#endif

namespace og {

namespace fs = std::filesystem;

namespace {

std::string& GivenPrefix() {
  static std::string prefix;
  return prefix;
}

// The prefix of the running program: the folder above the one holding it (PREFIX/bin/og).
std::string ProgramPrefix() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return exe.parent_path().parent_path().string();
}

// A program on the PATH, by its full name; empty when there is none.
std::string OnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream folders(path ? path : "");
  std::error_code ec;
  for (std::string folder; std::getline(folders, folder, ':');)
    if (!folder.empty() && fs::exists(fs::path(folder) / program, ec)) return (fs::path(folder) / program).string();
  return {};
}

// The compiler user scenes are compiled with: $OG_SCENE_CXX when set; else clang++, which reads
// the precompiled opengeom.h lazily and so compiles a scene several times faster than gcc
// (bench/README.md; it uses the same libstdc++, so scenes and library share one ABI); else the
// compiler the library was built with when it is there, else the one on the PATH.
std::string Compiler() {
  if (const char* chosen = std::getenv("OG_SCENE_CXX"); chosen && *chosen) {
    const std::string found = std::string(chosen).find('/') == std::string::npos ? OnPath(chosen) : chosen;
    return found.empty() ? chosen : found;
  }
  if (std::string clang = OnPath("clang++"); !clang.empty()) return clang;
  std::error_code ec;
  return fs::exists(OG_CXX_COMPILER, ec) ? OG_CXX_COMPILER : "c++";
}

}  // namespace

Installation Installation::Find(const std::string& prefix) {
  Installation at;
  at.compiler = Compiler();
  const fs::path share = fs::path(prefix) / "share" / "opengeom";
  std::error_code ec;
  if (!prefix.empty() && fs::is_regular_file(share / "scene_wrapper.cpp.in", ec)) {
    at.installed = true;
    at.prefix = prefix;
    at.include_dir = (fs::path(prefix) / "include" / "opengeom").string();
    at.scene_wrapper = (share / "scene_wrapper.cpp.in").string();
    at.examples_dir = (share / "examples").string();
    at.data_dir = (share / "examples" / "data").string();
    return at;
  }
  const fs::path source = OG_SOURCE_DIR;
  at.prefix = OG_BINARY_DIR;
  at.include_dir = (source / "include").string();
  at.scene_wrapper = (source / "cmake" / "scene_wrapper.cpp.in").string();
  at.examples_dir = (source / "examples").string();
  at.data_dir = (source / "examples" / "data").string();
  return at;
}

std::string Installation::SceneFile(const std::string& registered) const {
  if (!registered.empty() && fs::path(registered).is_relative()) return (fs::path(examples_dir) / registered).string();
  const std::size_t at = registered.rfind("/examples/");
  if (!installed || at == std::string::npos) return registered;
  const fs::path here = fs::path(examples_dir) / registered.substr(at + 10);
  std::error_code ec;
  return fs::exists(here, ec) ? here.string() : registered;
}

const Installation& Installation::Current() {
  static const Installation current = Find(GivenPrefix().empty() ? ProgramPrefix() : GivenPrefix());
  return current;
}

void Installation::UsePrefix(const std::string& prefix) { GivenPrefix() = prefix; }

}  // namespace og
