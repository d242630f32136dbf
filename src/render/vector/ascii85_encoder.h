// Ascii85Encoder: binary data as PostScript's ASCII85 text (four bytes as five characters
// '!'..'u', "z" for four zeros, lines of 75 characters, "~>" at the end), for images in EPS files.
#pragma once
#include <cstdint>
#include <string_view>

#include "../frontend/byte_sink.h"
#include "output_buffer.h"

namespace og::vector {

class Ascii85Encoder final : public frontend::ByteSink {
 public:
  explicit Ascii85Encoder(OutputBuffer& out) : out_(out) {}
  void Write(std::string_view bytes) override;
  // Encodes the last partial group and writes the end of data, "~>".
  void Finish();

 private:
  void Group(std::uint32_t value, int bytes);
  void Put(char c);

  OutputBuffer& out_;
  std::uint32_t pending_ = 0;
  int pending_bytes_ = 0;
  int column_ = 0;
};

}  // namespace og::vector
