// GlyphAtlas: FreeType glyph bitmaps packed into one 8-bit coverage image, cached by code point
// and pixel size. CPU only; the text pipeline uploads the image when it changes.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace og::frontend {

struct Glyph {
  int left = 0, top = 0;           // bitmap offset from the pen position (top is upward)
  int width = 0, height = 0;       // bitmap size; 0 for blanks
  int atlas_x = 0, atlas_y = 0;    // bitmap position in the atlas
  float advance = 0;               // pixels to the next pen position
};

class GlyphAtlas {
 public:
  explicit GlyphAtlas(const std::string& font_file);  // throws og::Error naming the file
  ~GlyphAtlas();
  GlyphAtlas(const GlyphAtlas&) = delete;
  GlyphAtlas& operator=(const GlyphAtlas&) = delete;

  // Starts a frame: an atlas that overflowed during the last frame is emptied now, when no glyph
  // of the current frame can refer to it yet.
  void BeginFrame();
  const Glyph& Get(char32_t code_point, int pixel_size);
  float Kerning(char32_t left, char32_t right, int pixel_size);
  float LineHeight(int pixel_size);

  int Width() const { return width_; }
  int Height() const { return height_; }
  const std::vector<std::uint8_t>& Pixels() const { return pixels_; }
  // Increases whenever pixels change, so the uploader knows when to upload.
  std::uint64_t Revision() const { return revision_; }

 private:
  struct Face;
  void SetSize(int pixel_size);
  bool Reserve(int w, int h, int& x, int& y);
  void Reset();

  std::unique_ptr<Face> face_;
  Glyph uncached_;  // returned for a glyph that did not fit
  int width_ = 1024, height_ = 256;
  std::vector<std::uint8_t> pixels_;
  int shelf_x_ = 0, shelf_y_ = 0, shelf_height_ = 0;  // shelf packing cursor
  bool overflowed_ = false;
  std::uint64_t revision_ = 1;
  int current_size_ = 0;
  std::unordered_map<std::uint64_t, Glyph> glyphs_;
};

}  // namespace og::frontend
