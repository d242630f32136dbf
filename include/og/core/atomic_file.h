/// AtomicFile: write a file under a temporary name and rename it into place, so a failed or
/// interrupted write never leaves a partial output file behind.
#pragma once
#include <string>

namespace og {

class AtomicFile {
 public:
  // Throws og::Error naming the folder when it does not exist or cannot be written.
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& TempPath() const { return temp_; }
  const std::string& Path() const { return path_; }
  void Commit();  // renames the temporary file to the final path

  // The whole of `text` into `path` this way; og::Error "cannot write PATH…" otherwise.
  static void WriteText(const std::string& path, const std::string& text);

 private:
  std::string path_, temp_;
  bool committed_ = false;
};

}  // namespace og
