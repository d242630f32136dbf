#include "png_memory.h"

#include <png.h>

#include <csetjmp>
#include <vector>

#include "og/core/error.h"

namespace og::frontend {

namespace {

void Append(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}

void Flush(png_structp) {}

[[noreturn]] void Fail(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

void Warn(png_structp, png_const_charp) {}

std::uint32_t BigEndian(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
         static_cast<std::uint32_t>(p[2]) << 8 | p[3];
}

}  // namespace

std::string EncodePng(const std::uint8_t* rgba, int width, int height, PngChannels channels, int level) {
  std::string out, error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, Fail, Warn);
  if (png == nullptr) throw Error("libpng cannot start");
  png_infop info = png_create_info_struct(png);
  const int components = channels == PngChannels::Rgb ? 3 : channels == PngChannels::Rgba ? 4 : 1;
  std::vector<std::uint8_t> row(static_cast<std::size_t>(width) * static_cast<std::size_t>(components));
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw Error("libpng cannot encode the image: " + error);
  }
  png_set_write_fn(png, &out, Append, Flush);
  png_set_compression_level(png, level);
  // No row filters: on rendered pictures (flat areas, lines, shading, fractal colours) zlib alone
  // gives files as small as libpng's adaptive filtering, or smaller, in a third of the time.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  const int type = channels == PngChannels::Rgb ? PNG_COLOR_TYPE_RGB
                   : channels == PngChannels::Rgba ? PNG_COLOR_TYPE_RGB_ALPHA
                                                   : PNG_COLOR_TYPE_GRAY;
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int j = 0; j < height; ++j) {
    const std::uint8_t* in = rgba + static_cast<std::size_t>(j) * static_cast<std::size_t>(width) * 4;
    if (channels == PngChannels::Rgba) {
      png_write_row(png, in);
      continue;
    }
    std::uint8_t* o = row.data();
    for (int i = 0; i < width; ++i, in += 4) {
      if (channels == PngChannels::Alpha) {
        *o++ = in[3];
      } else {
        *o++ = in[0];
        *o++ = in[1];
        *o++ = in[2];
      }
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

std::string PngImageData(std::string_view png) {
  std::string data;
  const auto* p = reinterpret_cast<const unsigned char*>(png.data());
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::size_t length = BigEndian(p + at);
    if (at + 12 + length > png.size()) break;
    if (png.substr(at + 4, 4) == "IDAT") data.append(png.substr(at + 8, length));
    at += 12 + length;
  }
  return data;
}

std::string Base64(std::string_view bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t v = static_cast<std::uint32_t>(p[i]) << 16 | static_cast<std::uint32_t>(p[i + 1]) << 8 | p[i + 2];
    out += kDigits[v >> 18];
    out += kDigits[(v >> 12) & 63];
    out += kDigits[(v >> 6) & 63];
    out += kDigits[v & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const std::uint32_t v = static_cast<std::uint32_t>(p[i]) << 16 | (two ? static_cast<std::uint32_t>(p[i + 1]) << 8 : 0u);
    out += kDigits[v >> 18];
    out += kDigits[(v >> 12) & 63];
    out += two ? kDigits[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace og::frontend
