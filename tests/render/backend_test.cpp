// The backend registry and interface: every backend found by name and by format, and each one
// making through Open / Render / ReadBack / Finish exactly what its renderer or writer makes.
#include "og/render/backend.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "og/core/error.h"
#include "og/render/cpu_renderer.h"
#include "og/render/headless_gl.h"
#include "vector_tools.h"

namespace og {
namespace {

using namespace vector_tools;
namespace fs = std::filesystem;

constexpr int kWidth = 160, kHeight = 120;

Frame SmallFrame() {
  Frame frame;
  frame.view.window = {-12, 12, -8, 8};
  Style pen;
  pen.color = Blue;
  pen.weight = 3;
  frame.AddArc({0, 0}, 5, 0, 2 * PI, false, pen);
  pen.color = Red;
  frame.AddSegment({-8, -6, 0}, {8, 6, 0}, pen);
  frame.AddText({-3, 6, 0}, "\xCE\xB3=1", 24, TextAlign::Left, pen);
  return frame;
}

std::unique_ptr<Backend> Make(std::string_view name) {
  const BackendInfo* info = FindBackend(name);
  if (!info) throw Error("no backend " + std::string(name));
  return info->make();
}

TEST(BackendRegistry, NamesAreUniqueAndEveryFormatHasADefault) {
  std::set<std::string_view> names;
  for (const BackendInfo& b : Backends()) {
    EXPECT_TRUE(names.insert(b.name).second) << b.name;
    EXPECT_EQ(FindBackend(b.name), &b);
    EXPECT_NE(b.make, nullptr) << b.name;
    EXPECT_FALSE(b.extension.empty()) << b.name;
  }
  for (const std::string_view format : BackendFormats()) {
    const BackendInfo* b = FindBackendForFormat(format);
    ASSERT_NE(b, nullptr) << format;
    EXPECT_EQ(b->format, format);
  }
  EXPECT_EQ(FindBackendForFormat("png")->name, "cpu");
  EXPECT_EQ(FindBackend("bmp"), nullptr);
  EXPECT_EQ(FindBackendForFormat("bmp"), nullptr);
}

TEST(BackendRegistry, TheFormatsOfTheRenderersAndWriters) {
  const std::vector<std::string_view> formats = BackendFormats();
  for (const char* format : {"png", "svg", "pdf", "eps"})
    EXPECT_NE(std::find(formats.begin(), formats.end(), format), formats.end()) << format;
}

TEST(CpuBackend, ReadBackIsTheRenderersPictureAndFinishItsPng) {
  const Frame frame = SmallFrame();
  auto backend = Make("cpu");
  backend->Open(kWidth, kHeight);
  backend->Render(frame);
  const Image image = backend->ReadBack();
  CpuRenderer cpu;
  EXPECT_EQ(image.rgba, cpu.Render(frame, kWidth, kHeight).rgba);
  const fs::path png = Folder() / "backend_cpu.png";
  backend->Finish(png.string());
  EXPECT_EQ(ReadPng(png.string()).rgba, image.rgba);
  // Another size on the same backend.
  backend->Open(kWidth / 2, kHeight / 2);
  backend->Render(frame);
  EXPECT_EQ(backend->ReadBack().width, kWidth / 2);
}

TEST(GlBackend, ReadBackIsHeadlessGlsPicture) {
  const Frame frame = SmallFrame();
  auto backend = Make("gl");
  backend->Open(kWidth, kHeight);
  backend->Render(frame);
  HeadlessGl gl(kWidth, kHeight);
  EXPECT_EQ(backend->ReadBack().rgba, gl.Render(frame).rgba);
}

TEST(VectorBackends, FinishWritesWhatWriteVectorWrites) {
  const Frame frame = SmallFrame();
  for (const auto& [name, format] : {std::pair{"svg", VectorFormat::Svg}, {"pdf", VectorFormat::Pdf},
                                     {"eps", VectorFormat::Eps}}) {
    auto backend = Make(name);
    backend->Open(kWidth, kHeight);
    backend->Render(frame);
    const fs::path by_backend = Folder() / (std::string("backend.") + name);
    const fs::path direct = Folder() / (std::string("direct.") + name);
    backend->Finish(by_backend.string());
    WriteVector(frame, kWidth, kHeight, format, direct.string());
    EXPECT_EQ(Slurp(by_backend), Slurp(direct)) << name;
    EXPECT_THROW(backend->ReadBack(), Error) << name;  // files only
  }
}

TEST(Backends, BadSizesAndMissingFramesAreOneLineErrors) {
  for (const BackendInfo& b : Backends()) {
    if (b.name == "gl") continue;  // HeadlessGl's own test covers it
    auto backend = b.make();
    try {
      backend->Open(0, 10);
      ADD_FAILURE() << b.name << " accepted a 0x10 picture";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("0x10"), std::string::npos) << b.name << ": " << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << b.name;
    }
  }
  auto svg = Make("svg");
  svg->Open(kWidth, kHeight);
  const fs::path path = Folder() / "never.svg";
  EXPECT_THROW(svg->Finish(path.string()), Error);
  EXPECT_FALSE(fs::exists(path));
}

// The backends are peers: a file in one backend's folder includes the front end's private headers
// and its own, never another backend's.
TEST(RenderLayout, BackendsIncludeOnlyTheFrontEnd) {
  const fs::path render = fs::path(OG_SOURCE_DIR) / "src" / "render";
  const std::regex sibling(R"re(#include\s+"\.\./([a-z_]+)/)re");
  int files = 0;
  for (const auto& folder : fs::directory_iterator(render)) {
    if (!folder.is_directory() || folder.path().filename() == "frontend") continue;
    for (const auto& file : fs::directory_iterator(folder.path())) {
      std::ifstream in(file.path());
      ++files;
      for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_search(line, m, sibling)) {
          EXPECT_EQ(m[1], "frontend") << file.path() << ": " << line;
        }
      }
    }
  }
  EXPECT_GT(files, 50);
  // And the front end includes no backend.
  for (const auto& file : fs::directory_iterator(render / "frontend")) {
    std::ifstream in(file.path());
    for (std::string line; std::getline(in, line);) EXPECT_EQ(line.find("#include \"../"), std::string::npos) << file.path();
  }
}

}  // namespace
}  // namespace og
