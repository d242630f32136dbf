#include "og/app/scene_worker.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <thread>

#include "og/core/error.h"
#include "og/core/installation.h"
#include "og/core/rand_num.h"
#include "og/draw/frame_codec.h"
#include "og/render/image.h"
#include "worker_protocol.h"

extern char** environ;

namespace og {

namespace {

using Clock = std::chrono::steady_clock;

// The og program that runs workers: og itself names /proc/self/exe; tests and other programs
// of the build tree get the og built beside them, an installation's programs PREFIX/bin/og.
std::string& Program() {
  static std::string program = [] {
    const Installation& at = Installation::Current();
    return at.prefix + (at.installed ? "/bin/og" : "/og");
  }();
  return program;
}

std::string SignalWords(int signal_number) {
  const char* abbreviation = sigabbrev_np(signal_number);
  const std::string name = abbreviation ? std::string("SIG") + abbreviation : "signal " + std::to_string(signal_number);
  switch (signal_number) {
    case SIGSEGV: return "crashed (segmentation fault, " + name + ")";
    case SIGBUS: return "crashed (bus error, " + name + ")";
    case SIGFPE: return "crashed (arithmetic error, " + name + ")";
    case SIGILL: return "crashed (illegal instruction, " + name + ")";
    case SIGABRT: return "aborted (" + name + ")";
    case SIGKILL: return "was killed (" + name + ", perhaps for want of memory)";
    default: return "was ended by " + name;
  }
}

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", s);
  return text;
}

// The environment of the worker: og's own. Built with AddressSanitizer, the worker leaves the
// crash signals to their default action, so that og reports them in one line as in a release.
std::vector<char*> WorkerEnvironment(std::vector<std::string>& storage) {
  std::vector<char*> env;
  for (char** e = environ; *e; ++e) {
    if (SceneLimits::MemoryLimitEnforced() || std::strncmp(*e, "ASAN_OPTIONS=", 13) != 0) env.push_back(*e);
  }
  if (!SceneLimits::MemoryLimitEnforced()) {
    const char* given = std::getenv("ASAN_OPTIONS");
    storage.push_back(std::string("ASAN_OPTIONS=") + (given ? std::string(given) + ":" : "") +
                      "handle_segv=0:handle_sigbus=0:handle_sigfpe=0:handle_abort=0:handle_sigill=0:detect_leaks=0");
    env.push_back(storage.back().data());
  }
  env.push_back(nullptr);
  return env;
}

}  // namespace

void SetSceneWorkerProgram(const std::string& path) { Program() = path; }

struct SceneWorker::Process {
  pid_t pid = -1;
  int channel = -1;
  worker::SharedMemory shared;

  ~Process() { Kill(); }
  void Kill() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
      pid = -1;
    }
    if (channel >= 0) close(channel);
    channel = -1;
  }
  // The wait status once the process has ended, within `seconds`; -1 while it runs.
  int Reap(double seconds) {
    const auto until = Clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
      int status = 0;
      const pid_t done = waitpid(pid, &status, WNOHANG);
      if (done == pid) {
        pid = -1;
        return status;
      }
      if (done < 0 || Clock::now() > until) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }
};

SceneWorker::SceneWorker(const SceneInfo& info, const SceneLimits& limits) : info_(info), limits_(limits) {}

SceneWorker::~SceneWorker() {
  if (!process_ || process_->pid < 0) return;
  try {
    // Quit lets the worker call CleanUp; it gets the timeout for it, then it is ended.
    if (worker::SendMessage(process_->channel, Request(static_cast<int>(worker::Request::Quit)))) {
      pollfd p{process_->channel, POLLIN, 0};
      const double wait = limits_.timeout_seconds > 0 ? limits_.timeout_seconds : 60;
      if (poll(&p, 1, static_cast<int>(wait * 1000)) > 0) process_->Reap(1);
    }
  } catch (...) {
  }
  process_.reset();
}

int SceneWorker::Pid() const { return process_ ? process_->pid : -1; }

std::string SceneWorker::Where(int call, int frame) const {
  const std::string file = info_.source.empty() ? info_.name : std::filesystem::path(info_.source).filename().string();
  const auto c = static_cast<worker::Call>(call);
  if (c == worker::Call::Globals) return file + ": " + worker::CallName(c) + ": ";
  if (c == worker::Call::None) return frame > 0 ? file + ": frame " + std::to_string(frame) + ": " : file + ": ";
  return file + ": " + worker::CallName(c) + " in frame " + std::to_string(frame) + ": ";
}

// Ends the worker (its CleanUp is not run: it failed) and throws the error; Start begins anew.
void SceneWorker::Fail(const std::string& what, int call, int frame) {
  error_ = Where(call, frame) + what;
  process_.reset();
  throw Error(error_);
}

std::vector<std::uint8_t> SceneWorker::Request(int kind) const {
  std::vector<std::uint8_t> message;
  ByteWriter out(message);
  out.Put(static_cast<worker::Request>(kind));
  const auto k = static_cast<worker::Request>(kind);
  if (k != worker::Request::Load && k != worker::Request::Quit && k != worker::Request::SetKeys &&
      k != worker::Request::SetImageSize)
    out.Put<std::int32_t>(key_);
  return message;
}

void SceneWorker::Spawn() {
  auto p = std::make_unique<Process>();
  p->shared = worker::SharedMemory::Create();
  int ends[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
    throw Error(std::string("cannot start the scene worker: ") + std::strerror(errno));
  p->channel = ends[0];
  // Copies above the descriptors the worker gets, so that moving them there clears close-on-exec.
  const int channel = fcntl(ends[1], F_DUPFD_CLOEXEC, 10);
  const int shared = fcntl(p->shared.Fd(), F_DUPFD_CLOEXEC, 10);
  close(ends[1]);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, channel, worker::kChannelFd);
  posix_spawn_file_actions_adddup2(&actions, shared, worker::kSharedFd);
  posix_spawn_file_actions_addclosefrom_np(&actions, worker::kSharedFd + 1);
  std::string program = Program(), command = worker::kCommand;
  char* argv[] = {program.data(), command.data(), nullptr};
  std::vector<std::string> storage;
  std::vector<char*> env = WorkerEnvironment(storage);
  const int failed = posix_spawn(&p->pid, program.c_str(), &actions, nullptr, argv, env.data());
  posix_spawn_file_actions_destroy(&actions);
  close(channel);
  close(shared);
  if (failed) {
    p->pid = -1;
    throw Error("cannot start the scene worker " + program + ": " + std::strerror(failed));
  }
  process_ = std::move(p);
  std::vector<std::uint8_t> load;
  ByteWriter out(load);
  out.Put(worker::Request::Load);
  out.PutString(info_.library);
  out.PutString(info_.name);
  out.Put<std::uint64_t>(RandomSeed());
  out.Put<std::uint64_t>(limits_.memory_bytes);
  Call(load);
  if (!keys_.empty()) SetKeys(keys_);
  if (width_ > 0) SetImageSize(width_, height_);
}

void SceneWorker::Call(const std::vector<std::uint8_t>& request) {
  if (!process_) throw Error(error_.empty() ? Where(0, 0) + "the scene has not been started" : error_);
  Process& p = *process_;
  worker::Status& status = p.shared.GetStatus();
  std::vector<std::uint8_t> reply;
  bool replied = worker::SendMessage(p.channel, request);
  // The timeout counts from the last start or end of a scene function, so that a DrawFrame( 500 )
  // of quick frames does not run out of it, while one call that hangs does.
  std::uint64_t seen = status.progress;
  auto last = Clock::now();
  while (replied) {
    pollfd ready{p.channel, POLLIN, 0};
    const int n = poll(&ready, 1, 100);
    if (n > 0) {
      replied = worker::ReceiveMessage(p.channel, reply);
      break;
    }
    if (n < 0 && errno != EINTR) break;
    if (status.progress != seen) {
      seen = status.progress;
      last = Clock::now();
    } else if (limits_.timeout_seconds > 0 &&
               std::chrono::duration<double>(Clock::now() - last).count() > limits_.timeout_seconds) {
      const int call = static_cast<int>(status.call.load()), frame = status.frame;
      Fail("did not return within " + Seconds(limits_.timeout_seconds) + " (--timeout)", call, frame);
    }
  }
  if (!replied) {
    // The worker is gone: its status block still says where it was.
    const int call = static_cast<int>(status.call.load()), frame = status.frame;
    const int wait = p.Reap(2);
    std::string what = "the scene worker stopped answering";
    if (status.last_words[0]) {
      status.last_words[sizeof status.last_words - 1] = 0;
      what = status.last_words;
    } else if (wait >= 0 && WIFSIGNALED(wait)) {
      what = SignalWords(WTERMSIG(wait));
    } else if (wait >= 0 && WIFEXITED(wait)) {
      what = "ended the program (exit status " + std::to_string(WEXITSTATUS(wait)) + ")";
    }
    Fail(what, call, frame);
  }
  try {
    ByteReader in(reply.data(), reply.size());
    const auto kind = in.Get<worker::Reply>();
    if (kind == worker::Reply::Failed) {
      const auto call = in.Get<std::uint32_t>();
      const int frame = in.Get<std::int32_t>();
      const std::string message = in.GetString(in.Left());
      // The worker is sound: let it end in order (CleanUp) before the error is reported.
      if (worker::SendMessage(process_->channel, Request(static_cast<int>(worker::Request::Quit))))
        process_->Reap(limits_.timeout_seconds > 0 ? limits_.timeout_seconds : 60);
      Fail(message, static_cast<int>(call), frame);
    }
    if (kind != worker::Reply::Done) throw Error("malformed reply");
    frame_num_ = in.Get<std::int32_t>();
    allow_restart_ = in.GetBool();
    view_ = ReadView(in);
    const auto frame_bytes = in.Get<std::uint64_t>();
    if (frame_bytes > 0) {
      if (frame_bytes > SIZE_MAX - worker::kFrameOffset) throw Error("malformed reply");
      p.shared.Follow(worker::kFrameOffset + static_cast<std::size_t>(frame_bytes));
      ByteReader frame(p.shared.Data() + worker::kFrameOffset, static_cast<std::size_t>(frame_bytes));
      DecodeFrame(frame, frame_);
    }
  } catch (const Error& e) {
    if (!process_) throw;  // Fail has spoken
    Fail(std::string("the scene worker's reply: ") + e.what(), 0, frame_num_);
  }
}

void SceneWorker::Start() {
  if (!process_) {
    error_.clear();
    Spawn();
  }
  Call(Request(static_cast<int>(worker::Request::Start)));
}

const Frame& SceneWorker::Draw() {
  std::vector<std::uint8_t> request = Request(static_cast<int>(worker::Request::Draw));
  ByteWriter out(request);
  out.Put<std::uint8_t>(use_view_);
  if (use_view_) WriteView(out, next_view_);
  use_view_ = false;
  Call(request);
  return frame_;
}

void SceneWorker::Advance() { Call(Request(static_cast<int>(worker::Request::Advance))); }

const Frame& SceneWorker::DrawFrame(int k) {
  if (!process_ && error_.empty()) Spawn();  // the worker's runner starts the scene itself
  std::vector<std::uint8_t> request = Request(static_cast<int>(worker::Request::DrawFrame));
  ByteWriter out(request);
  out.Put<std::int32_t>(k);
  Call(request);
  return frame_;
}

void SceneWorker::SetKeys(std::vector<int> keys) {
  keys_ = std::move(keys);
  if (!process_) return;
  std::vector<std::uint8_t> request = Request(static_cast<int>(worker::Request::SetKeys));
  ByteWriter out(request);
  out.Put<std::uint64_t>(keys_.size());
  for (const int key : keys_) out.Put<std::int32_t>(key);
  Call(request);
}

void SceneWorker::SetImageSize(int width, int height) {
  RequireImageSize(Where(0, 0), width, height);
  if (width == width_ && height == height_) return;  // the window asks every loop
  width_ = width;
  height_ = height;
  if (!process_) return;
  std::vector<std::uint8_t> request = Request(static_cast<int>(worker::Request::SetImageSize));
  ByteWriter out(request);
  out.Put<std::int32_t>(width);
  out.Put<std::int32_t>(height);
  Call(request);
}

void SceneWorker::UseView(const View& view) {
  next_view_ = view;
  use_view_ = true;
}

}  // namespace og
