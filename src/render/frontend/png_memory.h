// PNG files in memory (libpng): PNG files themselves, and the images inside vector files.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace og::frontend {

// What EncodePng keeps of RGBA8 pixels.
enum class PngChannels { Rgb, Rgba, Alpha };

// A PNG file of width × height pixels read from RGBA8 rows of 4·width bytes: colour only, colour
// and alpha, or the alpha channel as a grey image. `level` is zlib's (1 fast … 9 small). Throws
// og::Error when libpng fails.
std::string EncodePng(const std::uint8_t* rgba, int width, int height, PngChannels channels, int level);

// The compressed image data of a PNG file: its IDAT chunks joined, a zlib stream of scanlines
// that each start with their PNG filter byte. PDF's /FlateDecode reads it with /Predictor 15.
std::string PngImageData(std::string_view png);

// Base 64 (RFC 4648, with padding), as data: URIs want it.
std::string Base64(std::string_view bytes);

}  // namespace og::frontend
