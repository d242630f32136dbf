/// TextureMap: a picture (RGBA pixels, top row first) to lay on a rectangle of a scene — the
/// handbook's textured rectangles (the dog and the cats of "cats_and_dog1.cpp").
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace og {

class TextureMap {
 public:
  // width × height pixels, 4 bytes each; throws og::Error when the sizes do not fit.
  TextureMap& Def(int width, int height, std::vector<std::uint8_t> rgba);
  // Reads a PNG file: the path as given, else under the project's examples/ folder, else under
  // examples/data/ (where the gallery's pictures are). Throws og::Error naming the file otherwise.
  // Defined with the application layer, which reads image files.
  TextureMap& LoadFromBitmapFile(const std::string& path);

  int Width() const { return width_; }
  int Height() const { return height_; }
  bool IsDefined() const { return pixels_ != nullptr; }
  const std::shared_ptr<const std::vector<std::uint8_t>>& Pixels() const { return pixels_; }

 private:
  int width_ = 0, height_ = 0;
  std::shared_ptr<const std::vector<std::uint8_t>> pixels_;  // shared by every frame it is drawn in
};

}  // namespace og
