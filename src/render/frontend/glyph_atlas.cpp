#include "glyph_atlas.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cstring>

#include "og/core/error.h"

namespace og::frontend {

namespace {
constexpr int kMaxHeight = 4096;
constexpr int kPadding = 1;  // keeps linear filtering from bleeding between neighbours
}  // namespace

struct GlyphAtlas::Face {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Face() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

GlyphAtlas::GlyphAtlas(const std::string& font_file) : face_(std::make_unique<Face>()) {
  if (FT_Init_FreeType(&face_->library) != 0) throw Error("GlyphAtlas: FreeType cannot start");
  if (FT_New_Face(face_->library, font_file.c_str(), 0, &face_->face) != 0)
    throw Error("GlyphAtlas: cannot load the font " + font_file);
  pixels_.assign(static_cast<std::size_t>(width_) * height_, 0);
}

GlyphAtlas::~GlyphAtlas() = default;

void GlyphAtlas::BeginFrame() {
  if (overflowed_) Reset();
}

void GlyphAtlas::Reset() {
  glyphs_.clear();
  std::fill(pixels_.begin(), pixels_.end(), 0);
  shelf_x_ = shelf_y_ = shelf_height_ = 0;
  overflowed_ = false;
  ++revision_;
}

void GlyphAtlas::SetSize(int pixel_size) {
  if (pixel_size == current_size_) return;
  FT_Set_Pixel_Sizes(face_->face, 0, static_cast<FT_UInt>(pixel_size));
  current_size_ = pixel_size;
}

float GlyphAtlas::LineHeight(int pixel_size) {
  SetSize(pixel_size);
  return static_cast<float>(face_->face->size->metrics.height) / 64.0f;
}

float GlyphAtlas::Kerning(char32_t left, char32_t right, int pixel_size) {
  FT_Face face = face_->face;
  if (!FT_HAS_KERNING(face)) return 0;
  SetSize(pixel_size);
  FT_Vector k{0, 0};
  FT_Get_Kerning(face, FT_Get_Char_Index(face, left), FT_Get_Char_Index(face, right), FT_KERNING_DEFAULT, &k);
  return static_cast<float>(k.x) / 64.0f;
}

// Shelf packing: glyphs fill rows left to right; the image grows downward when a row is full.
bool GlyphAtlas::Reserve(int w, int h, int& x, int& y) {
  if (w + kPadding > width_) return false;
  if (shelf_x_ + w + kPadding > width_) {
    shelf_y_ += shelf_height_;
    shelf_x_ = 0;
    shelf_height_ = 0;
  }
  while (shelf_y_ + h + kPadding > height_) {
    if (height_ * 2 > kMaxHeight) return false;
    height_ *= 2;
    pixels_.resize(static_cast<std::size_t>(width_) * height_, 0);
  }
  x = shelf_x_;
  y = shelf_y_;
  shelf_x_ += w + kPadding;
  shelf_height_ = std::max(shelf_height_, h + kPadding);
  return true;
}

const Glyph& GlyphAtlas::Get(char32_t code_point, int pixel_size) {
  const std::uint64_t key = (static_cast<std::uint64_t>(code_point) << 16) | static_cast<std::uint64_t>(pixel_size);
  const auto found = glyphs_.find(key);
  if (found != glyphs_.end()) return found->second;

  Glyph glyph;
  SetSize(pixel_size);
  FT_Face face = face_->face;
  if (FT_Load_Char(face, code_point, FT_LOAD_RENDER) == 0) {
    const FT_Bitmap& bitmap = face->glyph->bitmap;
    glyph.advance = static_cast<float>(face->glyph->advance.x) / 64.0f;
    glyph.left = face->glyph->bitmap_left;
    glyph.top = face->glyph->bitmap_top;
    const int w = static_cast<int>(bitmap.width), h = static_cast<int>(bitmap.rows);
    if (w > 0 && h > 0 && bitmap.pixel_mode == FT_PIXEL_MODE_GRAY) {
      if (Reserve(w, h, glyph.atlas_x, glyph.atlas_y)) {
        glyph.width = w;
        glyph.height = h;
        for (int row = 0; row < h; ++row)
          std::memcpy(&pixels_[static_cast<std::size_t>(glyph.atlas_y + row) * width_ + glyph.atlas_x],
                      bitmap.buffer + static_cast<std::ptrdiff_t>(row) * bitmap.pitch, static_cast<std::size_t>(w));
        ++revision_;
      } else {
        overflowed_ = true;  // drawn blank this frame, and not cached, so it comes back next frame
        uncached_ = glyph;
        return uncached_;
      }
    }
  }
  return glyphs_.emplace(key, glyph).first->second;
}

}  // namespace og::frontend
