/// SceneCompiler: compiles a user's scene file (already wrapped for the registry) into a shared
/// object with this installation's compiler and headers, fast enough to redraw on save:
/// opengeom.h is precompiled once per installation into the cache folder (clang's .pch, which
/// clang reads lazily, or gcc's .gch, which gcc maps whole; keyed by compiler, flags and the
/// headers' contents), and compiled scenes are cached, keyed by the
/// source and the contents of the user's files it includes (from the compiler's -MD output), so
/// that an unchanged scene loads without the compiler. The contents are those the compile read:
/// hashed before it for the files known, compared after it, and a file changed in between (a
/// header saved while gcc ran) leaves the scene out of the cache.
#pragma once
#include <sys/types.h>

#include <atomic>
#include <map>
#include <string>
#include <vector>

#include "og/core/error.h"
#include "og/core/installation.h"

namespace og {

/// The first error in a compiler's output, e.g. my.cpp:12:5: 'K' was not declared in this scope.
struct CompilerError {
  std::string file;  // as the compiler names it
  int line = 0, column = 0;
  std::string text;  // after "error: "
  // "file:line:column: text"; the whole first line of the output when no error line was found.
  std::string Message() const;
  // "file:line: text", shorter for a status line; the whole first line when no error was found.
  std::string Brief() const;
};
CompilerError FirstCompilerError(const std::string& output);
/// The og::Error of a scene file that does not compile: "cannot compile FILE: " and the first
/// error, its file relative to the scene's folder when it lies there.
class CompileFailure : public Error {
 public:
  CompileFailure(const std::string& scene_file, CompilerError first);
  const CompilerError& First() const { return first_; }

 private:
  CompilerError first_;
};

/// A scene file compiled: the shared object and the files it was made from.
struct CompiledScene {
  std::string library;                // the shared object
  std::vector<std::string> includes;  // the scene file and the user's files it includes (not
                                      // opengeom's headers or the system's), absolute
  bool cached = false;                // true: found compiled, no compiler was run
  double compile_seconds = 0;         // the compiler's run to an object file (0 when cached)
  double link_seconds = 0;            // the link of the shared object (0 when cached)
  double cpu_seconds = 0;             // the CPU time of both (user and system), which load
                                      // does not stretch as it does the others
  // What the library was made from, one "hash path" a line over `includes`; a file that changed
  // while it compiled has a hash no contents give, so SourcesChanged says so.
  std::string manifest;
};
// Whether a file of `manifest` (CompiledScene::manifest) differs now or is gone.
bool SourcesChanged(const std::string& manifest);

class SceneCompiler {
 public:
  // The cache folder: $XDG_CACHE_HOME/opengeom, else ~/.cache/opengeom.
  static std::string DefaultCacheFolder();
  explicit SceneCompiler(const Installation& installation = Installation::Current(),
                         std::string cache_folder = DefaultCacheFolder());

  // Compiles `wrapper_text` (the filled scene wrapper, which includes the absolute `scene_file`)
  // named `name`; CompileFailure "cannot compile FILE: file:line:column: message" with the first
  // error.
  CompiledScene Compile(const std::string& scene_file, const std::string& name, const std::string& wrapper_text);
  // The folder holding the precompiled opengeom.h (opengeom.h.pch for clang, opengeom.h.gch for
  // gcc), built on the first call (for every process at once under a lock); empty when it cannot
  // be built, and scenes are compiled without it.
  std::string PrecompiledHeaderFolder();
  // Whether the compiler is clang (else gcc, or one that takes gcc's flags).
  bool IsClang() const { return clang_; }
  // Ends a compile running in another thread, and refuses later ones: Compile throws
  // og::Error("… cancelled").
  void Cancel();

 private:
  std::string HeaderKey() const;
  // The compiler's exit status; its CPU time (user and system) is added to *cpu_seconds.
  int Run(const std::vector<std::string>& argv, const std::string& log, double* cpu_seconds = nullptr);
  std::vector<std::string> CommonFlags() const;
  std::vector<std::string> PrecompiledHeaderFlags(const std::string& folder) const;
  std::string LinkDriver() const;
  std::vector<std::string> LinkFlags() const;

  Installation installation_;
  bool clang_ = false;
  std::string cache_folder_;
  std::string pch_folder_;  // once built
  bool pch_tried_ = false;
  std::map<std::string, std::vector<std::string>> includes_;  // scene file → its files, last compile
  std::atomic<pid_t> running_{-1};
  std::atomic<bool> cancelled_{false};
};

}  // namespace og
