// ByteSink: where bytes go in large pieces (a file, or a compressor in front of one).
#pragma once
#include <string_view>

namespace og::frontend {

class ByteSink {
 public:
  virtual ~ByteSink() = default;
  // Throws og::Error(reason) when the bytes cannot be written.
  virtual void Write(std::string_view bytes) = 0;
};

}  // namespace og::frontend
