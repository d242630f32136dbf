// The og program as a user meets it: its output, its files and its errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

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
  EXPECT_NE(r.err.find("3/3"), std::string::npos);  // the progress bar
  EXPECT_NE(Slurp(folder / "circumference_0001.png"), Slurp(folder / "circumference_0003.png"));  // C moved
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
                     "collinear: Circ2d::Def: the three points are collinear");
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
