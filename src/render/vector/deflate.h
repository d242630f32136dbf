// Deflater: zlib compression of a PDF stream as it is written, in builds that link zlib
// (compile definition OG_WITH_ZLIB); without it, CanDeflate() is false and nothing compresses.
#pragma once
#include <memory>
#include <string>

#include "../frontend/byte_sink.h"

namespace og::vector {

// Whether this build can compress.
bool CanDeflate();

// Compresses what it is given (zlib format, /FlateDecode) and writes the result to `out`.
class Deflater final : public frontend::ByteSink {
 public:
  // Level 1 (fast) … 9 (small). Throws og::Error when the build has no zlib.
  Deflater(frontend::ByteSink& out, int level);
  ~Deflater() override;
  Deflater(const Deflater&) = delete;
  Deflater& operator=(const Deflater&) = delete;

  void Write(std::string_view bytes) override;
  // Writes the end of the compressed data.
  void Finish();

 private:
  struct State;  // zlib's z_stream, kept out of this header
  void Run(int flush);

  frontend::ByteSink& out_;
  std::unique_ptr<State> state_;
  std::string buffer_;
};

}  // namespace og::vector
