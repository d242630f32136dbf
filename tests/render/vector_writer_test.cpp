// WriteVector: SVG, PDF, EPS (the direct writers) and Cairo's PNG of a hand-made frame, checked in
// the files' text and in pictures rasterised by independent programs (librsvg, poppler,
// ghostscript). vector_backends_test.cpp compares the direct writers with Cairo's.
#include "og/render/vector_writer.h"

#include <cairo/cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "og/core/error.h"

#include "vector_tools.h"

namespace og {
namespace {

using namespace vector_tools;

namespace fs = std::filesystem;

constexpr int kWidth = 960, kHeight = 640;  // 40 pixels a unit for the window below
constexpr double kCircleRadius = 5, kDiscRadius = 1.5;
const P2d kDiscCenter{8, 4};
const char* const kLabel = "\xCE\xB3=65.772";  // γ=65.772

// ---- the frame -------------------------------------------------------------------------------

View TestView() {
  View view;
  view.window = {-12, 12, -8, 8};
  return view;
}

Polyline Segment(const P3d& a, const P3d& b, const Color& color) {
  Polyline line;
  line.points = {a, b};
  line.style.color = color;
  line.style.weight = 2;
  return line;
}

CircleArc Circle(const P2d& center, Real radius, bool filled, const Color& color) {
  CircleArc arc;
  arc.center = center;
  arc.radius = radius;
  arc.filled = filled;
  arc.style.color = color;
  arc.style.weight = 2;
  return arc;
}

Text Label(const P3d& position, const std::string& s, TextAlign align = TextAlign::Left) {
  Text text;
  text.position = position;
  text.text = s;
  text.size = 24;
  text.align = align;
  return text;
}

// A black circle about the origin, a green triangle of three polylines, a red disc and a label.
Frame TestFrame() {
  Frame frame;
  frame.view = TestView();
  frame.Add(Circle({0, 0}, kCircleRadius, false, Black));
  const P3d a(-4, -3, 0), b(4, -2, 0), c(1, 4, 0);
  frame.Add(Segment(a, b, Green));
  frame.Add(Segment(b, c, Green));
  frame.Add(Segment(c, a, Green));
  frame.Add(Circle(kDiscCenter, kDiscRadius, true, Red));
  frame.Add(Label({-3, 6, 0}, kLabel));
  return frame;
}

P3d Pixel(const P2d& world) { return TestView().ToPixel(world, kWidth, kHeight); }

// ---- files and tools -------------------------------------------------------------------------

fs::path Write(const Frame& frame, VectorFormat format, const std::string& name) {
  const fs::path path = Folder() / name;
  WriteVector(frame, kWidth, kHeight, format, path.string());
  return path;
}

// ---- reading pictures with Cairo ---------------------------------------------------------------

struct Rgb {
  int r, g, b;
  int Sum() const { return r + g + b; }
};

class Picture {
 public:
  explicit Picture(const fs::path& png)
      : surface_(cairo_image_surface_create_from_png(png.c_str()), &cairo_surface_destroy) {}

  bool Ok() const { return cairo_surface_status(surface_.get()) == CAIRO_STATUS_SUCCESS; }
  int Width() const { return cairo_image_surface_get_width(surface_.get()); }
  int Height() const { return cairo_image_surface_get_height(surface_.get()); }

  // The pixel composited over white (Cairo stores premultiplied native-endian ARGB).
  Rgb At(int x, int y) const {
    const unsigned char* data = cairo_image_surface_get_data(surface_.get());
    const int stride = cairo_image_surface_get_stride(surface_.get());
    const std::uint32_t p = *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x);
    const bool has_alpha = cairo_image_surface_get_format(surface_.get()) == CAIRO_FORMAT_ARGB32;
    const int a = has_alpha ? static_cast<int>(p >> 24) : 255;
    const auto over_white = [a](int premultiplied) { return premultiplied + (255 - a); };
    return {over_white((p >> 16) & 255), over_white((p >> 8) & 255), over_white(p & 255)};
  }

  // The darkest pixel within `reach` pixels of (x, y).
  Rgb DarkestNear(double x, double y, int reach = 2) const {
    Rgb best{255, 255, 255};
    for (int dy = -reach; dy <= reach; ++dy)
      for (int dx = -reach; dx <= reach; ++dx) {
        const int px = static_cast<int>(std::floor(x)) + dx, py = static_cast<int>(std::floor(y)) + dy;
        if (px < 0 || py < 0 || px >= Width() || py >= Height()) continue;
        const Rgb c = At(px, py);
        if (c.Sum() < best.Sum()) best = c;
      }
    return best;
  }

 private:
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface_;
};

// The circle is dark, the disc red, a far corner white.
void ExpectTestPicture(const fs::path& png, const std::string& what) {
  const Picture picture(png);
  ASSERT_TRUE(picture.Ok()) << what << ": cannot read " << png;
  ASSERT_EQ(picture.Width(), kWidth) << what;
  ASSERT_EQ(picture.Height(), kHeight) << what;
  for (double degrees : {45.0, 135.0, 200.0, 300.0}) {
    const P3d p = Pixel({kCircleRadius * std::cos(Arc(degrees)), kCircleRadius * std::sin(Arc(degrees))});
    EXPECT_LT(picture.DarkestNear(p.x, p.y).Sum(), 3 * 100) << what << ": circle at " << degrees << "°";
  }
  const P3d disc = Pixel(kDiscCenter);
  const Rgb red = picture.At(static_cast<int>(disc.x), static_cast<int>(disc.y));
  EXPECT_GT(red.r, 180) << what << ": disc centre";
  EXPECT_LT(red.g, 60) << what << ": disc centre";
  EXPECT_LT(red.b, 60) << what << ": disc centre";
  const P3d far = Pixel({-11, -7});
  EXPECT_GT(picture.At(static_cast<int>(far.x), static_cast<int>(far.y)).Sum(), 3 * 245) << what << ": empty corner";
}

// ---- reading SVG -------------------------------------------------------------------------------

// Whether every element opened is closed in order (the SVG is well-formed as far as tags go).
bool TagsBalance(const std::string& xml) {
  std::vector<std::string> open;
  const std::regex tag(R"(<(/?)([A-Za-z_][\w:.-]*)[^>]*?(/?)>)");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), tag); it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[2];
    if ((*it)[1] == "/") {
      if (open.empty() || open.back() != name) return false;
      open.pop_back();
    } else if ((*it)[3] != "/") {
      open.push_back(name);
    }
  }
  return open.empty();
}

struct Box {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  void Add(double x, double y) {
    x0 = std::min(x0, x); y0 = std::min(y0, y);
    x1 = std::max(x1, x); y1 = std::max(y1, y);
  }
};

// The bounding box of the curve an SVG path's data describes (M, L, A, Z as the writer writes
// them, without spaces after the command letters). Arcs add their end points, which for the
// quarter arcs of a circle are its extreme points.
Box PathBox(const std::string& d) {
  Box box;
  std::string spaced;  // "M1 2L3 4" → "M 1 2 L 3 4"
  for (char c : d) {
    const bool letter = std::isalpha(static_cast<unsigned char>(c));
    if (letter) spaced += ' ';
    spaced += c;
    if (letter) spaced += ' ';
  }
  std::istringstream in(spaced);
  std::string token;
  char command = 0;
  std::vector<double> numbers;
  while (in >> token) {
    if (std::isalpha(static_cast<unsigned char>(token[0]))) {
      command = token[0];
      numbers.clear();
      continue;
    }
    numbers.push_back(std::stod(token));
    if ((command == 'M' || command == 'L') && numbers.size() == 2) {
      box.Add(numbers[0], numbers[1]);
      numbers.clear();
    } else if (command == 'A' && numbers.size() == 7) {
      box.Add(numbers[5], numbers[6]);
      numbers.clear();
    }
  }
  return box;
}

struct SvgPath {
  std::string d, stroke, fill;
  bool transformed;
};

std::string Attribute(const std::string& attributes, const std::string& name) {
  const std::regex pattern("(^|\\s)" + name + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(attributes, m, pattern) ? m[2].str() : "";
}

std::vector<SvgPath> Paths(const std::string& svg) {
  std::vector<SvgPath> paths;
  const std::regex path(R"(<path\b([^>]*)/>)");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path); it != std::sregex_iterator(); ++it) {
    const std::string attributes = (*it)[1];
    paths.push_back({Attribute(attributes, "d"), Attribute(attributes, "stroke"), Attribute(attributes, "fill"),
                     attributes.find("transform") != std::string::npos});
  }
  return paths;
}

// The number of times `part` occurs in `text`.
std::size_t Count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// ---- SVG ---------------------------------------------------------------------------------------

TEST(VectorWriter, SvgIsWellFormedAndSizedInPixels) {
  const std::string svg = Slurp(Write(TestFrame(), VectorFormat::Svg, "frame.svg"));
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(svg.find("width=\"960\" height=\"640\" viewBox=\"0 0 960 640\""), std::string::npos);
  EXPECT_NE(svg.find("<rect width=\"960\" height=\"640\" fill=\"#ffffff\"/>"), std::string::npos) << "the background";
  EXPECT_TRUE(TagsBalance(svg));
}

TEST(VectorWriter, SvgCircleIsATrueArcThroughItsPixelExtent) {
  const std::string svg = Slurp(Write(TestFrame(), VectorFormat::Svg, "circle.svg"));
  const P3d center = Pixel({0, 0});
  const double r = kCircleRadius * TestView().PixelsPerUnit(kWidth, kHeight);
  int circles = 0;
  for (const SvgPath& path : Paths(svg)) {
    if (path.stroke != Black.Hex()) continue;
    ++circles;
    EXPECT_FALSE(path.transformed);
    EXPECT_EQ(path.fill, "none");
    // Four quarter arcs of the circle's radius, then closed.
    const std::regex arc(R"(A([\d.]+) ([\d.]+) 0 0 1 )");
    int arcs = 0;
    for (auto it = std::sregex_iterator(path.d.begin(), path.d.end(), arc); it != std::sregex_iterator(); ++it, ++arcs) {
      EXPECT_NEAR(std::stod((*it)[1]), r, 0.006);
      EXPECT_NEAR(std::stod((*it)[2]), r, 0.006);
    }
    EXPECT_EQ(arcs, 4) << path.d;
    EXPECT_EQ(path.d.back(), 'Z');
    const Box box = PathBox(path.d);
    EXPECT_NEAR(box.x0, center.x - r, 0.006);
    EXPECT_NEAR(box.x1, center.x + r, 0.006);
    EXPECT_NEAR(box.y0, center.y - r, 0.006);
    EXPECT_NEAR(box.y1, center.y + r, 0.006);
  }
  EXPECT_EQ(circles, 1);
}

TEST(VectorWriter, SvgHasTheColoursAndRoundLines) {
  const std::string svg = Slurp(Write(TestFrame(), VectorFormat::Svg, "colours.svg"));
  EXPECT_EQ(Red.Hex(), "#d91a1a");
  EXPECT_NE(svg.find("stroke=\"" + Green.Hex() + "\""), std::string::npos) << Green.Hex();
  EXPECT_NE(svg.find("fill=\"" + Red.Hex() + "\""), std::string::npos) << Red.Hex();
  EXPECT_NE(svg.find("<g stroke-linecap=\"round\" stroke-linejoin=\"round\""), std::string::npos);
  // Lines are 2 reference pixels: 2 × 640 / 720 pixels.
  EXPECT_NE(svg.find("stroke-width=\"1.778\""), std::string::npos);
}

// The triangle's sides are three items that meet at the corners, where each blends its round
// cap over the other's (as in the PNG): three paths, which together span the triangle.
TEST(VectorWriter, SvgTriangleSidesMeetingAtCornersAreSeparatePaths) {
  const std::string svg = Slurp(Write(TestFrame(), VectorFormat::Svg, "triangle.svg"));
  int green = 0;
  Box all{1e9, 1e9, -1e9, -1e9};
  for (const SvgPath& path : Paths(svg))
    if (path.stroke == Green.Hex()) {
      ++green;
      const Box box = PathBox(path.d);
      all = {std::min(all.x0, box.x0), std::min(all.y0, box.y0), std::max(all.x1, box.x1), std::max(all.y1, box.y1)};
    }
  EXPECT_EQ(green, 3);
  // A(-4,-3), B(4,-2), C(1,4)
  EXPECT_NEAR(all.x0, Pixel({-4, 0}).x, 1e-2);
  EXPECT_NEAR(all.x1, Pixel({4, 0}).x, 1e-2);
  EXPECT_NEAR(all.y0, Pixel({0, 4}).y, 1e-2);
  EXPECT_NEAR(all.y1, Pixel({0, -3}).y, 1e-2);
}

// Items apart on screen share one path.
TEST(VectorWriter, SvgItemsApartShareOnePath) {
  Frame frame = TestFrame();
  frame.items.clear();
  for (int k = 0; k < 5; ++k) frame.Add(Segment({-10 + 4.0 * k, -5, 0}, {-9 + 4.0 * k, 5, 0}, Blue));
  const std::string svg = Slurp(Write(frame, VectorFormat::Svg, "apart.svg"));
  int blue = 0;
  for (const SvgPath& path : Paths(svg)) blue += path.stroke == Blue.Hex();
  EXPECT_EQ(blue, 1);
}

TEST(VectorWriter, SvgLabelIsTextInDejaVuSans) {
  const std::string svg = Slurp(Write(TestFrame(), VectorFormat::Svg, "text.svg"));
  EXPECT_NE(svg.find("font-family=\"DejaVu Sans\""), std::string::npos);
  const P3d anchor = Pixel({-3, 6});
  const std::regex text(R"re(<text x="([\d.]+)" y="([\d.]+)" font-size="([\d.]+)" fill="#000000">([^<]*)</text>)re");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, text)) << svg;
  EXPECT_NEAR(std::stod(m[1]), anchor.x, 0.006);
  EXPECT_NEAR(std::stod(m[2]), anchor.y, 0.006);
  EXPECT_NEAR(std::stod(m[3]), 24.0 * kHeight / 720, 0.006);  // reference pixels → pixels
  EXPECT_EQ(m[4].str(), kLabel);
  EXPECT_EQ(Count(svg, "<text"), 1u);
}

TEST(VectorWriter, SvgRasterisedByLibrsvg) {
  if (!HasTool("rsvg-convert")) GTEST_SKIP() << "rsvg-convert is not installed";
  const fs::path svg = Write(TestFrame(), VectorFormat::Svg, "raster.svg");
  const fs::path png = Folder() / "raster_svg.png";
  ASSERT_EQ(RunTool("rsvg-convert -o '" + png.string() + "' '" + svg.string() + "'"), 0);
  ExpectTestPicture(png, "svg");
}

// ---- PDF ---------------------------------------------------------------------------------------

TEST(VectorWriter, PdfIsReadByPoppler) {
  const fs::path pdf = Write(TestFrame(), VectorFormat::Pdf, "frame.pdf");
  EXPECT_EQ(Slurp(pdf).rfind("%PDF-", 0), 0u);
  if (!HasTool("pdftotext")) GTEST_SKIP() << "pdftotext is not installed";
  const fs::path txt = Folder() / "frame.txt";
  ASSERT_EQ(RunTool("pdftotext -enc UTF-8 '" + pdf.string() + "' '" + txt.string() + "'"), 0);
  EXPECT_NE(Slurp(txt).find(kLabel), std::string::npos) << Slurp(txt);
}

TEST(VectorWriter, PdfRasterisedByPoppler) {
  if (!HasTool("pdftoppm")) GTEST_SKIP() << "pdftoppm is not installed";
  const fs::path pdf = Write(TestFrame(), VectorFormat::Pdf, "raster.pdf");
  const fs::path stem = Folder() / "raster_pdf";
  ASSERT_EQ(RunTool("pdftoppm -png -r 72 -singlefile '" + pdf.string() + "' '" + stem.string() + "'"), 0);
  ExpectTestPicture(stem.string() + ".png", "pdf");
}

// ---- EPS ---------------------------------------------------------------------------------------

TEST(VectorWriter, EpsHasTheHeaderAndTheBoundingBox) {
  const std::string eps = Slurp(Write(TestFrame(), VectorFormat::Eps, "frame.eps"));
  EXPECT_EQ(eps.rfind("%!PS-Adobe-3.0 EPSF-3.0", 0), 0u);
  EXPECT_NE(eps.find("%%BoundingBox: 0 0 960 640\n"), std::string::npos);
}

TEST(VectorWriter, EpsRasterisedByGhostscript) {
  if (!HasTool("gs")) GTEST_SKIP() << "ghostscript is not installed";
  const fs::path eps = Write(TestFrame(), VectorFormat::Eps, "raster.eps");
  const fs::path png = Folder() / "raster_eps.png";
  ASSERT_EQ(RunTool("gs -q -dSAFER -dBATCH -dNOPAUSE -dEPSCrop -sDEVICE=png16m -r72 -o '" + png.string() + "' '" +
                eps.string() + "'"),
            0);
  ExpectTestPicture(png, "eps");
}

// ---- Cairo's PNG -------------------------------------------------------------------------------

TEST(VectorWriter, CairoPngShowsTheFrame) { ExpectTestPicture(Write(TestFrame(), VectorFormat::CairoPng, "frame.png"), "png"); }

// The ink of a label lies left of, around or right of its anchor as aligned.
TEST(VectorWriter, TextIsAlignedAtItsAnchor) {
  Frame frame;
  frame.view = TestView();
  frame.Add(Label({0, 4, 0}, "HHHH", TextAlign::Left));
  frame.Add(Label({0, 0, 0}, "HHHH", TextAlign::Center));
  frame.Add(Label({0, -4, 0}, "HHHH", TextAlign::Right));
  const Picture picture(Write(frame, VectorFormat::CairoPng, "align.png"));
  ASSERT_TRUE(picture.Ok());
  const auto ink = [&](double world_y) {  // leftmost and rightmost dark column just above the baseline
    const int y = static_cast<int>(Pixel({0, world_y}).y) - 4;
    int left = kWidth, right = -1;
    for (int x = 0; x < kWidth; ++x)
      if (picture.At(x, y).Sum() < 3 * 128) left = std::min(left, x), right = std::max(right, x);
    return std::pair(left, right);
  };
  const double anchor = Pixel({0, 0}).x;
  const auto [l0, r0] = ink(4);
  const auto [l1, r1] = ink(0);
  const auto [l2, r2] = ink(-4);
  ASSERT_GT(r0, l0);
  EXPECT_NEAR(l0, anchor, 4);
  EXPECT_NEAR(0.5 * (l1 + r1), anchor, 2);
  EXPECT_NEAR(r2, anchor, 4);
  EXPECT_NEAR(r0 - l0, r2 - l2, 1);
}

// ---- 3D ----------------------------------------------------------------------------------------

// A red square in z = 0 seen from above; a blue line above it and a green line below it.
Frame SquareFrame() {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = {0, 0, 30};
  frame.view.camera.target = {0, 0, 0};
  frame.view.camera.up = {0, 1, 0};
  frame.view.camera.ortho = true;
  frame.view.camera.ortho_height = 16;
  Mesh square;
  square.vertices = {{-5, -5, 0}, {5, -5, 0}, {5, 5, 0}, {-5, 5, 0}};
  square.indices = {0, 1, 2, 0, 2, 3};
  square.style.color = Red;
  frame.Add(Segment({-4, 2, 1}, {4, 2, 1}, Blue));
  frame.Add(square);
  frame.Add(Segment({-4, -2, -1}, {4, -2, -1}, Green));
  return frame;
}

TEST(VectorWriter, MeshIsLambertShadedAndDepthSortedWithLines) {
  const Frame frame = SquareFrame();
  const Picture picture(Write(frame, VectorFormat::CairoPng, "square.png"));
  ASSERT_TRUE(picture.Ok());
  const auto at = [&](const P3d& world) {
    const P3d p = frame.view.ToPixel(world, kWidth, kHeight);
    return picture.At(static_cast<int>(p.x), static_cast<int>(p.y));
  };
  // Normal (0,0,1), light (1,1,1)/√3: intensity 0.3 + 0.7/√3.
  const double intensity = 0.3 + 0.7 / std::sqrt(3.0);
  const Rgb surface = at({1, 0, 0});
  EXPECT_NEAR(surface.r, 255 * Red.r * intensity, 2);
  EXPECT_NEAR(surface.g, 255 * Red.g * intensity, 2);
  const Rgb above = at({0, 2, 1});
  EXPECT_GT(above.b, above.r + 60) << "the line in front of the square is painted after it";
  const Rgb below = at({0, -2, -1});
  EXPECT_NEAR(below.r, surface.r, 2) << "the line behind the square is hidden";
  EXPECT_NEAR(below.g, surface.g, 2);
  EXPECT_GT(at({-7, 0, 0}).Sum(), 3 * 250) << "outside the square";
}

TEST(VectorWriter, LinesThroughTheEyeAreClippedNotMirrored) {
  Frame frame;
  frame.view.kind = View::ThreeD;  // the default perspective camera
  const P3d eye = frame.view.camera.eye;
  frame.Add(Segment({0, 0, 0}, P3d(2 * eye.x, 2 * eye.y, 2 * eye.z), Black));  // passes through the eye
  frame.Add(Segment({0, 0, 0}, P3d(eye.x, eye.y, eye.z), Black));              // ends in the eye
  const std::string svg = Slurp(Write(frame, VectorFormat::Svg, "eye.svg"));
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
  EXPECT_TRUE(TagsBalance(svg));
}

// ---- bad input ---------------------------------------------------------------------------------

TEST(VectorWriter, NonFinitePointsAreNeverWritten) {
  const Real nan = std::numeric_limits<Real>::quiet_NaN(), inf = std::numeric_limits<Real>::infinity();
  Frame frame;
  frame.view = TestView();
  Polyline line;
  line.points = {{-10, 0, 0}, {-8, 1, 0}, {nan, 0, 0}, {-6, 0, 0}, {-4, 1, 0}, {inf, 2, 0}, {1e300, 0, 0}, {0, -5, 0}};
  frame.Add(line);
  frame.Add(Circle({nan, 0}, 1, false, Black));
  frame.Add(Circle({0, 0}, inf, true, Black));
  frame.Add(Label({0, nan, 0}, "x"));
  const std::regex non_finite(R"((^|[^A-Za-z])-?(nan|inf)([^A-Za-z]|$))", std::regex::icase);
  for (VectorFormat format : {VectorFormat::Svg, VectorFormat::Eps, VectorFormat::Pdf}) {
    const std::string text = Slurp(Write(frame, format, "nan.txt"));
    EXPECT_FALSE(std::regex_search(text, non_finite));
  }
  // The finite pieces are still drawn: -10..-8, -6..-4, and the huge point's segments clipped.
  const std::vector<SvgPath> paths = Paths(Slurp(Write(frame, VectorFormat::Svg, "nan.svg")));
  int strokes = 0;
  for (const SvgPath& path : paths)
    if (path.stroke == Black.Hex()) {
      ++strokes;
      const Box box = PathBox(path.d);
      EXPECT_NEAR(box.x0, Pixel({-10, 0}).x, 1e-2);
      EXPECT_LT(box.x1, 1e5) << "huge coordinates are clipped";
    }
  EXPECT_EQ(strokes, 1);
}

TEST(VectorWriter, MissingFolderThrowsAndWritesNothing) {
  const fs::path path = Folder() / "no such folder" / "frame.svg";
  try {
    WriteVector(TestFrame(), kWidth, kHeight, VectorFormat::Svg, path.string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot write " + path.string() + ": ", 0), 0u) << e.what();
  }
  EXPECT_FALSE(fs::exists(path.parent_path()));
}

TEST(VectorWriter, InvalidSizesThrow) {
  const fs::path path = Folder() / "size.pdf";
  for (auto [w, h] : {std::pair(0, 0), std::pair(-5, 100), std::pair(100, 16385)}) {
    try {
      WriteVector(TestFrame(), w, h, VectorFormat::Pdf, path.string());
      FAIL() << "no error for " << w << "x" << h;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), "image size " + std::to_string(w) + "x" + std::to_string(h) + " is invalid");
    }
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(VectorWriter, AFolderInTheWayThrowsAndLeavesNoTemporaryFile) {
  const fs::path folder = Folder() / "in the way";
  fs::create_directories(folder / "frame.svg");
  EXPECT_THROW(WriteVector(TestFrame(), kWidth, kHeight, VectorFormat::Svg, (folder / "frame.svg").string()), Error);
  EXPECT_TRUE(fs::is_directory(folder / "frame.svg"));
  const fs::path other = folder / "ok.eps";
  WriteVector(TestFrame(), kWidth, kHeight, VectorFormat::Eps, other.string());
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"frame.svg", "ok.eps"}));
}

TEST(VectorWriter, InvalidUtf8IsReplacedNotFatal) {
  Frame frame;
  frame.view = TestView();
  frame.Add(Label({0, 0, 0}, "bad \xFF\xC3 byte"));
  EXPECT_NO_THROW(Write(frame, VectorFormat::Pdf, "utf8.pdf"));
  // Each byte that is not valid UTF-8 becomes U+FFFD, as in the pictures; the rest of the text stays.
  const std::string svg = Slurp(Write(frame, VectorFormat::Svg, "utf8.svg"));
  EXPECT_NE(svg.find(">bad \uFFFD\uFFFD byte<"), std::string::npos);
  EXPECT_EQ(svg.find('\xFF'), std::string::npos);
}

}  // namespace
}  // namespace og
