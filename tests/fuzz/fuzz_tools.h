// What the fuzz harnesses share: the input as a file (the readers take paths), and the rule that
// a frame holds finite numbers only. A harness that finds a broken rule stops with abort(), which
// libFuzzer reports as a crash with the input that caused it.
#pragma once
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "finite_frame.h"
#include "og/draw/frame.h"

namespace og::fuzz {

// `bytes` written to a file of this process named `name` (its extension chooses the reader).
inline std::string TempFile(const std::string& name, const std::uint8_t* bytes, std::size_t size) {
  static const std::string folder = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/og_fuzz_" + std::to_string(getpid()) + "_";
  }();
  const std::string path = folder + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(bytes),
                                                                static_cast<std::streamsize>(size));
  return path;
}

// Stops the run when the frame holds a number that is not finite: a drawn NaN is a finding.
inline void RequireFinite(const Frame& frame, const char* what) {
  const std::string where = test::FirstNonFinite(frame);
  if (where.empty()) return;
  std::fprintf(stderr, "%s: a non-finite number in the frame: %s\n", what, where.c_str());
  std::abort();
}

}  // namespace og::fuzz
