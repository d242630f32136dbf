// FileWriter: an output file written in large pieces (PNG files, the vector writers' files).
#pragma once
#include <cstddef>
#include <cstdio>
#include <string>

#include "byte_sink.h"

namespace og::frontend {

class FileWriter final : public ByteSink {
 public:
  // Creates or truncates the file. Throws og::Error(reason), without the path (the caller adds it).
  explicit FileWriter(const std::string& path);
  ~FileWriter() override;  // closes without reporting; call Close to learn of errors
  FileWriter(const FileWriter&) = delete;
  FileWriter& operator=(const FileWriter&) = delete;

  void Write(std::string_view bytes) override;
  // Bytes written so far (PDF needs the offsets of its objects).
  std::size_t Written() const { return written_; }
  // Closes the file; throws og::Error(reason) if it could not be written completely.
  void Close();

 private:
  std::FILE* file_;
  std::size_t written_ = 0;
};

}  // namespace og::frontend
