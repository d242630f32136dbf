// The og program as a user meets it: its output, its files and its errors.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "og/app/command_line.h"
#include "og/render/image.h"
#include "og_command.h"

namespace {

using namespace og::og_command;

int Lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

TEST(OgList, NamesTheFirstScenes) {
  const Result r = Og("list");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"circumcircle\n", "circumference\n", "minimal2d\n", "minimal3d\n"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
}

TEST(OgFrame, ShowsBothPrintedAngles) {
  const Result r = Og("frame circumference --frame 1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"text\": \"γ=65.772\""), std::string::npos);
  EXPECT_NE(r.out.find("\"text\": \"180 -γ=114.228\""), std::string::npos);
  EXPECT_NE(r.out.find("\"kind\": \"2D\""), std::string::npos);
}

// Scenes that advance a PulsingReal in Draw, as the handbook's listings do, and the two that show
// another model after a restart: `og render --frame K` is frame K of `og render --frames K`, which
// draws every frame in turn, and frames 1, 2 and 50 differ.
TEST(OgRender, FrameKIsTheKthFrameOfARunThroughAllFrames) {
  const fs::path folder = TempFolder("frame_k");
  for (const std::string scene : {"pencil_of_circles", "confocal_conics", "cassini", "manipulate_camera1",
                                  "manipulate_camera2"}) {
    const int k = 50;
    const Result all = Og("render " + scene + " --frames " + std::to_string(k) + " --format svg --size 320x240 --out '" +
                          (folder / scene).string() + "'");
    ASSERT_EQ(all.status, 0) << all.err;
    std::string frames[3];
    int i = 0;
    for (const int j : {1, 2, k}) {
      const fs::path one = folder / (scene + "_" + std::to_string(j) + ".svg");
      const Result r = Og("render " + scene + " --frame " + std::to_string(j) + " --format svg --size 320x240 --out '" +
                          one.string() + "'");
      ASSERT_EQ(r.status, 0) << r.err;
      frames[i++] = Slurp(one);
    }
    char name[64];
    std::snprintf(name, sizeof name, "%s_%04d.svg", scene.c_str(), k);
    EXPECT_EQ(frames[2], Slurp(folder / scene / name)) << scene << ": --frame " << k;
    EXPECT_NE(frames[0], frames[1]) << scene << ": frames 1 and 2";
    EXPECT_NE(frames[1], frames[2]) << scene << ": frames 2 and " << k;
  }
  for (const std::string scene : {"pencil_of_circles", "cassini"}) {
    const Result a = Og("frame " + scene + " --frame 2 --json"), b = Og("frame " + scene + " --frame 100 --json");
    ASSERT_EQ(a.status, 0) << a.err;
    EXPECT_NE(a.out, b.out) << scene;
  }
}

// A pixel fractal is computed at the size its frame is drawn for, and says so.
TEST(OgFrame, PixelFractalIsComputedAtTheSizeAskedFor) {
  for (const char* size : {"800x600", "1600x1200"}) {
    const Result r = Og(std::string("frame cubic_newton_fractal --json --size ") + size);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string w = std::string(size).substr(0, std::string(size).find('x'));
    const std::string h = std::string(size).substr(w.size() + 1);
    EXPECT_NE(r.out.find("\"width\": " + w + "\n"), std::string::npos) << size;  // the image's pixels
    EXPECT_NE(r.out.find("\"height\": " + h + ",\n"), std::string::npos) << size;
    EXPECT_NE(r.out.find(w + " × " + h + " start values"), std::string::npos) << size;
  }
}

TEST(OgRender, WritesNumberedFramesIntoAFolder) {
  const fs::path folder = TempFolder("frames");
  const Result r = Og("render circumference --frames 3 --size 320x200 --out '" + folder.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Lines(r.out), 3);
  for (const char* name : {"circumference_0001.png", "circumference_0002.png", "circumference_0003.png"}) {
    const std::string png = Slurp(folder / name);
    ASSERT_GT(png.size(), 100u) << name;
    EXPECT_EQ(png.substr(1, 3), "PNG") << name;
  }
  EXPECT_EQ(r.err, "") << "no progress bar into a file";
  EXPECT_NE(Slurp(folder / "circumference_0001.png"), Slurp(folder / "circumference_0003.png"));  // C moved
}

// The progress bar is for a terminal (here the pseudo-terminal of script(1)).
TEST(OgRender, ShowsProgressOnATerminal) {
  const fs::path folder = TempFolder("progress");
  const Result r = Shell("script -qec \"'" + std::string(OG_EXE) + "' render circumference --frames 3 --size 160x100 --out '" +
                         folder.string() + "'\" /dev/null");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("3/3"), std::string::npos) << r.out;
}

TEST(OgRender, WritesEachVectorFormat) {
  const fs::path folder = TempFolder("vector");
  for (const char* format : {"svg", "pdf", "eps"}) {
    const fs::path file = folder / (std::string("c.") + format);
    const Result r = Og(std::string("render circumcircle --format ") + format + " --out '" + file.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, file.string() + "\n");
    const std::string text = Slurp(file);
    const std::string head = std::string(format) == "svg" ? "<?xml" : std::string(format) == "pdf" ? "%PDF-" : "%!PS-Adobe";
    EXPECT_EQ(text.rfind(head, 0), 0u) << format;
  }
}

// Both pixel renderers make the same picture of a 3D scene (OpenGL on llvmpipe, and the CPU
// rasteriser that `auto` picks for it), written as opaque RGB.
TEST(OgRender, GlAndCpuRenderersAgree) {
  const fs::path folder = TempFolder("renderers");
  og::Image images[2];
  int i = 0;
  for (const char* renderer : {"gl", "cpu"}) {
    const fs::path file = folder / (std::string(renderer) + ".png");
    const Result r = Og(std::string("render torus_as_locus2 --size 400x300 --renderer ") + renderer + " --out '" +
                        file.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(Slurp(file)[25], 2) << "PNG colour type RGB";
    images[i++] = og::ReadPng(file.string());
  }
  const og::ImageDifference d = og::CompareImages(images[0], images[1]);
  EXPECT_LT(d.mean, 0.5);
  EXPECT_LT(d.fraction_over, 0.001);
}

TEST(OgRender, BadInputGivesOneLineAndNoFile) {
  const fs::path folder = TempFolder("bad");
  ExpectOneLineError(Og("render no_such_scene"), "unknown scene 'no_such_scene'");
  ExpectOneLineError(Og("render circumcircle --size 0x0 --out '" + (folder / "a.png").string() + "'"), "invalid size '0x0'");
  ExpectOneLineError(Og("render circumcircle --size big --out '" + (folder / "a.png").string() + "'"), "invalid size 'big'");
  ExpectOneLineError(Og("render circumcircle --format bmp --out '" + (folder / "a.bmp").string() + "'"), "unknown format 'bmp'");
  ExpectOneLineError(Og("render circumcircle --renderer vulkan --out '" + (folder / "a.png").string() + "'"),
                     "unknown renderer 'vulkan'");
  ExpectOneLineError(Og("render circumcircle --out /nonexistent_og_dir/a.png"), "/nonexistent_og_dir");
  ExpectOneLineError(Og("render missing_file.cpp"), "cannot read missing_file.cpp");
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST(OgRun, DegenerateConstructionIsReportedWithTheSceneName) {
  const fs::path folder = TempFolder("collinear");
  std::ofstream(folder / "collinear.cpp") << R"(#include "opengeom.h"
#include "defaults2d.h"
P2d A, B, C;
Circ2d K;
void Scene::Init( ) { A( -4, 0 ); B( 0, 0 ); C( 4, 0 ); K.Def( Black, A, B, C ); }
void Scene::Draw( ) { K.Draw( THIN ); }
)";
  const fs::path png = folder / "collinear.png";
  ExpectOneLineError(Og("run '" + (folder / "collinear.cpp").string() + "' --render --out '" + png.string() + "'"),
                     "collinear.cpp: Scene::Init in frame 1: Circ2d::Def: the three points are collinear");
  EXPECT_FALSE(fs::exists(png));
}

TEST(OgRun, CompilerErrorsAreOneLine) {
  const fs::path folder = TempFolder("broken");
  std::ofstream(folder / "broken.cpp") << "#include \"opengeom.h\"\nvoid Scene::Init( ) { Undefined( ); }\n";
  ExpectOneLineError(Og("run '" + (folder / "broken.cpp").string() + "' --render"), "cannot compile");
}

TEST(OgNew, TemplatesRenderWithOgRun) {
  const fs::path folder = TempFolder("new");
  for (const char* kind : {"2d", "3d", "koch", "lsystem"}) {
    const std::string name = std::string("my_") + kind;
    Result r = Og("new " + name + " --" + kind + " --out '" + folder.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    const fs::path file = folder / (name + ".cpp");
    ASSERT_TRUE(fs::exists(file));
    ExpectOneLineError(Og("new " + name + " --" + kind + " --out '" + folder.string() + "'"), "exists already");
    const fs::path png = folder / (name + ".png");
    r = Og("run '" + file.string() + "' --render --size 320x200 --out '" + png.string() + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_GT(fs::file_size(png), 100u);
  }
  const Result json = Og("frame '" + (folder / "my_2d.cpp").string() + "' --frame 3 --json");
  ASSERT_EQ(json.status, 0) << json.err;
  EXPECT_NE(json.out.find("\"text\": \"frame 3\""), std::string::npos);
  // The Koch template: p(n) = 4 p(n-1) - 3 points from the 2-point initiator (steps 0..3: 2, 5, 17, 65).
  const Result koch = Og("frame '" + (folder / "my_koch.cpp").string() + "' --frame 4 --json");
  ASSERT_EQ(koch.status, 0) << koch.err;
  EXPECT_NE(koch.out.find("\"text\": \"step 3: 65 points\""), std::string::npos) << koch.out.substr(0, 400);
  // The plant X -> F+[[X]-X]-F[-FX]+X, F -> FF: 1, 18, 89 symbols.
  const Result plant = Og("frame '" + (folder / "my_lsystem.cpp").string() + "' --frame 3 --json");
  ASSERT_EQ(plant.status, 0) << plant.err;
  EXPECT_NE(plant.out.find("\"text\": \"generation 2: 89 symbols\""), std::string::npos);
}

}  // namespace

// Every mistake in the arguments: one line in plain words, status 2, and no file.
namespace usage {

void ExpectUsageError(const std::string& args, const std::string& needle) {
  SCOPED_TRACE("og " + args);
  const Result r = Og(args);
  ExpectOneLineError(r, needle);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(OgUsage, NumbersOutOfRangeOrMalformedSayTheRule) {
  const fs::path folder = TempFolder("usage");
  const std::string out = " --out '" + (folder / "a.png").string() + "'";
  const std::string rule = "--frame must be a whole number from 1 to 2147483647, not ";
  ExpectUsageError("render circumcircle --frame 0" + out, rule + "'0'");
  ExpectUsageError("render circumcircle --frame 99999999999" + out, rule + "'99999999999'");
  ExpectUsageError("render circumcircle --frame 1.5" + out, rule + "'1.5'");
  ExpectUsageError("render circumcircle --frame -3" + out, rule + "'-3'");
  ExpectUsageError("render circumcircle --frame abc" + out, rule + "'abc'");
  ExpectUsageError("frame circumcircle --frame 0 --json", rule + "'0'");
  ExpectUsageError("render circumcircle --frames 0" + out, "--frames must be a whole number from 1");
  ExpectUsageError("render circumcircle --fps 241" + out, "--fps must be a whole number from 1 to 240, not '241'");
  ExpectUsageError("render circumcircle --seed -1" + out, "--seed must be a whole number from 0");
  ExpectUsageError("render circumcircle --seed 18446744073709551616" + out, "--seed must be a whole number from 0");
  ExpectUsageError("render circumcircle --size 0x0" + out, "invalid size '0x0'");
  ExpectUsageError("render circumcircle --size 1280x720x3" + out, "invalid size '1280x720x3'");
  ExpectUsageError("render circumcircle --format bmp" + out, "unknown format 'bmp'");
  ExpectUsageError("render circumcircle --renderer vulkan" + out, "unknown renderer 'vulkan'");
  ExpectUsageError("render circumcircle --keys 'k kk'" + out, "invalid --keys 'k kk'");
  ExpectUsageError("render circumcircle --timeout -1" + out, "--timeout must be a number of seconds from 0");
  ExpectUsageError("render circumcircle --timeout nan" + out, "--timeout must be a number of seconds from 0");
  ExpectUsageError("render circumcircle --memory 1K" + out, "--memory must be at least 64M");
  ExpectUsageError("render circumcircle --memory lots" + out, "--memory must be a size such as 512M or 4G");
  ExpectUsageError("gallery --size 7" " --out '" + folder.string() + "'", "invalid size '7'");
  ExpectUsageError("new 'no good' --out '" + folder.string() + "'", "invalid scene name 'no good'");
  ExpectUsageError("new " + std::string(101, 'a') + " --out '" + folder.string() + "'", "invalid scene name");
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST(OgUsage, UnknownOrMissingPiecesAreNamed) {
  ExpectUsageError("", "no command given");
  ExpectUsageError("bogus", "unknown command 'bogus'");
  ExpectUsageError("--bogus", "unknown option --bogus");
  ExpectUsageError("render", "og render needs a SCENE");
  ExpectUsageError("new", "og new needs a NAME");
  ExpectUsageError("render circumcircle --bogus", "unknown option --bogus for og render");
  ExpectUsageError("render circumcircle extra", "unexpected argument 'extra' for og render");
  ExpectUsageError("render circumcircle --frame", "--frame needs a value");
  ExpectUsageError("render circumcircle --frame 2 --frames 3", "cannot be given together");
  ExpectUsageError("new a --2d --3d", "cannot be given together");
}

// The options of a command's help: the lines that start with "--" after "Options:".
std::vector<std::string> OptionLines(const std::string& help) {
  std::vector<std::string> lines;
  std::istringstream in(help.substr(help.find("Options:")));
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t at = line.find_first_not_of(' ');
    if (at != std::string::npos && line.compare(at, 2, "--") == 0) lines.push_back(line.substr(at));
  }
  return lines;
}

TEST(OgUsage, HelpListsEveryOptionWithItsDefault) {
  const Result all = Og("--help");
  ASSERT_EQ(all.status, 0) << all.err;
  for (const char* command : {"list", "render", "frame", "new", "run", "gallery"}) {
    EXPECT_NE(all.out.find(std::string("\n") + command), std::string::npos) << command;
    const Result r = Og(std::string(command) + " --help");
    ASSERT_EQ(r.status, 0) << command << r.err;
    const std::vector<std::string> options = OptionLines(r.out);
    EXPECT_FALSE(options.empty()) << command;
    for (const std::string& line : options) {
      EXPECT_NE(all.out.find(line), std::string::npos) << "og --help shows " << command << ": " << line;
      // An option with a value states its default; a flag (no value after its name) is off unless given.
      const std::string name = line.substr(0, line.find(' '));
      const bool takes_value = line.size() > name.size() + 1 && std::isupper(static_cast<unsigned char>(line[name.size() + 1]));
      if (takes_value) {
        EXPECT_NE(line.find("(default: "), std::string::npos) << command << ": " << line;
      }
    }
  }
  EXPECT_EQ(all.out.rfind("opengeom: ", 0), 0u);
  EXPECT_NE(all.out.find("Usage: og "), std::string::npos);
  const Result render = Og("render --help");
  for (const char* text : {"--frame K", "(default: 1)", "--size WxH", "(default: 1280x720)", "--format FORMAT",
                           "(default: png)", "--timeout SECONDS", "(default: 10)", "--memory SIZE", "--renderer NAME",
                           "(default: auto)", "--fps F", "(default: 30)"})
    EXPECT_NE(render.out.find(text), std::string::npos) << text << "\n" << render.out;
}

TEST(OgUsage, CheckCommandLineSaysWhatRunCommandLinePrints) {
  EXPECT_EQ(og::CheckCommandLine({"render", "circumcircle", "--frame", "3"}), "");
  EXPECT_EQ(og::CheckCommandLine({"render", "--help"}), "");
  EXPECT_EQ(og::CheckCommandLine({"render", "circumcircle", "--frame", "0"}),
            "--frame must be a whole number from 1 to 2147483647, not '0'");
}

}  // namespace usage
