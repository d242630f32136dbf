// A write that fails half-way — the file-size limit of the shell's `ulimit -f` stops it after a
// few kilobytes, as a full disk would — leaves the old file or none, never a truncated one and
// no temporary file: PNG, SVG, PDF, EPS, MP4 and the gallery.
#include <gtest/gtest.h>

#include <set>

#include "og/render/image.h"
#include "og_command.h"

namespace og {
namespace {

using namespace og_command;

constexpr const char* kOld = "the old picture\n";

// og ARGS with files limited to 8 KiB (bash counts ulimit -f in blocks of 1024 bytes).
Result OgLimited(const std::string& args) { return Shell("ulimit -f 8; '" + std::string(OG_EXE) + "' " + args); }

std::set<std::string> Names(const fs::path& folder) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

void ExpectFailedWrite(const std::string& format, const std::string& args) {
  SCOPED_TRACE(format);
  const fs::path folder = TempFolder("full_" + format);
  const fs::path path = folder / ("picture." + format);
  // Over an old file: the old file stays as it was.
  std::ofstream(path) << kOld;
  Result r = OgLimited(args + " --format " + format + " --out '" + path.string() + "'");
  ExpectOneLineError(r, "cannot write " + path.string());
  EXPECT_EQ(Slurp(path), kOld);
  EXPECT_EQ(Names(folder), std::set<std::string>{"picture." + format}) << "a temporary file is left";
  // Without one: no file.
  fs::remove(path);
  r = OgLimited(args + " --format " + format + " --out '" + path.string() + "'");
  ExpectOneLineError(r, "cannot write " + path.string());
  EXPECT_TRUE(fs::is_empty(folder)) << "left: " << *Names(folder).begin();
  // And the same command without the limit writes the file: the limit was what stopped it.
  r = Og(args + " --format " + format + " --out '" + path.string() + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_GT(fs::file_size(path), 8u * 1024) << "the file is small enough to pass the limit";
}

TEST(FailedWrite, LeavesTheOldPictureOrNone) {
  for (const char* format : {"png", "svg", "pdf", "eps"}) ExpectFailedWrite(format, "render torus_as_locus2 --size 800x600");
}

TEST(FailedWrite, LeavesTheOldVideoOrNone) {
  ExpectFailedWrite("mp4", "render mandelbrot_set2 --frames 10 --size 320x240");  // 75 KB: detail compresses badly
}

// The gallery goes on past the scenes whose files fail, and every file it leaves is whole.
TEST(FailedWrite, TheGalleryLeavesOnlyWholeFiles) {
  const fs::path folder = TempFolder("full_gallery");
  std::ofstream(folder / "index.html") << kOld;
  // Fourteen 2D scenes without video loops: enough for the limit to cut some files and not others.
  const Result r = OgLimited(
      "gallery --size 96x64 --loop-frames 0 --scenes circumcircle,circumference,minimal2d,paramcurve2d,quadratrix,"
      "get_evolute,get_pedal,get_orthonomic,get_anti_pedal,get_offset,pencil_of_circles,confocal_conics,cassini,"
      "koch_curve --out '" + folder.string() + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("og: error: "), std::string::npos);
  int pictures = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    ASSERT_NE(name[0], '.') << "a temporary file is left: " << name;
    if (entry.is_directory()) continue;  // three/: the copied three.js
    const std::string text = Slurp(entry.path());
    if (name.ends_with(".png")) {
      EXPECT_NO_THROW(ReadPng(entry.path().string())) << name;
      ++pictures;
    } else if (name.ends_with(".svg")) {
      EXPECT_TRUE(text.ends_with("</svg>\n")) << name;
    } else if (name == "gallery.css") {
      EXPECT_TRUE(text.ends_with(".failed { color: #a00; }\n")) << "gallery.css is cut";
    } else if (name == "gallery.js") {
      EXPECT_TRUE(text.ends_with("})();\n")) << "gallery.js is cut";
    } else if (name == "index.html") {
      EXPECT_TRUE(text == kOld || text.ends_with("</html>\n")) << "index.html is cut";
    } else {
      ADD_FAILURE() << "unexpected file " << name;
    }
  }
  EXPECT_GT(pictures, 10) << "the small pictures are written";
}

}  // namespace
}  // namespace og
