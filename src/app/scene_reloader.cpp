#include "og/app/scene_reloader.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include "og/core/error.h"

namespace og {

namespace {

// A watched folder that was deleted is looked for again this often.
constexpr int kRetryMilliseconds = 250;

int EventFd() {
  const int fd = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (fd < 0) throw Error(std::string("cannot watch the scene file: ") + std::strerror(errno));
  return fd;
}

void Signal(int fd) {
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = write(fd, &one, sizeof one);
}

void Drain(int fd) {
  std::uint64_t count = 0;
  [[maybe_unused]] const ssize_t n = read(fd, &count, sizeof count);
}

}  // namespace

SceneReloader::SceneReloader(const LoadedSceneFile& loaded, std::function<void()> wake, const Installation& installation)
    : file_(loaded.info.source), compiler_(installation), includes_(loaded.includes), wake_(std::move(wake)), event_fd_(EventFd()), stop_fd_(EventFd()) {
  if (includes_.empty()) includes_.push_back(file_);
  try {
    watcher_.emplace();
    watcher_->Watch(includes_);
  } catch (const Error& e) {
    const std::string message = std::string("live reload stopped: ") + e.what();
    Post({Event::Kind::Failed, {}, message, message, Clock::now()});
    return;
  }
  const bool changed = SourcesChanged(loaded.manifest);  // saved while it compiled, or since
  thread_ = std::thread([this, changed] { Loop(changed); });
}

SceneReloader::~SceneReloader() {
  Signal(stop_fd_);
  compiler_.Cancel();
  if (thread_.joinable()) thread_.join();
  close(event_fd_);
  close(stop_fd_);
}

std::optional<SceneReloader::Event> SceneReloader::Take() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (events_.empty()) {
    Drain(event_fd_);
    return std::nullopt;
  }
  Event e = std::move(events_.front());
  events_.pop_front();
  if (events_.empty()) Drain(event_fd_);
  return e;
}

void SceneReloader::Post(Event event) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back(std::move(event));
  }
  Signal(event_fd_);
  if (wake_) wake_();
}

// `changed`: a save came before the watch began, compiled without waiting for the next.
void SceneReloader::Loop(bool changed) {
  try {
    for (;; changed = false) {
      if (!changed) {
        pollfd fds[2] = {{watcher_->Fd(), POLLIN, 0}, {stop_fd_, POLLIN, 0}};
        if (poll(fds, 2, kRetryMilliseconds) < 0 && errno != EINTR) return;
        if (fds[1].revents) return;
        if (watcher_->Changes().empty()) continue;
      }
      const Clock::time_point saved = Clock::now();
      // The rest of the save (an editor writes a backup, then renames) comes within moments.
      std::this_thread::sleep_for(kSettle);
      watcher_->Changes();
      if (!std::filesystem::exists(file_)) {
        if (!missing_said_) Post({Event::Kind::Missing, {}, file_, file_, saved});
        missing_said_ = true;
        continue;
      }
      missing_said_ = false;
      OnSave(saved);
      // The includes may have changed; the watches of folders still needed stay, so a save made
      // while the scene compiled is read by the next Changes() and compiled in turn.
      watcher_->Watch(includes_);
    }
  } catch (const std::exception& e) {
    const std::string message = std::string("live reload stopped: ") + e.what();
    Post({Event::Kind::Failed, {}, message, message, Clock::now()});
  }
}

void SceneReloader::OnSave(Clock::time_point saved) {
  Post({Event::Kind::Compiling, {}, file_, file_, saved});
  try {
    const LoadedSceneFile loaded = LoadSceneFile(file_, compiler_);
    includes_ = loaded.includes;
    Post({Event::Kind::Compiled, loaded.info, file_, file_, saved, loaded.compile_seconds, loaded.link_seconds,
          loaded.cpu_seconds, Clock::now()});
  } catch (const CompileFailure& e) {
    Post({Event::Kind::Failed, {}, e.what(), e.First().Brief(), saved});
  } catch (const Error& e) {
    Post({Event::Kind::Failed, {}, e.what(), e.what(), saved});
  }
}

}  // namespace og
