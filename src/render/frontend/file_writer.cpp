#include "file_writer.h"

#include <cerrno>
#include <cstring>

#include "og/core/error.h"

namespace og::frontend {

FileWriter::FileWriter(const std::string& path) : file_(std::fopen(path.c_str(), "wb")) {
  if (file_ == nullptr) throw Error(std::strerror(errno));
  // The pieces come from OutputBuffer and are large; stdio's own buffer would only add a copy.
  std::setvbuf(file_, nullptr, _IONBF, 0);
}

FileWriter::~FileWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void FileWriter::Write(std::string_view bytes) {
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) throw Error(std::strerror(errno));
  written_ += bytes.size();
}

void FileWriter::Close() {
  std::FILE* file = file_;
  file_ = nullptr;
  // fclose reports late errors too (a full disk on a network file system).
  if (file != nullptr && std::fclose(file) != 0) throw Error(std::strerror(errno));
}

}  // namespace og::frontend
