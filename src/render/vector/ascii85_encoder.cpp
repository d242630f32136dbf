#include "ascii85_encoder.h"

namespace og::vector {

void Ascii85Encoder::Put(char c) {
  out_ << c;
  if (++column_ == 75) {
    out_ << '\n';
    column_ = 0;
  }
}

void Ascii85Encoder::Group(std::uint32_t value, int bytes) {
  if (bytes == 4 && value == 0) {
    Put('z');
    return;
  }
  char digits[5];
  for (int i = 4; i >= 0; --i) {
    digits[i] = static_cast<char>('!' + value % 85);
    value /= 85;
  }
  for (int i = 0; i < bytes + 1; ++i) Put(digits[i]);  // a partial group keeps n + 1 digits
}

void Ascii85Encoder::Write(std::string_view bytes) {
  for (const char c : bytes) {
    pending_ = pending_ << 8 | static_cast<unsigned char>(c);
    if (++pending_bytes_ == 4) {
      Group(pending_, 4);
      pending_ = 0;
      pending_bytes_ = 0;
    }
  }
}

void Ascii85Encoder::Finish() {
  if (pending_bytes_ > 0) Group(pending_ << (8 * (4 - pending_bytes_)), pending_bytes_);
  pending_ = 0;
  pending_bytes_ = 0;
  out_ << "~>\n";
  column_ = 0;
}

}  // namespace og::vector
