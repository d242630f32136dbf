// Test tools shared by the vector-output tests: a scratch folder per test process, and external
// rasterisers (librsvg, poppler, ghostscript) turning SVG, PDF and EPS files back into pixels.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

}  // namespace og::vector_tools
