// Test tools shared by the vector-output tests: a scratch folder per test process, and external
// rasterisers (librsvg, poppler, ghostscript) turning SVG, PDF and EPS files back into pixels.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "og/render/image.h"
#include "og/render/vector_writer.h"

namespace og::vector_tools {

inline std::filesystem::path FolderPath() {
  return std::filesystem::temp_directory_path() / ("og_render_test_" + std::to_string(getpid()));
}

// The folder the files of this test process go to, removed when the tests end.
inline std::filesystem::path Folder() {
  static const std::filesystem::path folder = [] {
    const std::filesystem::path f = FolderPath();
    std::filesystem::remove_all(f);
    std::filesystem::create_directories(f);
    return f;
  }();
  return folder;
}

class RemoveFolder : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(FolderPath(), ignored);
  }
};
inline ::testing::Environment* const kRemoveFolder = ::testing::AddGlobalTestEnvironment(new RemoveFolder);

inline std::string Slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The PDF file with every /FlateDecode stream inflated in place, so that tests can read the
// content streams' operators. (Lengths and the cross-reference table no longer fit: for reading only.)
inline std::string InflatePdfStreams(const std::string& pdf) {
  std::string out;
  std::size_t at = 0;
  for (std::size_t start; (start = pdf.find("stream\n", at)) != std::string::npos;) {
    const std::size_t data = start + 7;
    const std::size_t end = pdf.find("\nendstream", data);
    if (end == std::string::npos || (start > 0 && pdf[start - 1] == 'd')) {  // "endstream"
      out.append(pdf, at, data - at);
      at = data;
      continue;
    }
    const std::size_t dictionary = pdf.rfind("<<", start);
    const bool flate = dictionary != std::string::npos && pdf.find("/FlateDecode", dictionary) < start;
    out.append(pdf, at, data - at);
    if (!flate) {
      out.append(pdf, data, end - data);
    } else {
      z_stream z{};
      inflateInit(&z);
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(pdf.data() + data));
      z.avail_in = static_cast<uInt>(end - data);
      char buffer[65536];
      int status = Z_OK;
      while (status == Z_OK) {
        z.next_out = reinterpret_cast<Bytef*>(buffer);
        z.avail_out = sizeof buffer;
        status = inflate(&z, Z_NO_FLUSH);
        out.append(buffer, sizeof buffer - z.avail_out);
      }
      inflateEnd(&z);
    }
    at = end;
  }
  out.append(pdf, at, std::string::npos);
  return out;
}

inline int RunTool(const std::string& command) { return std::system((command + " > /dev/null 2>&1").c_str()); }

inline bool HasTool(const std::string& name) {
  return std::system(("command -v " + name + " > /dev/null 2>&1").c_str()) == 0;
}

// A path quoted for the shell (built by appending: GCC 12 warns falsely about "'" + string).
inline std::string Quote(const std::filesystem::path& path) {
  std::string quoted = "'";
  quoted += path.string();
  quoted += '\'';
  return quoted;
}

inline const char* Extension(VectorFormat format) {
  switch (format) {
    case VectorFormat::Svg: return "svg";
    case VectorFormat::Pdf: return "pdf";
    case VectorFormat::Eps: return "eps";
    case VectorFormat::CairoPng: return "png";
  }
  return "";
}

inline const char* Rasteriser(VectorFormat format) {
  return format == VectorFormat::Svg ? "rsvg-convert" : format == VectorFormat::Pdf ? "pdftoppm" : "gs";
}

// The file rasterised at one pixel a point, as tests/app/export_test.cpp does (a PNG is read as is).
inline Image Rasterise(const std::filesystem::path& file, VectorFormat format) {
  if (format == VectorFormat::CairoPng) return ReadPng(file.string());
  const std::string in = Quote(file);
  const std::filesystem::path png = file.string() + ".png";
  std::string command;
  if (format == VectorFormat::Svg) command = "rsvg-convert -b white -o " + Quote(png) + " " + in;
  if (format == VectorFormat::Pdf) command = "pdftoppm -png -r 72 -singlefile " + in + " " + in;  // appends .png
  if (format == VectorFormat::Eps)
    command = "gs -q -dSAFER -dBATCH -dNOPAUSE -dEPSCrop -sDEVICE=png16m -r72 -dTextAlphaBits=4 -dGraphicsAlphaBits=4 -o " +
              Quote(png) + " " + in;
  EXPECT_EQ(std::system((command + " > /dev/null 2>&1").c_str()), 0) << command;
  return ReadPng(png.string());
}

// Where two pictures of one size differ, outside a band along the edges of either picture: an
// edge pixel is one whose colour differs from one of its eight neighbours' by more than
// `threshold` in some channel, and the band is the edge pixels and those within `band` − 1
// pixels of them. Antialiased edges and a shift of an edge by a pixel (two renderers cover edge
// pixels differently) fall in the band; a face, line or shade that one picture shows and the
// other does not is counted.
struct PictureDifference {
  long differ = 0;   // pixels outside the band that differ by more than the threshold
  long outside = 0;  // pixels outside the band
  long total = 0;    // all pixels
  double Share() const { return total > 0 ? static_cast<double>(differ) / static_cast<double>(total) : 0; }
};

inline PictureDifference DifferOutsideEdges(const Image& a, const Image& b, int threshold = 32, int band = 1) {
  PictureDifference d;
  if (a.width != b.width || a.height != b.height) return d;
  const int w = a.width, h = a.height;
  const auto far = [threshold](const std::array<std::uint8_t, 4>& p, const std::array<std::uint8_t, 4>& q) {
    for (int k = 0; k < 3; ++k)
      if (std::abs(int{p[k]} - int{q[k]}) > threshold) return true;
    return false;
  };
  std::vector<std::uint8_t> in_band(static_cast<std::size_t>(w) * h, 0);
  for (const Image* image : {&a, &b})
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const auto p = image->Pixel(x, y);
        bool edge = false;
        for (int v = std::max(0, y - 1); v <= std::min(h - 1, y + 1) && !edge; ++v)
          for (int u = std::max(0, x - 1); u <= std::min(w - 1, x + 1) && !edge; ++u) edge = far(p, image->Pixel(u, v));
        if (edge) in_band[static_cast<std::size_t>(y) * w + x] = 1;
      }
  for (int grow = 1; grow < band; ++grow) {  // widen the band by a pixel
    std::vector<std::uint8_t> wider = in_band;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (in_band[static_cast<std::size_t>(y) * w + x])
          for (int v = std::max(0, y - 1); v <= std::min(h - 1, y + 1); ++v)
            for (int u = std::max(0, x - 1); u <= std::min(w - 1, x + 1); ++u) wider[static_cast<std::size_t>(v) * w + u] = 1;
    in_band = std::move(wider);
  }
  d.total = static_cast<long>(w) * h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (in_band[static_cast<std::size_t>(y) * w + x]) continue;
      ++d.outside;
      d.differ += far(a.Pixel(x, y), b.Pixel(x, y));
    }
  return d;
}

}  // namespace og::vector_tools
