#include "povray_program.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "og/core/error.h"

namespace og::povray {

namespace fs = std::filesystem;

std::string FindPovray() {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "");
  std::string folder;
  while (std::getline(folders, folder, ':')) {
    if (folder.empty()) continue;
    const fs::path exe = fs::path(folder) / "povray";
    if (access(exe.c_str(), X_OK) == 0) return exe.string();
  }
  return "";
}

namespace {

// povray's reason for failing: the line of its log that names the error, or the last one.
std::string ErrorLine(const std::string& log) {
  std::ifstream in(log);
  std::string line, last, error;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    last = line;
    if (error.empty() && (line.find("Error") != std::string::npos || line.find("error") != std::string::npos)) error = line;
  }
  std::string reason = error.empty() ? last : error;
  if (reason.empty()) reason = "no message";
  while (!reason.empty() && (reason.back() == '\r' || reason.back() == ' ')) reason.pop_back();
  return reason;
}

}  // namespace

void RunPovray(const std::string& pov, const std::string& png, int width, int height) {
  const std::string exe = FindPovray();
  if (exe.empty())
    throw Error("the povray program is not installed (Debian package povray; scripts/install-deps installs it)");
  const std::string log = png + ".log";
  std::vector<std::string> args = {exe, "+I" + pov, "+O" + png, "+W" + std::to_string(width), "+H" + std::to_string(height),
                                   "+FN", "+A0.1", "+AM2", "+R3", "-D", "-P", "-V"};
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  const int log_fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const pid_t pid = fork();
  if (pid == 0) {
    const int null_fd = open("/dev/null", O_RDWR);
    if (null_fd >= 0) dup2(null_fd, 0);
    if (log_fd >= 0) {
      dup2(log_fd, 1);
      dup2(log_fd, 2);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  if (log_fd >= 0) close(log_fd);
  if (pid < 0) throw Error(std::string("cannot start povray: ") + std::strerror(errno));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  const std::string reason = ok ? "" : ErrorLine(log);
  std::error_code ignored;
  fs::remove(log, ignored);
  if (!ok) throw Error("povray failed: " + reason);
  if (!fs::exists(png, ignored)) throw Error("povray wrote no picture");
}

}  // namespace og::povray
