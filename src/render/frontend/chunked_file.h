// ChunkedFile: a binary or text file written through a buffer of 1 MiB, so that exporters stream
// big meshes without holding the whole file in memory.
#pragma once
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "file_writer.h"

namespace og::frontend {

class ChunkedFile {
 public:
  // Throws og::Error(reason), without the path (the caller adds it).
  explicit ChunkedFile(const std::string& path) : file_(path), buffer_(kSize) {}

  // Appends the bytes of a value (little-endian, as the machine has it).
  template <class T>
  void Put(const T& value) {
    if (used_ + sizeof value > kSize) Flush();
    std::memcpy(buffer_.data() + used_, &value, sizeof value);
    used_ += sizeof value;
  }
  void Bytes(std::string_view bytes) {
    if (used_ + bytes.size() > kSize) Flush();
    if (bytes.size() > kSize) {
      file_.Write(bytes);
      return;
    }
    std::memcpy(buffer_.data() + used_, bytes.data(), bytes.size());
    used_ += bytes.size();
  }
  // Writes what is buffered and closes the file; throws og::Error(reason).
  void Close() {
    Flush();
    file_.Close();
  }

 private:
  static constexpr std::size_t kSize = 1 << 20;
  void Flush() {
    file_.Write(std::string_view(buffer_.data(), used_));
    used_ = 0;
  }

  FileWriter file_;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
};

}  // namespace og::frontend
