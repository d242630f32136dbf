/// Image: 8-bit RGBA pixels, top row first; PNG reading and (atomic) writing with libpng.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace og {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row 0 at the top

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
  std::array<std::uint8_t, 4> Pixel(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
};

// The largest side of a picture any of the renderers makes (Mesa's framebuffer limit).
inline constexpr int kMaxImageSide = 16384;
// Throws og::Error "<prefix>image size WxH is invalid" unless both sides are in 1..kMaxImageSide.
void RequireImageSize(const std::string& prefix, int width, int height);

// Throws og::Error naming the file on failure; never leaves a partial file.
void WritePng(const Image& image, const std::string& path);
Image ReadPng(const std::string& path);

/// Per-channel absolute differences of two images of equal size (throws og::Error otherwise).
struct ImageDifference {
  int max = 0;        // largest channel difference, 0..255
  double mean = 0;    // mean channel difference
  double fraction_over = 0;  // fraction of pixels with a channel differing by more than `threshold`
};
ImageDifference CompareImages(const Image& a, const Image& b, int threshold = 32);

}  // namespace og
