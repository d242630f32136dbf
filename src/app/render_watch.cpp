#include "og/app/render_watch.h"

#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include "og/app/scene_compiler.h"
#include "og/app/scene_loader.h"
#include "og/app/scene_reloader.h"
#include "og/core/error.h"

namespace og {

namespace {

using Clock = SceneReloader::Clock;

// SIGINT and SIGTERM as a descriptor to poll: blocked first, so that the reloader's thread,
// which inherits the mask, never takes them.
int SignalFd() {
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  const int fd = signalfd(-1, &signals, SFD_CLOEXEC);
  if (fd < 0) throw Error(std::string("--watch: cannot wait for signals: ") + std::strerror(errno));
  return fd;
}

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// One render: its line, or the error as one line; the files of the last good render stay. After
// a save the line tells where the time went: the compiler, the link, the render (the worker's
// start, loading the scene, the frame, the file); the rest is the reloader's wait for the end of
// the save (SceneReloader::kSettle).
void RenderOnce(const RenderJob& job, Clock::time_point since, const char* from, const SceneReloader::Event* save = nullptr) {
  try {
    const Clock::time_point render = Clock::now();
    const std::vector<std::string> written = job.Run();
    const Clock::time_point done = Clock::now();
    const std::string what = written.size() == 1 ? written.front() : std::to_string(written.size()) + " files from " + written.front();
    std::string phases;
    if (save) {
      char text[128];
      std::snprintf(text, sizeof text, ": compile %.2f s, link %.2f s (%.2f s of CPU), render %.2f s", save->compile_seconds,
                    save->link_seconds, save->cpu_seconds, Seconds(done - std::max(render, save->ready)));
      phases = text;
    }
    std::printf("%s (%.2f s from %s to picture%s)\n", what.c_str(), Seconds(done - since), from, phases.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "og: error: %s\n", e.what());
  }
  std::fflush(stdout);
  std::fflush(stderr);
}

}  // namespace

int RenderOnSave(RenderJob job, const std::string& scene_file) {
  const int signals = SignalFd();
  const Clock::time_point start = Clock::now();
  SceneCompiler compiler;
  std::optional<SceneReloader> reloader;
  try {
    const LoadedSceneFile loaded = LoadSceneFile(scene_file, compiler);
    job.scene = loaded.info;
    reloader.emplace(loaded);
    RenderOnce(job, start, "start");
  } catch (const Error& e) {
    // A file that does not compile yet is watched all the same: the next save may mend it.
    std::fprintf(stderr, "og: error: %s\n", e.what());
    LoadedSceneFile unbuilt;
    unbuilt.info.source = std::filesystem::absolute(scene_file).lexically_normal().string();
    if (!std::filesystem::exists(unbuilt.info.source)) throw;
    reloader.emplace(unbuilt);
  }
  std::fprintf(stderr, "og: watching %s (Ctrl+C ends)\n", scene_file.c_str());
  for (;;) {
    pollfd fds[2] = {{reloader->Fd(), POLLIN, 0}, {signals, POLLIN, 0}};
    if (poll(fds, 2, -1) < 0 && errno != EINTR) throw Error(std::string("--watch: ") + std::strerror(errno));
    if (fds[1].revents) break;
    while (const std::optional<SceneReloader::Event> e = reloader->Take()) {
      using Kind = SceneReloader::Event::Kind;
      if (e->kind == Kind::Missing) std::fprintf(stderr, "og: %s is gone: waiting for it to come back\n", scene_file.c_str());
      if (e->kind == Kind::Failed) std::fprintf(stderr, "og: error: %s\n", e->message.c_str());
      if (e->kind == Kind::Compiled) {
        job.scene = e->scene;
        RenderOnce(job, e->saved, "save", &*e);
      }
      std::fflush(stderr);
    }
  }
  close(signals);
  return 0;
}

}  // namespace og
