#include "og/core/atomic_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "og/core/error.h"

namespace og {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  const fs::path p(path_);
  const fs::path folder = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw Error("cannot write " + path_ + ": folder " + folder.string() + " does not exist");
  if (access(folder.c_str(), W_OK) != 0) throw Error("cannot write " + path_ + ": folder " + folder.string() + " is not writable");
  if (fs::is_directory(p, ec)) throw Error("cannot write " + path_ + ": it is a folder");
  std::string hidden = ".";  // built by appending: GCC 12 warns falsely (-Wrestrict) about "." + string
  hidden += p.filename().string();
  hidden += ".tmp" + std::to_string(getpid());
  temp_ = (folder / hidden).string();
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::Commit() {
  std::error_code ec;
  fs::rename(temp_, path_, ec);
  if (ec) throw Error("cannot write " + path_ + ": " + ec.message());
  committed_ = true;
}

void AtomicFile::WriteText(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  std::ofstream out(file.TempPath(), std::ios::binary);
  out << text;
  out.close();
  if (!out) throw Error("cannot write " + path);
  file.Commit();
}

}  // namespace og
