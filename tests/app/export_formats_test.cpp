// `og render --format pov|pov-png|glb|obj|stl|ply`: each writes its file for a 3D scene, and bad
// input — a 2D frame, an unwritable place, an unknown format — is a one-line error that leaves
// no file behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "og_command.h"

namespace og {
namespace {

using namespace og_command;
namespace fs = std::filesystem;

// What each format's file starts with.
struct Expected {
  const char* format;
  std::string magic;
};

TEST(ExportFormats, EachFormatWritesItsFileForA3dScene) {
  const fs::path folder = TempFolder("export_formats");
  const Expected formats[] = {{"pov", "// A frame of opengeom"}, {"glb", "glTF"}, {"obj", "# written by opengeom"},
                              {"stl", "binary STL written by opengeom"}, {"ply", "ply\nformat binary_little_endian"}};
  for (const Expected& e : formats) {
    const fs::path out = folder / (std::string("some_objects.") + e.format);
    const Result r = Og("render some_objects --size 320x240 --format " + std::string(e.format) + " --out '" + out.string() + "'");
    EXPECT_EQ(r.status, 0) << e.format << ": " << r.err;
    EXPECT_EQ(Slurp(out).substr(0, e.magic.size()), e.magic) << e.format;
  }
}

TEST(ExportFormats, PovrayPictureForA3dScene) {
  if (std::system("command -v povray > /dev/null 2>&1") != 0) GTEST_SKIP() << "povray is not installed";
  const fs::path folder = TempFolder("export_pov_png");
  const Result r = Og("render some_objects --size 160x120 --format pov-png --out '" + (folder / "a.png").string() + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Slurp(folder / "a.png").substr(1, 3), "PNG");
  // Without --out the name comes from the scene, with the picture's extension.
  const Result named = Shell("cd '" + folder.string() + "' && '" + OG_EXE + "' render some_objects --size 160x120 --format pov-png");
  EXPECT_EQ(named.status, 0) << named.err;
  EXPECT_TRUE(fs::exists(folder / "some_objects.png"));
}

TEST(ExportFormats, BadInputIsOneLineAndLeavesNoFile) {
  const fs::path folder = TempFolder("export_bad");
  for (const char* format : {"pov", "pov-png", "glb", "obj", "stl", "ply"}) {
    const fs::path out = folder / (std::string("flat.") + format);
    ExpectOneLineError(Og("render circumcircle --format " + std::string(format) + " --out '" + out.string() + "'"),
                       "needs a 3D frame");
    EXPECT_FALSE(fs::exists(out)) << format;
    ExpectOneLineError(Og("render some_objects --format " + std::string(format) + " --out /nonexistent/x." + format),
                       "does not exist");
  }
  ExpectOneLineError(Og("render some_objects --format gltf --out '" + (folder / "x").string() + "'"), "unknown format 'gltf'");
  for (const auto& entry : fs::directory_iterator(folder)) ADD_FAILURE() << "left behind: " << entry.path();
}

}  // namespace
}  // namespace og
