// Test tools shared by the tests that run the real `og` program (OG_EXE): a shell command with
// its status and both output streams, a scratch folder per process, and the check that an error
// is the one line the command line promises.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace og::og_command {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string out, err;
};

inline std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// An empty folder of this process (ctest runs tests in parallel processes).
inline fs::path TempFolder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("og_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

inline Result Shell(const std::string& command_line) {
  static const fs::path folder = TempFolder("io");
  const std::string command =
      command_line + " > '" + (folder / "out").string() + "' 2> '" + (folder / "err").string() + "'";
  Result r;
  const int raw = std::system(command.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = Slurp(folder / "out");
  r.err = Slurp(folder / "err");
  return r;
}

// `og ARGS` with this build's program.
inline Result Og(const std::string& args) { return Shell(std::string("'") + OG_EXE + "' " + args); }

inline void ExpectOneLineError(const Result& r, const std::string& needle) {
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind("og: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

}  // namespace og::og_command
