/// SceneReloader: live reload of a user's scene file. A thread watches the file and the user's
/// headers it includes (FileWatcher) and compiles it again on every save (SceneCompiler), while
/// the window or `og render --watch` goes on; what happened comes out as events: compiling, the
/// new scene, the compiler's first error (the old scene stays), the file gone. The files are
/// watched from the constructor on, and a save made before (while the scene first compiled) is
/// compiled at once: no save is missed.
#pragma once
#include <chrono>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "og/app/file_watcher.h"
#include "og/app/scene_compiler.h"
#include "og/app/scene_info.h"
#include "og/app/scene_loader.h"

namespace og {

class SceneReloader {
 public:
  using Clock = std::chrono::steady_clock;
  /// What the reloader saw: compiling, the new scene, an error, the file gone.
  struct Event {
    enum class Kind { Compiling, Compiled, Failed, Missing };
    Kind kind = Kind::Compiling;
    SceneInfo scene;      // Compiled: the new scene (its library)
    std::string message;  // Failed: the error (cannot compile FILE: file:line:column: …);
                          // Missing: the file's name
    std::string brief;    // Failed: a compile error as file:line: message, else the message
    Clock::time_point saved;  // when the save was seen
    // Compiled: the compiler's run and the link, in seconds (0 when cached), the CPU time of
    // both, and when the new library was there.
    double compile_seconds = 0, link_seconds = 0, cpu_seconds = 0;
    Clock::time_point ready{};
  };

  // Watches loaded.includes (the scene file first), and compiles at once when one changed since
  // loaded.manifest; `wake` is called whenever an event waits (the window posts an empty event
  // to its loop). The scenes are compiled with `installation`'s compiler and headers.
  explicit SceneReloader(const LoadedSceneFile& loaded, std::function<void()> wake = {},
                         const Installation& installation = Installation::Current());
  ~SceneReloader();  // ends the thread and a compile that runs
  SceneReloader(const SceneReloader&) = delete;
  SceneReloader& operator=(const SceneReloader&) = delete;

  // Readable (poll) while events wait.
  int Fd() const { return event_fd_; }
  // The next event, without blocking.
  std::optional<Event> Take();

  // How long the reloader waits after a save for the rest of it (an editor's rename, a second
  // file) before it compiles.
  static constexpr std::chrono::milliseconds kSettle{20};

 private:
  void Loop(bool changed);
  void OnSave(Clock::time_point saved);
  void Post(Event event);

  std::string file_;
  SceneCompiler compiler_;
  std::vector<std::string> includes_;
  std::function<void()> wake_;
  std::optional<FileWatcher> watcher_;  // none when inotify is not there
  int event_fd_ = -1, stop_fd_ = -1;
  bool missing_said_ = false;
  std::mutex mutex_;
  std::deque<Event> events_;
  std::thread thread_;  // last: it starts once the rest is there
};

}  // namespace og
