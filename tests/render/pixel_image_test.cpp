// PixelImage in every renderer: a 4 × 3 image of known colours shows those colours at the right
// pixels (OpenGL, Cairo's PNG, and the SVG, PDF and EPS files of both vector backends read back
// by librsvg, poppler and ghostscript), an image made for the output size is exact pixel for
// pixel, the painter's order holds, opacity and transparent pixels blend, and OpenGL keeps the
// texture of pixels it has seen.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../../src/render/gl/image_pipeline.h"
#include "../../src/render/frontend/png_memory.h"
#include "../../src/render/vector/vector_backend.h"
#include "og/core/error.h"
#include "og/render/headless_gl.h"
#include "og/render/image.h"
#include "vector_tools.h"
#include "og/render/vector_writer.h"

namespace og {
namespace {

namespace fs = std::filesystem;
using namespace vector_tools;

// With this window a 320 × 240 picture shows [-160, 160] × [-120, 120]: one unit a pixel, and
// integer coordinates on pixel edges (pixel x covers world [x − 160, x − 159]).
constexpr int kWidth = 320, kHeight = 240;

Frame PixelFrame() {
  Frame frame;
  frame.view.kind = View::TwoD;
  frame.view.window = {-160 / View::kWindowMargin, 160 / View::kWindowMargin, -120 / View::kWindowMargin,
                       120 / View::kWindowMargin};
  frame.background = PureWhite;
  return frame;
}

using Rgb = std::array<int, 3>;

// The test image: 4 columns, 3 rows, row 0 at the top.
const Rgb kColours[3][4] = {{{255, 0, 0}, {0, 160, 0}, {0, 0, 255}, {250, 220, 0}},
                            {{0, 0, 0}, {128, 128, 128}, {0, 200, 220}, {200, 0, 200}},
                            {{120, 60, 10}, {255, 140, 180}, {30, 30, 90}, {170, 255, 120}}};

std::vector<std::uint8_t> TestPixels() {
  std::vector<std::uint8_t> rgba;
  for (const auto& row : kColours)
    for (const Rgb& c : row) rgba.insert(rgba.end(), {static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]),
                                                       static_cast<std::uint8_t>(c[2]), 255});
  return rgba;
}

// The 4 × 3 image on [-80, 80] × [-60, 60]: each pixel 40 × 40 output pixels.
void AddTestImage(Frame& frame) { frame.AddImage(4, 3, TestPixels(), -80, 80, -60, 60); }

// The output pixel at world (x, y) in PixelFrame.
std::array<std::uint8_t, 4> At(const Image& image, Real x, Real y) {
  return image.Pixel(static_cast<int>(std::floor(x + 160)), static_cast<int>(std::floor(120 - y)));
}

::testing::AssertionResult Near(const std::array<std::uint8_t, 4>& p, const Rgb& want, int tolerance) {
  for (int k = 0; k < 3; ++k)
    if (std::abs(p[k] - want[k]) > tolerance)
      return ::testing::AssertionFailure() << "(" << int(p[0]) << ", " << int(p[1]) << ", " << int(p[2]) << ") instead of ("
                                           << want[0] << ", " << want[1] << ", " << want[2] << ")";
  return ::testing::AssertionSuccess();
}

// Every image pixel's colour at five points of its square (centre and near the corners), and
// white just outside the rectangle. librsvg smooths enlarged images whatever image-rendering
// says, so that only the centres are right there (`sharp` false), to the smoothing across half
// an output pixel.
void ExpectTestImage(const Image& image, const std::string& what, bool sharp = true) {
  ASSERT_EQ(image.width, kWidth) << what;
  ASSERT_EQ(image.height, kHeight) << what;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) {
      const Real cx = -80 + 40 * i + 20, cy = 60 - 40 * j - 20;
      for (const auto& [dx, dy] : {std::pair{0.0, 0.0}, {-17.5, -17.5}, {17.5, 17.5}, {-17.5, 17.5}, {17.5, -17.5}})
        if (sharp || dx == 0) {
          EXPECT_TRUE(Near(At(image, cx + dx, cy + dy), kColours[j][i], sharp ? 3 : 6))
              << what << ": pixel (" << i << ", " << j << ") at " << cx + dx << ", " << cy + dy;
        }
    }
  for (const auto& [x, y] : {std::pair{-82.5, 0.0}, {82.5, 0.0}, {0.0, 62.5}, {0.0, -62.5}})
    EXPECT_TRUE(Near(At(image, x, y), {255, 255, 255}, 3)) << what << ": outside at " << x << ", " << y;
}

// ---- files and tools ----

struct Output {
  VectorFormat format;
  vector::VectorBackend backend;
};

std::string Name(const Output& o) {
  return std::string(o.backend == vector::VectorBackend::Direct ? "direct_" : "cairo_") + Extension(o.format);
}

fs::path WriteFile(const Frame& frame, const Output& o, const std::string& name, int width = kWidth,
                   int height = kHeight) {
  const fs::path file = Folder() / (name + "_" + Name(o) + "." + Extension(o.format));
  vector::WriteVectorWith(o.backend, frame, width, height, o.format, file.string());
  return file;
}

class VectorImage : public ::testing::TestWithParam<Output> {
 protected:
  void SetUp() override {
    if (GetParam().format != VectorFormat::CairoPng && !HasTool(Rasteriser(GetParam().format)))
      GTEST_SKIP() << Rasteriser(GetParam().format) << " is not installed";
  }
  Image Picture(const Frame& frame, const std::string& name) {
    return Rasterise(WriteFile(frame, GetParam(), name), GetParam().format);
  }
  bool Sharp() const { return GetParam().format != VectorFormat::Svg; }
};

HeadlessGl& Gl() {
  static HeadlessGl gl(kWidth, kHeight);
  gl.Resize(kWidth, kHeight);
  return gl;
}

// ---- the frame ----

TEST(PixelImage, AddImageChecksTheSizeAndRecordsNothingForNoColor) {
  Frame frame;
  EXPECT_THROW(frame.AddImage(4, 3, std::vector<std::uint8_t>(47), 0, 1, 0, 1), Error);
  EXPECT_THROW(frame.AddImage(0, 3, std::vector<std::uint8_t>(), 0, 1, 0, 1), Error);
  Style none;
  none.color = NoColor;
  frame.AddImage(4, 3, TestPixels(), 0, 1, 0, 1, none);
  EXPECT_EQ(frame.Size(), 0u);
  AddTestImage(frame);
  ASSERT_EQ(frame.Size(), 1u);
  const PixelImage& image = std::get<PixelImage>(frame.items[0]);
  EXPECT_TRUE(image.IsValid());
  EXPECT_TRUE(image.IsOpaque());
  EXPECT_EQ(image.Pixel(3, 2)[0], 170);
  const Frame copy = frame;  // frames share the pixels
  EXPECT_EQ(std::get<PixelImage>(copy.items[0]).rgba.get(), image.rgba.get());
}

// ---- OpenGL ----

TEST(PixelImageGl, ShowsTheColoursAtTheirPixels) {
  Frame frame = PixelFrame();
  AddTestImage(frame);
  ExpectTestImage(Gl().Render(frame), "OpenGL");
}

TEST(PixelImageGl, ImageForTheOutputSizeIsPixelExact) {
  // 64 × 48 pixels of pseudo-random colours on a rectangle of 64 × 48 output pixels.
  std::vector<std::uint8_t> rgba(64 * 48 * 4);
  std::uint32_t state = 12345;
  for (std::size_t i = 0; i < rgba.size(); ++i) {
    state = state * 1664525u + 1013904223u;
    rgba[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>(state >> 24);
  }
  Frame frame = PixelFrame();
  frame.AddImage(64, 48, rgba, -30, 34, -20, 28);  // pixel edges at integers
  const Image image = Gl().Render(frame);
  int wrong = 0;
  for (int j = 0; j < 48; ++j)
    for (int i = 0; i < 64; ++i) {
      const auto p = image.Pixel(130 + i, 92 + j);
      for (int k = 0; k < 3; ++k) wrong += p[k] != rgba[(static_cast<std::size_t>(j) * 64 + i) * 4 + k];
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_TRUE(Near(image.Pixel(129, 100), {255, 255, 255}, 0));
  EXPECT_TRUE(Near(image.Pixel(194, 100), {255, 255, 255}, 0));
}

// A thick blue line drawn before the image lies beneath it, a black one drawn after shows over it.
Frame OrderFrame() {
  Frame frame = PixelFrame();
  Style blue, black;
  blue.color = PureBlue;
  blue.weight = 18;  // 6 px at 240 px high
  black.color = Black;
  black.weight = 18;
  frame.AddSegment(P3d(-100, 40, 0), P3d(100, 40, 0), blue);
  AddTestImage(frame);
  frame.AddSegment(P3d(0, -100, 0), P3d(0, 100, 0), black);
  return frame;
}

void ExpectOrder(const Image& image, const std::string& what, int tolerance = 3) {
  EXPECT_TRUE(Near(At(image, -60, 40), kColours[0][0], tolerance)) << what << ": the earlier line shows over the image";
  EXPECT_TRUE(Near(At(image, 60, 40), kColours[0][3], tolerance)) << what << ": the earlier line shows over the image";
  EXPECT_TRUE(Near(At(image, -95, 40), {0, 0, 255}, tolerance)) << what << ": the earlier line beside the image";
  EXPECT_TRUE(Near(At(image, 0, 40), {0, 0, 0}, tolerance)) << what << ": the later line is hidden";
  EXPECT_TRUE(Near(At(image, 0, -40), {0, 0, 0}, tolerance)) << what << ": the later line is hidden";
  EXPECT_TRUE(Near(At(image, 20, -40), kColours[2][2], tolerance)) << what;
}

TEST(PixelImageGl, KeepsThePaintersOrder) { ExpectOrder(Gl().Render(OrderFrame()), "OpenGL"); }

// Half opacity over a red disc; transparent pixels show the disc, translucent ones blend.
Frame BlendFrame() {
  Frame frame = PixelFrame();
  CircleArc disc;
  disc.center = P2d(0, 0);
  disc.radius = 100;
  disc.filled = true;
  disc.style.color = PureRed;
  frame.Add(disc);
  // Left: opaque blue at opacity ½. Right: blue pixels of alpha 0 and 128 at full opacity.
  frame.AddImage(1, 1, std::vector<std::uint8_t>{0, 0, 255, 255}, -80, -40, -20, 20, Style{Color(0, 0, 0, 0.5f)});
  frame.AddImage(2, 1, std::vector<std::uint8_t>{0, 0, 255, 0, 0, 0, 255, 128}, 0, 80, -20, 20);
  return frame;
}

void ExpectBlend(const Image& image, const std::string& what, int tolerance) {
  EXPECT_TRUE(Near(At(image, -60, 0), {128, 0, 127}, tolerance)) << what << ": opacity ½";
  EXPECT_TRUE(Near(At(image, 20, 0), {255, 0, 0}, tolerance)) << what << ": alpha 0";
  EXPECT_TRUE(Near(At(image, 60, 0), {127, 0, 128}, tolerance)) << what << ": alpha 128";
}

TEST(PixelImageGl, OpacityAndAlphaBlend) { ExpectBlend(Gl().Render(BlendFrame()), "OpenGL", 3); }

TEST(PixelImageGl, ImageInThe3dPlaneZ0) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = P3d(0, 0, 500);
  frame.view.camera.target = P3d(0, 0, 0);
  frame.view.camera.up = V3d(0, 1, 0);
  frame.view.camera.ortho = true;
  frame.view.camera.ortho_height = 240;  // one unit a pixel, as in PixelFrame
  frame.background = PureWhite;
  AddTestImage(frame);
  ExpectTestImage(Gl().Render(frame), "OpenGL 3D");
}

TEST(PixelImageGl, KeepsTexturesOfKnownPixels) {
  Gl().Render(PixelFrame());  // makes the context current
  gl::ImagePipeline pipeline;
  Frame frame = PixelFrame();
  AddTestImage(frame);
  AddTestImage(frame);
  frame.Add(frame.items[0]);  // the first image again: the same pixels
  frontend::FrameBatches batches;
  for (const Primitive& item : frame.items) batches.opaque_images.push_back({&std::get<PixelImage>(item), 0, 0, 1});
  pipeline.Upload(batches);
  EXPECT_EQ(pipeline.LastUploads(), 2);
  pipeline.Upload(batches);
  EXPECT_EQ(pipeline.LastUploads(), 0);
  batches.opaque_images.pop_back();
  batches.opaque_images.pop_back();
  pipeline.Upload(batches);
  EXPECT_EQ(pipeline.LastUploads(), 0);
  batches.opaque_images.pop_back();
  pipeline.Upload(batches);  // nothing left: the textures go
  pipeline.Upload(frontend::FrameBatches());
  batches.opaque_images.push_back({&std::get<PixelImage>(frame.items[1]), 0, 0, 1});
  pipeline.Upload(batches);
  EXPECT_EQ(pipeline.LastUploads(), 1);
}

// ---- vector formats ----

TEST_P(VectorImage, ShowsTheColoursAtTheirPixels) {
  Frame frame = PixelFrame();
  AddTestImage(frame);
  ExpectTestImage(Picture(frame, "colours"), Name(GetParam()), Sharp());
}

TEST_P(VectorImage, KeepsThePaintersOrder) {
  ExpectOrder(Picture(OrderFrame(), "order"), Name(GetParam()), Sharp() ? 3 : 6);
}

TEST_P(VectorImage, OpacityAndAlphaBlend) {
  Frame frame = BlendFrame();
  if (GetParam().format == VectorFormat::Eps && GetParam().backend == vector::VectorBackend::Direct) {
    // PostScript has no transparency: the image is blended with the background (white) instead
    // (Cairo rasterises such parts instead).
    const Image image = Picture(frame, "blend");
    EXPECT_TRUE(Near(At(image, -60, 0), {128, 128, 255}, 4));
    EXPECT_TRUE(Near(At(image, 60, 0), {127, 127, 255}, 4));
    return;
  }
  ExpectBlend(Picture(frame, "blend"), Name(GetParam()), 4);
}

TEST_P(VectorImage, ImageForTheOutputSizeIsPixelExact) {
  std::vector<std::uint8_t> rgba(64 * 48 * 4);
  std::uint32_t state = 777;
  for (std::size_t i = 0; i < rgba.size(); ++i) {
    state = state * 1664525u + 1013904223u;
    rgba[i] = i % 4 == 3 ? 255 : static_cast<std::uint8_t>(state >> 24);
  }
  Frame frame = PixelFrame();
  frame.AddImage(64, 48, rgba, -30, 34, -20, 28);
  const Image image = Picture(frame, "exact");
  int worst = 0, wrong = 0;
  std::string first;
  for (int j = 0; j < 48; ++j)
    for (int i = 0; i < 64; ++i) {
      const auto p = image.Pixel(130 + i, 92 + j);
      int error = 0;
      for (int k = 0; k < 3; ++k) error = std::max(error, std::abs(p[k] - rgba[(static_cast<std::size_t>(j) * 64 + i) * 4 + k]));
      worst = std::max(worst, error);
      if (error > 2 && wrong++ == 0) first = std::to_string(i) + ", " + std::to_string(j);
    }
  EXPECT_LE(worst, 2) << Name(GetParam()) << ": " << wrong << " pixels wrong, the first at " << first;
}

TEST_P(VectorImage, ImageInThe3dPlaneZ0) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = P3d(0, 0, 500);
  frame.view.camera.up = V3d(0, 1, 0);
  frame.view.camera.ortho = true;
  frame.view.camera.ortho_height = 240;
  frame.background = PureWhite;
  AddTestImage(frame);
  ExpectTestImage(Picture(frame, "three_d"), Name(GetParam()) + " 3D", Sharp());
}

INSTANTIATE_TEST_SUITE_P(All, VectorImage,
                         ::testing::Values(Output{VectorFormat::Svg, vector::VectorBackend::Direct},
                                           Output{VectorFormat::Pdf, vector::VectorBackend::Direct},
                                           Output{VectorFormat::Eps, vector::VectorBackend::Direct},
                                           Output{VectorFormat::Svg, vector::VectorBackend::Cairo},
                                           Output{VectorFormat::Pdf, vector::VectorBackend::Cairo},
                                           Output{VectorFormat::Eps, vector::VectorBackend::Cairo},
                                           Output{VectorFormat::CairoPng, vector::VectorBackend::Cairo}),
                         [](const ::testing::TestParamInfo<Output>& info) { return Name(info.param); });

TEST(PixelImageFiles, WriteOnlyTheVisiblePartAndTheirImageOperators) {
  // 2000 × 2000 pixels on [-1000, 1000]²: only about 320 × 240 of them show.
  std::vector<std::uint8_t> rgba(2000u * 2000u * 4u);
  for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<std::uint8_t>(i * 2654435761u >> 13);
  Frame frame = PixelFrame();
  frame.AddImage(2000, 2000, rgba, -1000, 1000, -1000, 1000);
  const std::string svg = Slurp(WriteFile(frame, {VectorFormat::Svg, vector::VectorBackend::Direct}, "big"));
  EXPECT_LT(svg.size(), 2000u * 2000u / 4u);
  EXPECT_NE(svg.find("data:image/png;base64,"), std::string::npos);
  const std::string pdf = Slurp(WriteFile(frame, {VectorFormat::Pdf, vector::VectorBackend::Direct}, "big"));
  EXPECT_NE(pdf.find("/Subtype /Image"), std::string::npos);
  EXPECT_NE(pdf.find("/SMask"), std::string::npos);  // the pixels are translucent
  EXPECT_LT(pdf.size(), 2000u * 2000u / 4u);
  const std::string eps = Slurp(WriteFile(frame, {VectorFormat::Eps, vector::VectorBackend::Direct}, "big"));
  // Compressed (LanguageLevel 3): zlib, then ASCII85 for 7-bit text.
  EXPECT_NE(eps.find("/ASCII85Decode filter /FlateDecode filter >> image"), std::string::npos);
  EXPECT_NE(eps.find("%%LanguageLevel: 3"), std::string::npos);
  EXPECT_LT(eps.size(), 2000u * 2000u / 4u);
}

TEST(PixelImageFiles, MagnifiedImagesArePixelatedInSvg) {
  Frame frame = PixelFrame();
  AddTestImage(frame);
  const std::string svg = Slurp(WriteFile(frame, {VectorFormat::Svg, vector::VectorBackend::Direct}, "pixelated"));
  EXPECT_NE(svg.find("image-rendering:pixelated"), std::string::npos);
  EXPECT_NE(svg.find("<image x=\"80\" y=\"60\" width=\"160\" height=\"120\""), std::string::npos) << svg.substr(0, 600);
}

TEST(PngMemory, EncodesWhatReadPngReadsAndBase64) {
  const std::vector<std::uint8_t> rgba = TestPixels();
  const std::string png = frontend::EncodePng(rgba.data(), 4, 3, frontend::PngChannels::Rgba, 6);
  const fs::path file = Folder() / "memory.png";
  std::ofstream(file, std::ios::binary) << png;
  const Image read = ReadPng(file.string());
  EXPECT_EQ(read.width, 4);
  EXPECT_EQ(read.rgba, rgba);
  EXPECT_FALSE(frontend::PngImageData(png).empty());
  EXPECT_EQ(frontend::Base64("Man"), "TWFu");
  EXPECT_EQ(frontend::Base64("Ma"), "TWE=");
  EXPECT_EQ(frontend::Base64("M"), "TQ==");
  EXPECT_EQ(frontend::Base64(""), "");
}

}  // namespace
}  // namespace og
