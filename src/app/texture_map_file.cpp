// TextureMap::LoadFromBitmapFile, defined here because reading PNG files belongs to the render layer.
#include <filesystem>

#include "og/core/error.h"
#include "og/core/installation.h"
#include "og/geo2d/texture_map.h"
#include "og/render/image.h"

namespace og {

TextureMap& TextureMap::LoadFromBitmapFile(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path examples = Installation::Current().examples_dir;
  const fs::path data = Installation::Current().data_dir;
  for (const fs::path& candidate : {fs::path(path), examples / path, data / path}) {
    std::error_code ec;
    if (!fs::is_regular_file(candidate, ec)) continue;
    Image image = ReadPng(candidate.string());
    return Def(image.width, image.height, std::move(image.rgba));
  }
  throw Error("TextureMap::LoadFromBitmapFile: cannot find " + path + " (nor under " + examples.string() + " or " + data.string() + ")");
}

}  // namespace og
