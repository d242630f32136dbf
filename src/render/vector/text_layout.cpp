#include "text_layout.h"

#include "../frontend/utf8.h"

namespace og::vector {

TextLayout::TextLayout(OutlineFont& font, std::string_view utf8) {
  const std::vector<char32_t> codes = frontend::DecodeUtf8(utf8);
  glyphs.reserve(codes.size());
  for (const char32_t code : codes) {
    const std::uint32_t glyph = font.GlyphIndex(code);
    glyphs.push_back({glyph, code, advance});
    advance += font.Glyph(glyph).advance;
  }
}

Real TextLayout::StartX(Real anchor_x, Real pixels_per_unit, TextAlign align) const {
  const Real width = advance * pixels_per_unit;
  if (align == TextAlign::Center) return anchor_x - 0.5 * width;
  if (align == TextAlign::Right) return anchor_x - width;
  return anchor_x;
}

}  // namespace og::vector
