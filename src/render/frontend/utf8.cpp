#include "utf8.h"

#include <cstdint>

namespace og::frontend {

namespace {

// The length of the UTF-8 sequence starting at text[i] and its code point; 0 if no valid
// sequence starts there.
std::size_t Sequence(std::string_view text, std::size_t i, char32_t& code) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t length;
  if (lead < 0x80) {
    code = lead;
    return 1;
  }
  if ((lead & 0xE0) == 0xC0) { length = 2; code = lead & 0x1F; }
  else if ((lead & 0xF0) == 0xE0) { length = 3; code = lead & 0x0F; }
  else if ((lead & 0xF8) == 0xF0) { length = 4; code = lead & 0x07; }
  else return 0;
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    code = (code << 6) | (byte(i + k) & 0x3F);
  }
  // Overlong forms, surrogates and values beyond Unicode are not valid UTF-8.
  static constexpr char32_t kMinimum[5] = {0, 0, 0x80, 0x800, 0x10000};
  if (code < kMinimum[length] || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF) return 0;
  return length;
}

}  // namespace

void DecodeUtf8(std::string_view text, std::vector<char32_t>& out) {
  out.clear();
  char32_t code;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = Sequence(text, i, code);
    out.push_back(length == 0 ? kReplacementCharacter : code);
    i += length == 0 ? 1 : length;
  }
}

std::vector<char32_t> DecodeUtf8(std::string_view text) {
  std::vector<char32_t> codes;
  codes.reserve(text.size());
  DecodeUtf8(text, codes);
  return codes;
}

std::string ValidUtf8(std::string_view text) {
  static constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD
  std::string out;
  out.reserve(text.size());
  char32_t code;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = Sequence(text, i, code);
    if (length == 0) {
      out += kReplacement;
      ++i;
    } else {
      out.append(text, i, length);
      i += length;
    }
  }
  return out;
}

}  // namespace og::frontend
