/// TextLayout: where the glyphs of a frame's text items land in a picture, laid out exactly as the
/// renderers lay them out (the same font, sizes, kerning and pen rounding), for the checks that
/// labels lie inside the picture and do not overlap.
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "og/draw/frame.h"
#include "og/draw/pixel_box.h"

namespace og {

/// The inked rectangle of one glyph in pixels (x right, y down), and the frame item it belongs to.
struct GlyphBox {
  std::size_t item = 0;
  PixelBox box;
};

class TextLayout {
 public:
  TextLayout();  // loads the renderers' font; throws og::Error when it is missing
  ~TextLayout();
  TextLayout(const TextLayout&) = delete;
  TextLayout& operator=(const TextLayout&) = delete;

  // One box for every visible glyph of the frame's text items (blanks and text the renderers do
  // not show, such as text behind the eye or in a NoColor, give none), item by item.
  std::vector<GlyphBox> Glyphs(const Frame& frame, int width, int height);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace og
