#include "og/render/text_layout.h"

#include <variant>

#include "frame_batcher.h"
#include "og/render/image.h"

namespace og {

struct TextLayout::Impl {
  Impl() : atlas(OG_FONT_FILE) {}
  frontend::GlyphAtlas atlas;
  frontend::FrameBatcher batcher;
  Frame single;  // one text item at a time, in the frame's view
};

TextLayout::TextLayout() : impl_(std::make_unique<Impl>()) {}
TextLayout::~TextLayout() = default;

std::vector<GlyphBox> TextLayout::Glyphs(const Frame& frame, int width, int height) {
  RequireImageSize("TextLayout: ", width, height);
  std::vector<GlyphBox> boxes;
  Frame& single = impl_->single;
  single.view = frame.view;
  for (std::size_t i = 0; i < frame.items.size(); ++i) {
    const Text* text = std::get_if<Text>(&frame.items[i]);
    if (text == nullptr) continue;
    single.items.assign(1, *text);
    // The batcher makes two triangles a glyph: corners 0 and 4 are its top left and bottom right.
    const std::vector<frontend::GlyphVertex>& v = impl_->batcher.Build(single, width, height, impl_->atlas).glyphs;
    for (std::size_t k = 0; k + 5 < v.size(); k += 6) {
      GlyphBox g{i, {}};
      g.box.Add(v[k].pixel[0], v[k].pixel[1]);
      g.box.Add(v[k + 4].pixel[0], v[k + 4].pixel[1]);
      boxes.push_back(g);
    }
  }
  return boxes;
}

}  // namespace og
