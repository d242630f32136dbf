// og.ini: what each key sets, which file wins, and the one-line errors of a malformed file;
// `og config` and the defaults og.ini gives the command line.
#include "og/app/settings.h"

#include <gtest/gtest.h>

#include <fstream>

#include "og/core/error.h"
#include "og/render/image.h"
#include "og_command.h"

namespace {

using namespace og::og_command;

fs::path Write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

const og::Settings::Entry& EntryOf(const og::Settings& s, const std::string& key) {
  for (const auto& e : s.entries)
    if (e.key == key) return e;
  throw og::Error("no entry " + key);
}

// The message of the og::Error that reading `text` as og.ini throws.
std::string ErrorOf(const std::string& text) {
  const fs::path file = Write(TempFolder("settings_error") / "og.ini", text);
  try {
    og::Settings::Read({file.string()});
  } catch (const og::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(Settings, WithoutFilesEveryKeyHasItsDefault) {
  const og::Settings s = og::Settings::Read({"/nonexistent/og.ini"});
  EXPECT_EQ(s.output_folder, ".");
  EXPECT_EQ(s.picture_size, "1280x720");
  EXPECT_EQ(s.window_size, "1200x760");
  EXPECT_EQ(s.window_position, "auto");
  EXPECT_FALSE(s.allow_restart);
  EXPECT_EQ(s.renderer, "auto");
  ASSERT_EQ(s.entries.size(), 6u);
  for (const auto& e : s.entries) EXPECT_EQ(e.source, "default") << e.key;
}

TEST(Settings, TheWorkingFoldersFileWinsKeyByKey) {
  const fs::path folder = TempFolder("settings_order");
  const fs::path here = Write(folder / "here" / "og.ini", "# mine\n[picture]\npicture_size = 640x480  ; small\n");
  const fs::path config = Write(folder / "config" / "opengeom" / "og.ini",
                                "picture_size = 1920x1080\nrenderer=cpu\n\nallow_restart = yes\nwindow_position = 10, 20\n");
  const og::Settings s = og::Settings::Read({here.string(), config.string()});
  EXPECT_EQ(s.picture_size, "640x480");
  EXPECT_EQ(EntryOf(s, "picture_size").source, here.string() + ":3");
  EXPECT_EQ(s.renderer, "cpu");
  EXPECT_EQ(EntryOf(s, "renderer").source, config.string() + ":2");
  EXPECT_TRUE(s.allow_restart);
  EXPECT_EQ(EntryOf(s, "allow_restart").value, "true");
  EXPECT_EQ(s.window_position, "10, 20");
  EXPECT_EQ(EntryOf(s, "output_folder").source, "default");
}

TEST(Settings, AMalformedFileIsOneLineNamingFileLineAndKey) {
  const std::string bad_size = ErrorOf("renderer = gl\npicture_size = 12\n");
  EXPECT_NE(bad_size.find("og.ini:2: key 'picture_size': invalid size '12'"), std::string::npos) << bad_size;
  const std::string bad_bool = ErrorOf("allow_restart = maybe\n");
  EXPECT_NE(bad_bool.find("og.ini:1: key 'allow_restart': write true or false, not 'maybe'"), std::string::npos) << bad_bool;
  const std::string unknown = ErrorOf("\n\npicture_sise = 640x480\n");
  EXPECT_NE(unknown.find("og.ini:3: unknown key 'picture_sise' (known: output_folder,"), std::string::npos) << unknown;
  const std::string twice = ErrorOf("renderer = gl\nrenderer = cpu\n");
  EXPECT_NE(twice.find("og.ini:2: key 'renderer' is set twice (first at "), std::string::npos) << twice;
  EXPECT_NE(ErrorOf("just words\n").find("og.ini:1: 'just words' is not key = value"), std::string::npos);
  EXPECT_NE(ErrorOf("window_position = 3\n").find("og.ini:1: key 'window_position': write X,Y"), std::string::npos);
  EXPECT_NE(ErrorOf("renderer = vulkan\n").find("og.ini:1: key 'renderer': "), std::string::npos);
  for (const std::string& message : {bad_size, bad_bool, unknown, twice}) EXPECT_EQ(message.find('\n'), std::string::npos);
}

// The og program in a folder with an og.ini and a configuration folder of its own.
Result OgIn(const fs::path& folder, const std::string& args) {
  return Shell("cd '" + folder.string() + "' && XDG_CONFIG_HOME='" + (folder / "config").string() + "' '" + OG_EXE +
               "' " + args);
}

TEST(OgConfig, PrintsEachValueAndWhereItCameFrom) {
  const fs::path folder = TempFolder("og_config");
  Write(folder / "og.ini", "renderer = cpu\n");
  Write(folder / "config" / "opengeom" / "og.ini", "picture_size = 320x200\nrenderer = gl\n");
  const Result r = OgIn(folder, "config");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("renderer         = cpu                  # og.ini:1\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("picture_size     = 320x200              # " + (folder / "config/opengeom/og.ini").string() + ":1\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("window_size      = 1200x760             # default\n"), std::string::npos) << r.out;
}

TEST(OgConfig, OutputFolderAndPictureSizeAreTheRenderDefaults) {
  const fs::path folder = TempFolder("og_config_render");
  Write(folder / "og.ini", "output_folder = pictures\npicture_size = 320x200\n");
  const Result r = OgIn(folder, "render circumcircle");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "pictures/circumcircle.png\n");
  const og::Image image = og::ReadPng((folder / "pictures" / "circumcircle.png").string());
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 200);
  // the command line still decides
  const Result given = OgIn(folder, "render circumcircle --size 64x48 --out small.png");
  ASSERT_EQ(given.status, 0) << given.err;
  EXPECT_EQ(og::ReadPng((folder / "small.png").string()).width, 64);
}

TEST(OgConfig, AMalformedFileStopsEveryCommandWithOneLine) {
  const fs::path folder = TempFolder("og_config_bad");
  Write(folder / "config" / "opengeom" / "og.ini", "[window]\nwindow_size = big\n");
  const Result r = OgIn(folder, "list");
  ExpectOneLineError(r, (folder / "config/opengeom/og.ini").string() + ":2: key 'window_size': invalid size 'big'");
}

}  // namespace
