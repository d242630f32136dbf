// og render --format mp4|gif and --keys, as a user meets them: the video has the frames and the
// size asked for (read back with ffprobe), a scripted key changes the picture as the scene says,
// and bad input gives one line and no file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "og/render/image.h"
#include "og_command.h"

namespace {

using namespace og::og_command;

// "width,height,frames" of the first video stream, counted by decoding.
std::string Probe(const fs::path& video) {
  const Result r = Shell("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                       "stream=width,height,nb_read_frames -of csv=p=0 '" + video.string() + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  std::string s = r.out;
  while (!s.empty() && (s.back() == '\n' || s.back() == ',')) s.pop_back();
  return s;
}

TEST(OgVideo, Mp4HasTheFramesAndTheSizeAskedFor) {
  const fs::path folder = TempFolder("mp4");
  const fs::path file = folder / "fourbar.mp4";
  const Result r = Og("render fourbar --frames 24 --size 320x180 --format mp4 --out '" + file.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, file.string() + "\n");
  EXPECT_EQ(Probe(file), "320,180,24");
  EXPECT_EQ(r.err, "") << "a progress bar only on a terminal";
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1) << "no temporary file left";
}

TEST(OgVideo, GifHasTheFramesAndTheSizeAskedFor) {
  const fs::path folder = TempFolder("gif");
  const fs::path file = folder / "window.gif";
  const Result r = Og("render window --frames 6 --size 200x120 --format gif --keys 'k k j d f i' --out '" +
                      file.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Slurp(file).substr(0, 6), "GIF89a");
  EXPECT_EQ(Probe(file), "200,120,6");
}

TEST(OgVideo, AVideoWithoutFramesShowsTheScenesRegisteredFrames) {
  const fs::path file = TempFolder("default") / "f.mp4";
  const Result r = Og("render fourbar --size 160x90 --format mp4 --out '" + file.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Probe(file), "160,90,180");  // examples/scenes.txt: fourbar 180
}

TEST(OgVideo, BadInputGivesOneLineAndNoFile) {
  const fs::path folder = TempFolder("bad");
  const std::string out = " --out '" + (folder / "v.mp4").string() + "'";
  ExpectOneLineError(Og("render fourbar --frames 3 --format avi" + out), "unknown format 'avi'");
  ExpectOneLineError(Og("render window --frames 3 --keys 'kk j'" + out), "'kk' is not one key");
  ExpectOneLineError(Og("render window --frames 2 --keys 'k j k' --format mp4" + out), "3 keys but only 2 frames");
  ExpectOneLineError(Og("render window --frames 2 --keys ' '" + out), "no keys given");
  // without ffmpeg on the PATH
  ExpectOneLineError(Shell("PATH=/nonexistent_og_path '" + std::string(OG_EXE) + "' render fourbar --frames 2 --format mp4" + out),
                     "ffmpeg program is not installed");
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST(OgKeys, KeysMoveTheWindowsSlidersAsTheHandbookSays) {
  const fs::path folder = TempFolder("keys");
  auto render = [&](const std::string& keys, const std::string& name) {
    const fs::path file = folder / name;
    const Result r = Og("render window --frame 5 --size 640x360 --out '" + file.string() + "'" +
                        (keys.empty() ? "" : " --keys '" + keys + "'"));
    EXPECT_EQ(r.status, 0) << r.err;
    return og::ReadPng(file.string());
  };
  const og::Image still = render("", "still.png"), up = render("k k k k", "up.png"),
                  dots = render(". . . .", "dots.png"), steps = render("i u e r", "steps.png");
  EXPECT_GT(og::CompareImages(still, up).fraction_over, 0.001) << "k moves B: the picture changes";
  EXPECT_EQ(og::CompareImages(still, dots).max, 0) << "'.' presses no key";
  // i u e r only change the steps: the mechanism stands still, only the printed step changes back
  EXPECT_EQ(og::CompareImages(still, steps).max, 0);
  // og frame takes the keys too: B's mark is a red disc of radius 0.2, lifted from 5.5 by 4 × 0.1
  const Result json = Og("frame window --frame 5 --keys 'k k k k' --json");
  ASSERT_EQ(json.status, 0) << json.err;
  int found = 0;
  const nlohmann::json parsed = nlohmann::json::parse(json.out);
  for (const auto& item : parsed["items"])
    if (item["type"] == "arc" && item["radius"] == 0.2 && item["center"][0] == 0.0 && item["center"][1] > 4) {
      EXPECT_NEAR(item["center"][1].get<double>(), 5.9, 1e-12);
      ++found;
    }
  EXPECT_EQ(found, 1);
}

TEST(OgSeed, TheSameSeedGivesTheSameChaseAndAnotherSeedAnother) {
  const fs::path folder = TempFolder("seed");
  auto render = [&](int seed, const std::string& name) {
    const fs::path file = folder / name;
    const Result r = Og("render comets_fate --frame 120 --size 320x180 --seed " + std::to_string(seed) + " --out '" +
                        file.string() + "'");
    EXPECT_EQ(r.status, 0) << r.err;
    return og::ReadPng(file.string());
  };
  const og::Image a = render(3, "a.png"), b = render(3, "b.png"), c = render(4, "c.png");
  EXPECT_EQ(og::CompareImages(a, b).max, 0);
  EXPECT_GT(og::CompareImages(a, c).fraction_over, 0.0005);
}

}  // namespace
