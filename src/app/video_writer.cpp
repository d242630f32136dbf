#include "og/app/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "og/core/atomic_file.h"
#include "og/core/error.h"

namespace og {

namespace fs = std::filesystem;

std::string FindFfmpeg() {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "");
  std::string folder;
  while (std::getline(folders, folder, ':')) {
    if (folder.empty()) continue;
    const fs::path exe = fs::path(folder) / "ffmpeg";
    if (access(exe.c_str(), X_OK) == 0) return exe.string();
  }
  return "";
}

struct VideoWriter::Impl {
  AtomicFile file;
  std::string log;  // ffmpeg's messages
  int width, height, frames = 0;
  pid_t pid = -1;
  int pipe_fd = -1;
  explicit Impl(const std::string& path) : file(path) {}

  // Waits for ffmpeg; true when it exited with status 0.
  bool Wait() {
    if (pipe_fd >= 0) close(pipe_fd);
    pipe_fd = -1;
    if (pid < 0) return false;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    pid = -1;
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
  std::string LastLogLine() const {
    std::ifstream in(log);
    std::string line, last;
    while (std::getline(in, line))
      if (!line.empty()) last = line;
    return last.empty() ? "no message" : last;
  }
};

namespace {
std::vector<std::string> FfmpegArguments(const std::string& exe, VideoFormat format, int w, int h, int fps,
                                         const std::string& out) {
  // -xerror: a write that fails (a full disk) ends ffmpeg with an error status, where it would
  // report it and still exit with 0, leaving a cut file to be renamed into place.
  std::vector<std::string> a = {exe, "-nostdin", "-xerror", "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgba",
                                "-s", std::to_string(w) + "x" + std::to_string(h), "-r", std::to_string(fps),
                                "-i", "pipe:0"};
  if (format == VideoFormat::Mp4) {
    // H.264 in 4:2:0 needs even sides: an odd side gets one more row or column of white
    for (const char* s : {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2:color=white", "-c:v", "libx264", "-preset", "veryfast",
                          "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4"})
      a.emplace_back(s);
  } else {
    // one palette made from all frames, so the colours stay steady from frame to frame
    for (const char* s : {"-vf", "split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=none",
                          "-loop", "0", "-f", "gif"})
      a.emplace_back(s);
  }
  a.push_back(out);
  return a;
}
}  // namespace

VideoWriter::VideoWriter(const std::string& path, VideoFormat format, int width, int height, int fps)
    : impl_(std::make_unique<Impl>(path)) {
  if (width < 1 || height < 1) throw Error("video " + path + ": invalid size");
  if (fps < 1 || fps > 240) throw Error("video " + path + ": the frame rate must be between 1 and 240");
  const std::string exe = FindFfmpeg();
  if (exe.empty())
    throw Error("cannot write " + path + ": the ffmpeg program is not installed (Debian package ffmpeg; "
                "scripts/install-deps installs it)");
  impl_->width = width;
  impl_->height = height;
  impl_->log = impl_->file.TempPath() + ".log";
  const std::vector<std::string> args = FfmpegArguments(exe, format, width, height, fps, impl_->file.TempPath());
  std::vector<char*> argv;
  for (const auto& s : args) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  int fds[2];
  if (pipe(fds) != 0) throw Error("cannot write " + path + ": no pipe to ffmpeg: " + std::strerror(errno));
  const int log_fd = open(impl_->log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[0], 0);
    if (log_fd >= 0) {
      dup2(log_fd, 1);
      dup2(log_fd, 2);
    }
    close(fds[0]);
    close(fds[1]);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(fds[0]);
  if (log_fd >= 0) close(log_fd);
  if (pid < 0) {
    close(fds[1]);
    throw Error("cannot write " + path + ": cannot start ffmpeg: " + std::strerror(errno));
  }
  fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  impl_->pid = pid;
  impl_->pipe_fd = fds[1];
  signal(SIGPIPE, SIG_IGN);  // a failing ffmpeg gives a write error, not a dead program
}

VideoWriter::~VideoWriter() {
  if (impl_->pid >= 0) {
    kill(impl_->pid, SIGTERM);
    impl_->Wait();
  }
  std::remove(impl_->log.c_str());
}

void VideoWriter::Add(const Image& frame) {
  if (frame.width != impl_->width || frame.height != impl_->height)
    throw Error("video " + impl_->file.Path() + ": a frame of another size");
  if (impl_->pipe_fd < 0) throw Error("video " + impl_->file.Path() + ": already finished");
  const std::uint8_t* p = frame.rgba.data();
  std::size_t left = frame.rgba.size();
  while (left > 0) {
    const ssize_t n = write(impl_->pipe_fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      impl_->Wait();
      throw Error("cannot write " + impl_->file.Path() + ": ffmpeg stopped: " + impl_->LastLogLine());
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ++impl_->frames;
}

void VideoWriter::Finish() {
  if (!impl_->Wait())
    throw Error("cannot write " + impl_->file.Path() + ": ffmpeg failed: " + impl_->LastLogLine());
  impl_->file.Commit();
}

int VideoWriter::Frames() const { return impl_->frames; }

}  // namespace og
