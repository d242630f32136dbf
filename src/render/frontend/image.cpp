#include "og/render/image.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "og/core/atomic_file.h"
#include "og/core/error.h"
#include "file_writer.h"
#include "png_memory.h"

namespace og {

namespace {

std::string SizeText(const Image& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height);
}

bool IsConsistent(const Image& image) {
  return image.width > 0 && image.height > 0 &&
         image.rgba.size() == static_cast<std::size_t>(image.width) * image.height * 4;
}

png_image DescribeRgba(int width, int height) {
  png_image description;
  std::memset(&description, 0, sizeof description);
  description.version = PNG_IMAGE_VERSION;
  description.format = PNG_FORMAT_RGBA;
  description.width = static_cast<png_uint_32>(width);
  description.height = static_cast<png_uint_32>(height);
  return description;
}

bool IsOpaque(const Image& image) {
  std::uint8_t all = 255;
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) all &= image.rgba[i];
  return all == 255;
}

}  // namespace

void RequireImageSize(const std::string& prefix, int width, int height) {
  if (width <= 0 || height <= 0 || width > kMaxImageSide || height > kMaxImageSide)
    throw Error(prefix + "image size " + std::to_string(width) + "x" + std::to_string(height) + " is invalid");
}

void WritePng(const Image& image, const std::string& path) {
  if (!IsConsistent(image)) throw Error("cannot write " + path + ": image " + SizeText(image) + " is empty or inconsistent");
  AtomicFile file(path);
  // Opaque pictures (all that the renderers make) need no alpha channel: a quarter less to compress.
  const frontend::PngChannels channels = IsOpaque(image) ? frontend::PngChannels::Rgb : frontend::PngChannels::Rgba;
  const std::string png = frontend::EncodePng(image.rgba.data(), image.width, image.height, channels, 6);
  try {
    frontend::FileWriter out(file.TempPath());
    out.Write(png);
    out.Close();
  } catch (const Error& e) {
    throw Error("cannot write " + path + ": " + e.what());
  }
  file.Commit();
}

Image ReadPng(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw Error("cannot read " + path + ": no such file");
  png_image description = DescribeRgba(0, 0);
  if (!png_image_begin_read_from_file(&description, path.c_str()))
    throw Error("cannot read " + path + ": " + description.message);
  description.format = PNG_FORMAT_RGBA;  // libpng converts grey, palette and 16-bit files
  Image image(static_cast<int>(description.width), static_cast<int>(description.height));
  if (!png_image_finish_read(&description, nullptr, image.rgba.data(), 0, nullptr)) {
    const std::string reason = description.message;
    png_image_free(&description);
    throw Error("cannot read " + path + ": " + reason);
  }
  return image;
}

ImageDifference CompareImages(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size())
    throw Error("CompareImages: sizes differ (" + SizeText(a) + " and " + SizeText(b) + ")");
  ImageDifference d;
  if (a.rgba.empty()) return d;
  long long sum = 0, pixels_over = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    int pixel_max = 0;
    for (std::size_t c = 0; c < 4; ++c) {
      const int diff = std::abs(int{a.rgba[i + c]} - int{b.rgba[i + c]});
      sum += diff;
      pixel_max = std::max(pixel_max, diff);
    }
    d.max = std::max(d.max, pixel_max);
    if (pixel_max > threshold) ++pixels_over;
  }
  d.mean = static_cast<double>(sum) / static_cast<double>(a.rgba.size());
  d.fraction_over = static_cast<double>(pixels_over) / static_cast<double>(a.rgba.size() / 4);
  return d;
}

}  // namespace og
