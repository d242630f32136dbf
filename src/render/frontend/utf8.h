// UTF-8 for labels, one decoder for every backend: code points for glyph lookup, and the text
// repaired for writers that pass it on (Cairo loses its whole context on invalid UTF-8, an XML
// reader rejects the file). Every byte that does not start a valid sequence (a stray byte, a
// truncated or overlong sequence, a surrogate, a value beyond Unicode) becomes U+FFFD.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace og::frontend {

inline constexpr char32_t kReplacementCharacter = U'\uFFFD';

// Replaces `out` by the code points of `text`.
void DecodeUtf8(std::string_view text, std::vector<char32_t>& out);
std::vector<char32_t> DecodeUtf8(std::string_view text);

// The text with every invalid byte replaced by U+FFFD; valid text comes back unchanged.
std::string ValidUtf8(std::string_view text);

}  // namespace og::frontend
