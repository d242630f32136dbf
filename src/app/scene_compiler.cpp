#include "og/app/scene_compiler.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

#include "og/core/atomic_file.h"
#include "og/core/error.h"
#include "og/core/read_file.h"

extern char** environ;

namespace og {

namespace fs = std::filesystem;

namespace {

std::string Hex(std::size_t value) {
  char text[24];
  std::snprintf(text, sizeof text, "%016zx", value);
  return text;
}

std::string HashOf(const std::string& text) { return Hex(std::hash<std::string>{}(text)); }

// The contents of a file for a key: empty when it cannot be read (then the key differs from
// any made while it could).
std::string ContentsOrNothing(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  return text.str();
}

// The files of gcc's -MD output ("target: a b \ c"), spaces in names escaped by a backslash.
std::vector<std::string> DependencyFiles(const std::string& text) {
  std::vector<std::string> files;
  std::string word;
  bool target = true;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\\' && i + 1 < text.size() && (text[i + 1] == ' ' || text[i + 1] == '\n')) {
      if (text[i + 1] == ' ') word += ' ';
      ++i;
      if (text[i] == ' ') continue;
    } else if (!std::isspace(static_cast<unsigned char>(c))) {
      word += c;
      continue;
    }
    if (word.empty()) continue;
    if (target) {
      if (word.back() == ':') target = false;  // the target names the object file
    } else {
      files.push_back(word);
    }
    word.clear();
  }
  if (!word.empty() && !target) files.push_back(word);
  return files;
}

bool Under(const fs::path& file, const fs::path& folder) {
  const std::string f = file.lexically_normal().string(), d = folder.lexically_normal().string();
  return !d.empty() && f.size() > d.size() && f.compare(0, d.size(), d) == 0 && (d.back() == '/' || f[d.size()] == '/');
}

// What a file was compiled from, one "hash path" a line: the scene is cached while every hash
// still matches.
std::string ManifestLine(const std::string& hash, const std::string& file) { return hash + " " + file + "\n"; }

// The hash of a file that changed while it compiled: no contents give it (HashOf gives 16 digits).
const char kChangedHash[] = "changed";

// The files of a manifest whose contents are unchanged; empty when one changed or is gone.
std::vector<std::string> Unchanged(const std::string& manifest) {
  std::istringstream in(manifest);
  std::vector<std::string> files;
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t space = line.find(' ');
    if (space == std::string::npos) return {};
    const std::string file = line.substr(space + 1);
    if (line.substr(0, space) != HashOf(ContentsOrNothing(file))) return {};
    files.push_back(file);
  }
  return files;
}

// Whether `program` is on the PATH (or, with a slash, exists).
bool OnPath(const std::string& program) {
  std::error_code ec;
  if (program.find('/') != std::string::npos) return fs::exists(program, ec);
  const char* path = std::getenv("PATH");
  std::istringstream folders(path ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');)
    if (!folder.empty() && fs::exists(fs::path(folder) / program, ec)) return true;
  return false;
}

// gold links a scene's shared object in about half the time of ld.bfd (bench/README.md); it is
// used when the system has it (binutils ships it beside ld on Debian), else the default.
bool HaveGold() {
  static const bool found = OnPath("ld.gold");
  return found;
}

// clang names itself clang, clang++ or clang++-14 (the Debian links end in llvm-N/bin/clang).
bool NamesClang(const std::string& compiler) {
  std::error_code ec;
  fs::path real = fs::canonical(compiler.find('/') == std::string::npos ? fs::path("/usr/bin") / compiler : fs::path(compiler), ec);
  if (ec) real = compiler;
  return real.filename().string().find("clang") != std::string::npos || fs::path(compiler).filename().string().find("clang") != std::string::npos;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The time the running program was built: a rebuilt og recompiles the scenes, whose code calls
// into it.
std::string ProgramStamp() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const auto time = fs::last_write_time(exe, ec);
  return exe.string() + std::to_string(time.time_since_epoch().count());
}

// A message's file relative to the scene's folder when it lies there (my.cpp:3:5: …).
std::string Shorter(const std::string& file, const fs::path& scene_file) {
  const fs::path folder = scene_file.parent_path();
  if (Under(file, folder)) return fs::path(file).lexically_normal().lexically_relative(folder).string();
  return file;
}

}  // namespace

std::string CompilerError::Message() const {
  if (line == 0) return text;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + text;
}

std::string CompilerError::Brief() const {
  if (line == 0) return text;
  return file + ":" + std::to_string(line) + ": " + text;
}

CompileFailure::CompileFailure(const std::string& scene_file, CompilerError first)
    : Error("cannot compile " + scene_file + ": " + first.Message()), first_(std::move(first)) {}

bool SourcesChanged(const std::string& manifest) { return !manifest.empty() && Unchanged(manifest).empty(); }

CompilerError FirstCompilerError(const std::string& output) {
  static const std::regex error_line(R"(^(.+?):(\d+):(?:(\d+):)? (?:fatal )?error: (.*)$)");
  std::istringstream lines(output);
  std::string line;
  CompilerError first;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_match(line, m, error_line)) {
      first.file = m[1];
      first.line = std::stoi(m[2]);
      first.column = m[3].matched ? std::stoi(m[3]) : 0;
      first.text = m[4];
      return first;
    }
    if (first.text.empty() && line.find("error") != std::string::npos) first.text = line;
  }
  if (first.text.empty()) first.text = output.substr(0, output.find('\n'));
  return first;
}

std::string SceneCompiler::DefaultCacheFolder() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  const fs::path base = xdg && *xdg ? fs::path(xdg) : home && *home ? fs::path(home) / ".cache" : fs::temp_directory_path();
  return (base / "opengeom").string();
}

SceneCompiler::SceneCompiler(const Installation& installation, std::string cache_folder)
    : installation_(installation), clang_(NamesClang(installation.compiler)), cache_folder_(std::move(cache_folder)) {}

// The precompiled header is valid for these flags only: the scenes are compiled with the same.
std::vector<std::string> SceneCompiler::CommonFlags() const { return {"-std=c++20", "-O1", "-fPIC", "-w"}; }

// clang is given its .pch by name; gcc finds PCH/opengeom.h.gch for the wrapper's first
// #include "opengeom.h" when PCH comes first on the include path.
std::vector<std::string> SceneCompiler::PrecompiledHeaderFlags(const std::string& folder) const {
  if (folder.empty()) return {};
  if (clang_) return {"-include-pch", (fs::path(folder) / "opengeom.h.pch").string()};
  return {"-I", folder};
}

// clang's driver loads the LLVM libraries at every start (about 0.15 s of CPU), gcc's does not
// (0.05 s): a clang object is linked by g++ when it is there, which gives the same link (the same
// crt files, libstdc++ and linker).
std::string SceneCompiler::LinkDriver() const {
  static const bool gxx = OnPath("g++");
  return clang_ && gxx ? "g++" : installation_.compiler;
}

std::vector<std::string> SceneCompiler::LinkFlags() const {
  std::vector<std::string> flags{"-shared"};
  if (HaveGold()) flags.push_back("-fuse-ld=gold");
  return flags;
}

// The compiler, the flags and every header of the installation: any change makes a new .gch.
std::string SceneCompiler::HeaderKey() const {
  std::vector<fs::path> headers;
  std::error_code ec;
  for (const auto& entry : fs::recursive_directory_iterator(installation_.include_dir, ec))
    if (entry.is_regular_file(ec)) headers.push_back(entry.path());
  std::sort(headers.begin(), headers.end());
  std::string all = installation_.compiler + std::to_string(fs::last_write_time(installation_.compiler, ec).time_since_epoch().count());
  for (const std::string& flag : CommonFlags()) all += " " + flag;
  for (const fs::path& h : headers) all += h.string() + '\0' + ContentsOrNothing(h) + '\0';
  return HashOf(all);
}

int SceneCompiler::Run(const std::vector<std::string>& argv, const std::string& log, double* cpu_seconds) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // The compiler starts with no signal blocked and SIGINT and SIGTERM at their defaults:
  // `og render --watch` blocks them in every thread (they come through a signalfd), and a
  // compiler that inherited the mask would run on after Cancel()'s SIGTERM to its end.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int failed = posix_spawnp(&pid, args[0], &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (failed) throw Error("cannot start the compiler " + argv[0] + ": " + std::strerror(failed));
  running_ = pid;
  if (cancelled_) kill(pid, SIGTERM);  // Cancel came between the spawn and here
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  running_ = -1;
  if (cpu_seconds) {
    const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6; };
    *cpu_seconds += seconds(usage.ru_utime) + seconds(usage.ru_stime);
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

void SceneCompiler::Cancel() {
  cancelled_ = true;
  const pid_t pid = running_;
  if (pid > 0) kill(pid, SIGTERM);
}

std::string SceneCompiler::PrecompiledHeaderFolder() {
  if (pch_tried_) return pch_folder_;
  pch_tried_ = true;
  const fs::path folder = fs::path(cache_folder_) / "pch" / HeaderKey();
  const fs::path pch = folder / (clang_ ? "opengeom.h.pch" : "opengeom.h.gch");
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return {};
  // One process builds it, the others wait for it.
  const int lock = open((folder / "lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock < 0) return {};
  flock(lock, LOCK_EX);
  if (!fs::exists(pch, ec)) {
    if (isatty(STDERR_FILENO)) std::fprintf(stderr, "og: precompiling opengeom.h for scene files (once) ...\n");
    const fs::path temp = pch.string() + ".tmp" + std::to_string(getpid());
    std::vector<std::string> argv{installation_.compiler};
    for (const std::string& flag : CommonFlags()) argv.push_back(flag);
    // clang: the templates the header uses are instantiated once here, not in every scene; and
    // the headers are checked by size, not time, since the key holds their contents.
    if (clang_) argv.insert(argv.end(), {"-fpch-instantiate-templates", "-Xclang", "-fno-pch-timestamp"});
    for (const std::string& a : {std::string("-I"), installation_.include_dir, std::string("-x"), std::string("c++-header"),
                                 (fs::path(installation_.include_dir) / "opengeom.h").string(), std::string("-o"), temp.string()})
      argv.push_back(a);
    if (Run(argv, (folder / "build.log").string()) == 0) fs::rename(temp, pch, ec);
    fs::remove(temp, ec);
  }
  // gcc takes PCH/opengeom.h.gch for the wrapper's first #include "opengeom.h"; the scene's own
  // #include "opengeom.h" then finds the same file (#pragma once) through the link.
  const fs::path link = folder / "opengeom.h";
  if (!clang_ && !fs::exists(link, ec)) fs::create_symlink(fs::path(installation_.include_dir) / "opengeom.h", link, ec);
  flock(lock, LOCK_UN);
  close(lock);
  if (fs::exists(pch, ec) && (clang_ || fs::exists(link, ec))) pch_folder_ = folder.string();
  return pch_folder_;
}

CompiledScene SceneCompiler::Compile(const std::string& scene_file, const std::string& name, const std::string& wrapper_text) {
  const std::string source = ReadFile(scene_file);
  const fs::path folder = fs::path(cache_folder_) / "scenes" /
                          (name + "-" + HashOf(scene_file + '\0' + source + '\0' + wrapper_text + '\0' + HeaderKey() +
                                               '\0' + installation_.prefix + '\0' + ProgramStamp()));
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw Error("cannot create the scene cache " + folder.string() + ": " + ec.message());
  CompiledScene result;
  result.library = (folder / "scene.so").string();
  const fs::path manifest = folder / "includes.txt";
  if (fs::exists(result.library, ec)) {
    const std::string last = ContentsOrNothing(manifest);
    result.includes = Unchanged(last);
    result.cached = !result.includes.empty();
    if (result.cached) {
      result.manifest = last;
      includes_[scene_file] = result.includes;
      return result;
    }
    result.includes.clear();
  }
  const std::string pch = PrecompiledHeaderFolder();
  // The files this compile will read, as far as known (the scene, the headers of its last
  // compile), hashed before it: the manifest must give what gcc read, not what is there after.
  std::map<std::string, std::string> before{{scene_file, HashOf(source)}};
  for (const std::string& f : includes_[scene_file])
    if (!before.count(f)) before[f] = HashOf(ContentsOrNothing(f));
  const std::string id = std::to_string(getpid());
  const fs::path wrapper = folder / ("scene" + id + ".cpp"), deps = folder / ("scene" + id + ".d");
  const fs::path object = folder / ("scene" + id + ".o"), temp = folder / ("scene.so.tmp" + id);
  const fs::path log = folder / ("scene" + id + ".log");
  AtomicFile::WriteText(wrapper.string(), wrapper_text);
  const auto started = fs::last_write_time(wrapper, ec);  // on the clock the files' times are on
  // Compiled and linked apart (one more start of the driver, a few milliseconds) so that a save's
  // time can be told phase by phase.
  std::vector<std::string> argv{installation_.compiler};
  for (const std::string& flag : CommonFlags()) argv.push_back(flag);
  for (const std::string& flag : PrecompiledHeaderFlags(pch)) argv.push_back(flag);
  argv.insert(argv.end(), {"-I", installation_.include_dir, "-I", fs::path(scene_file).parent_path().string(), "-MD", "-MF",
                           deps.string(), "-c", wrapper.string(), "-o", object.string()});
  auto phase = std::chrono::steady_clock::now();
  int status = Run(argv, log.string(), &result.cpu_seconds);
  result.compile_seconds = SecondsSince(phase);
  if (status == 0 && !cancelled_) {
    argv = {LinkDriver()};
    for (const std::string& flag : LinkFlags()) argv.push_back(flag);
    argv.insert(argv.end(), {object.string(), "-o", temp.string()});
    phase = std::chrono::steady_clock::now();
    status = Run(argv, log.string(), &result.cpu_seconds);
    result.link_seconds = SecondsSince(phase);
  }
  const auto clean = [&] {
    for (const fs::path& f : {wrapper, deps, object, temp, log}) fs::remove(f, ec);
  };
  if (status != 0 || cancelled_) {
    const std::string output = ContentsOrNothing(log);
    clean();
    if (cancelled_) throw Error("compiling " + scene_file + " was cancelled");
    CompilerError first = FirstCompilerError(output);
    if (first.line > 0) first.file = Shorter(first.file, scene_file);
    throw CompileFailure(scene_file, std::move(first));
  }
  for (const std::string& file : DependencyFiles(ContentsOrNothing(deps))) {
    const fs::path f = fs::absolute(file).lexically_normal();
    if (f == wrapper || f.string().rfind("/usr/", 0) == 0 || Under(f, installation_.include_dir) || (!pch.empty() && Under(f, pch)))
      continue;
    if (std::find(result.includes.begin(), result.includes.end(), f.string()) == result.includes.end())
      result.includes.push_back(f.string());
  }
  if (std::find(result.includes.begin(), result.includes.end(), scene_file) == result.includes.end())
    result.includes.insert(result.includes.begin(), scene_file);
  fs::rename(temp, result.library, ec);
  if (ec) {
    clean();
    throw Error("cannot write the compiled scene " + result.library + ": " + ec.message());
  }
  // A file hashed before must hash the same now; one first seen must be older than the compile.
  bool current = true;
  for (const std::string& f : result.includes) {
    std::string hash = HashOf(ContentsOrNothing(f));
    const auto known = before.find(f);
    const auto written = fs::last_write_time(f, ec);
    if (known != before.end() ? known->second != hash : ec || !(written < started)) {
      hash = kChangedHash;
      current = false;
    }
    result.manifest += ManifestLine(hash, f);
  }
  includes_[scene_file] = result.includes;
  if (current)
    AtomicFile::WriteText(manifest.string(), result.manifest);
  else
    fs::remove(manifest, ec);  // not cached: the library may be of the older contents
  clean();
  return result;
}

}  // namespace og
