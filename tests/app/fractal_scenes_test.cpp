// The pixel fractals of handbook 2.4 (Examples 2.27 and 2.28) and the pixel canvas they draw on:
// the Mandelbrot scenes' pixels are in or out of M as the plain scalar iteration says, every
// coloured pixel of a Newton scene converges to the root of its colour, the pictures are made
// for the frame's view at the size of the picture the frame is drawn for (1280 × 720 unless the
// output asks for another) and OpenGL shows them pixel for pixel, and MarkPixel puts its pixels
// into the frame where it was first called.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <set>
#include <utility>

#include "og/app/frame_json.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/core/error.h"
#include "og/fractals/mandelbrot.h"
#include "og/fractals/newton_fractal.h"
#include "og/fractals/polynomial_roots.h"
#include "og/geo2d/pixel_canvas.h"
#include "og/render/headless_gl.h"

namespace og {
namespace {

constexpr int kWidth = 1280, kHeight = 720;

const PixelImage& TheImage(const Frame& frame) {
  const PixelImage* found = nullptr;
  int count = 0;
  for (const auto& item : frame.items)
    if (const auto* image = std::get_if<PixelImage>(&item)) {
      found = image;
      ++count;
    }
  EXPECT_EQ(count, 1) << "one picture a frame";
  if (found == nullptr) throw Error("the frame has no PixelImage");
  return *found;
}

// The pixel of the image that contains the point; false outside.
bool PixelAt(const PixelImage& m, std::complex<double> c, int& i, int& j) {
  const Real u = (c.real() - m.x1) / (m.x2 - m.x1) * m.width, v = (m.y2 - c.imag()) / (m.y2 - m.y1) * m.height;
  if (!(u >= 0 && u < m.width && v >= 0 && v < m.height)) return false;
  i = static_cast<int>(u);
  j = static_cast<int>(v);
  return true;
}

bool IsBlack(const std::uint8_t* p) { return p[0] == 0 && p[1] == 0 && p[2] == 0 && p[3] == 255; }

// The image covers what the frame's view shows at 1280 × 720, at that resolution.
void ExpectMadeForTheView(const Frame& frame, const PixelImage& m) {
  EXPECT_EQ(m.width, kWidth);
  EXPECT_EQ(m.height, kHeight);
  const Window2d w = frame.view.VisibleWindow(kWidth, kHeight);
  EXPECT_DOUBLE_EQ(m.x1, w.x1);
  EXPECT_DOUBLE_EQ(m.x2, w.x2);
  EXPECT_DOUBLE_EQ(m.y1, w.y1);
  EXPECT_DOUBLE_EQ(m.y2, w.y2);
}

MandelbrotParams ParamsOf(const PixelImage& m, int max_iterations) {
  MandelbrotParams p;
  p.x_min = m.x1;
  p.x_max = m.x2;
  p.y_min = m.y1;
  p.y_max = m.y2;
  p.width = m.width;
  p.height = m.height;
  p.max_iterations = max_iterations;
  return p;
}

// ---- Mandelbrot ----

TEST(MandelbrotSet1, ZeroIsInsideAndTwoPlusTwoIOutside) {
  SceneRunner runner(*SceneRegistry::Instance().Find("mandelbrot_set1"));
  runner.Start();
  const Frame& frame = runner.DrawFrame(1);
  const PixelImage& m = TheImage(frame);
  ExpectMadeForTheView(frame, m);
  int i, j;
  ASSERT_TRUE(PixelAt(m, {0, 0}, i, j));
  EXPECT_TRUE(IsBlack(m.Pixel(i, j))) << "c = 0 is in M";
  ASSERT_TRUE(PixelAt(m, {2, 2}, i, j)) << "c = 2 + 2i is in the picture";
  EXPECT_FALSE(IsBlack(m.Pixel(i, j))) << "c = 2 + 2i is not in M";
  for (const std::complex<double> c : {std::complex<double>(-1, 0), {-0.12, 0.75}, {0.25, 0}, {-1.75, 0}}) {
    ASSERT_TRUE(PixelAt(m, c, i, j));
    EXPECT_TRUE(IsBlack(m.Pixel(i, j))) << c << " is in M";
  }
  for (const std::complex<double> c : {std::complex<double>(0.5, 0), {-2.1, 0}, {0, 1.1}, {-0.75, 0.2}}) {
    ASSERT_TRUE(PixelAt(m, c, i, j));
    EXPECT_FALSE(IsBlack(m.Pixel(i, j))) << c << " is not in M";
  }
}

TEST(MandelbrotSet1, BlackPixelsAreThoseTheScalarIterationKeeps) {
  SceneRunner runner(*SceneRegistry::Instance().Find("mandelbrot_set1"));
  runner.Start();
  const PixelImage& m = TheImage(runner.DrawFrame(1));
  constexpr int kMax = 100;  // the scene's MaxCount, the handbook's
  const EscapeImage reference = MandelbrotScalar(ParamsOf(m, kMax));
  long long wrong = 0, inside = 0;
  for (int j = 0; j < m.height; ++j)
    for (int i = 0; i < m.width; ++i) {
      const bool in = reference.counts[static_cast<std::size_t>(j) * m.width + i] == kMax;
      inside += in;
      wrong += in != IsBlack(m.Pixel(i, j));
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(inside, 20000);  // M's area (about 1.506) is about 5 % of the picture
}

// Figure 2.41 left: the set in black, everything else white (mandelbrot_set2 has the colours).
TEST(MandelbrotSet1, IsThePlainBlackSetOnWhite) {
  SceneRunner runner(*SceneRegistry::Instance().Find("mandelbrot_set1"));
  runner.Start();
  const PixelImage& m = TheImage(runner.DrawFrame(1));
  long long black = 0, white = 0;
  for (int j = 0; j < m.height; ++j)
    for (int i = 0; i < m.width; ++i) {
      const std::uint8_t* p = m.Pixel(i, j);
      black += IsBlack(p);
      white += p[0] == 255 && p[1] == 255 && p[2] == 255 && p[3] == 255;
    }
  EXPECT_EQ(black + white, static_cast<long long>(m.width) * m.height);
  EXPECT_GT(white, 10 * black);
}

// Each pixel fractal is computed at the size of the picture its frame is drawn for, and its
// label says how many points that is.
TEST(PixelFractalScenes, AreComputedAtTheImageSizeAndSaySo) {
  for (const char* scene : {"cubic_newton_fractal", "quartic_newton_fractal", "mandelbrot_set1", "mandelbrot_set2"}) {
    for (const auto& [w, h] : {std::pair{800, 600}, std::pair{1600, 1200}, std::pair{400, 225}}) {
      SceneRunner runner(*SceneRegistry::Instance().Find(scene));
      runner.SetImageSize(w, h);
      runner.Start();
      const Frame& frame = runner.DrawFrame(1);
      EXPECT_TRUE(frame.uses_size) << scene;
      const PixelImage& m = TheImage(frame);
      EXPECT_EQ(m.width, w) << scene;
      EXPECT_EQ(m.height, h) << scene;
      const Window2d v = frame.view.VisibleWindow(w, h);
      EXPECT_DOUBLE_EQ(m.x1, v.x1) << scene;
      EXPECT_DOUBLE_EQ(m.y2, v.y2) << scene;
      const std::string count = std::to_string(w) + " × " + std::to_string(h);
      bool told = std::string(scene) == "mandelbrot_set2";  // it gives the picture's width in the plane instead
      for (const auto& item : frame.items)
        if (const auto* t = std::get_if<Text>(&item)) told = told || t->text.find(count) != std::string::npos;
      EXPECT_TRUE(told) << scene << " does not say " << count;
    }
  }
}

TEST(MandelbrotSet1, OpenGlShowsThePicturePixelForPixelAt1280x720) {
  SceneRunner runner(*SceneRegistry::Instance().Find("mandelbrot_set1"));
  runner.Start();
  const Frame& frame = runner.DrawFrame(1);
  const PixelImage& m = TheImage(frame);
  HeadlessGl gl(kWidth, kHeight);
  const Image picture = gl.Render(frame);
  long long wrong = 0;
  for (int j = 100; j < kHeight; ++j)  // below the labels
    for (int i = 0; i < kWidth; ++i)
      for (int k = 0; k < 3; ++k) wrong += picture.Pixel(i, j)[k] != m.Pixel(i, j)[k];
  EXPECT_EQ(wrong, 0);
}

TEST(MandelbrotSet1, JsonDescribesTheImageWithoutItsPixels) {
  SceneRunner runner(*SceneRegistry::Instance().Find("mandelbrot_set1"));
  runner.Start();
  const std::string json = FrameToJson(runner.DrawFrame(1));
  EXPECT_NE(json.find("\"type\": \"image\""), std::string::npos);
  EXPECT_NE(json.find("\"width\": 1280"), std::string::npos);
  EXPECT_NE(json.find("\"rectangle\""), std::string::npos);
  EXPECT_LT(json.size(), 4000u);
}

// The Misiurewicz point of mandelbrot_set2, found independently: the root near −0.1011 + 0.9563i
// of f³(0) + f⁴(0), a polynomial of degree 8 in c.
std::complex<double> ZoomCentre() {
  using Poly = std::vector<std::complex<double>>;  // low to high
  const auto multiply = [](const Poly& a, const Poly& b) {
    Poly r(a.size() + b.size() - 1);
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t k = 0; k < b.size(); ++k) r[i + k] += a[i] * b[k];
    return r;
  };
  const auto add = [](Poly a, const Poly& b) {
    if (a.size() < b.size()) a.resize(b.size());
    for (std::size_t i = 0; i < b.size(); ++i) a[i] += b[i];
    return a;
  };
  const Poly c = {0, 1};
  Poly z = c, z3;
  for (int k = 2; k <= 4; ++k) {
    z = add(multiply(z, z), c);
    if (k == 3) z3 = z;
  }
  std::complex<double> best(1e9);
  for (const auto& r : PolynomialRoots(add(z3, z)))
    if (std::abs(r - std::complex<double>(-0.1011, 0.9563)) < std::abs(best - std::complex<double>(-0.1011, 0.9563))) best = r;
  return best;
}

TEST(MandelbrotSet2, EachFrameEnlargesAboutTheMisiurewiczPointInTheHandbooksColours) {
  const std::complex<double> c0 = ZoomCentre();
  EXPECT_NEAR(c0.real(), -0.10109636384562, 1e-12);
  EXPECT_NEAR(c0.imag(), 0.95628651080914, 1e-12);
  const Color col[5] = {White, Yellow, Green, Blue, Red};
  const auto byte = [](float v) { return static_cast<int>(std::lround(v * 255)); };
  SceneRunner runner(*SceneRegistry::Instance().Find("mandelbrot_set2"));
  runner.Start();
  for (const int level : {1, 12, 30}) {
    const Frame& frame = runner.DrawFrame(level);
    const PixelImage& m = TheImage(frame);
    ExpectMadeForTheView(frame, m);
    // The plane enlarged 1.5^(level − 1) times about c₀ fills the fixed rectangle.
    const Real zoom = std::pow(1.5, level - 1);
    MandelbrotParams p = ParamsOf(m, 240 + 16 * level);
    p.x_min = c0.real() + (m.x1 - c0.real()) / zoom;
    p.x_max = c0.real() + (m.x2 - c0.real()) / zoom;
    p.y_min = c0.imag() + (m.y1 - c0.imag()) / zoom;
    p.y_max = c0.imag() + (m.y2 - c0.imag()) / zoom;
    const EscapeImage reference = Mandelbrot(p);
    long long same = 0, total = 0;
    std::set<int> bands;
    for (int j = 0; j < m.height; j += 3)
      for (int i = 0; i < m.width; i += 3) {
        const int n = reference.counts[static_cast<std::size_t>(j) * m.width + i];
        const std::uint8_t* px = m.Pixel(i, j);
        bool match;
        if (n == p.max_iterations) {
          match = IsBlack(px);
        } else {
          const Color& c = col[n % 5];
          match = px[0] == byte(c.r) && px[1] == byte(c.g) && px[2] == byte(c.b);
          bands.insert(n % 5);
        }
        same += match;
        ++total;
      }
    // c₀ found here and by the scene may differ in the last bits, which moves a few pixels on
    // the boundary into another band.
    EXPECT_GT(same, total * 995 / 1000) << "level " << level;
    EXPECT_EQ(bands.size(), 5u) << "level " << level;
  }
  const auto second = TheImage(runner.DrawFrame(2)).rgba;
  EXPECT_NE(*second, *TheImage(runner.DrawFrame(3)).rgba) << "a new level each frame";
}

// ---- Newton ----

// The colour of a pixel with its brightness divided out.
std::array<double, 3> Hue(const std::uint8_t* p) {
  const double m = std::max({p[0], p[1], p[2], std::uint8_t{1}});
  return {p[0] / m, p[1] / m, p[2] / m};
}

double Distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]);
}

// Runs a Newton scene and checks: the pixel of each root has a colour of its own, and every
// coloured pixel is one from which the scalar reference iteration reaches the root of that colour.
void ExpectBasins(const std::string& scene, const std::vector<std::complex<double>>& coefficients) {
  SceneRunner runner(*SceneRegistry::Instance().Find(scene));
  runner.Start();
  const Frame& frame = runner.DrawFrame(1);
  const PixelImage& m = TheImage(frame);
  ExpectMadeForTheView(frame, m);
  const auto roots = PolynomialRoots(coefficients);
  std::vector<std::array<double, 3>> hues;
  for (const auto& r : roots) {
    int i, j;
    ASSERT_TRUE(PixelAt(m, r, i, j)) << scene << ": root " << r << " is in the picture";
    const std::uint8_t* p = m.Pixel(i, j);
    EXPECT_GT(std::max({p[0], p[1], p[2]}), 100) << scene << ": a bright pixel at root " << r;
    hues.push_back(Hue(p));
  }
  for (std::size_t a = 0; a < hues.size(); ++a)
    for (std::size_t b = a + 1; b < hues.size(); ++b) EXPECT_GT(Distance(hues[a], hues[b]), 0.5) << scene;
  const std::array<double, 3> white = Hue(std::array<std::uint8_t, 4>{245, 245, 240, 255}.data());

  NewtonParams p;
  p.coefficients = coefficients;
  p.x_min = m.x1;
  p.x_max = m.x2;
  p.y_min = m.y1;
  p.y_max = m.y2;
  p.width = m.width;
  p.height = m.height;
  p.max_iterations = 500;  // more than the scene's: pixels that converged there converge here
  p.tolerance = 1e-9;
  const NewtonImage reference = NewtonFractalScalar(p);
  ASSERT_EQ(reference.roots.size(), roots.size());
  long long coloured = 0, wrong = 0;
  for (int j = 0; j < m.height; ++j)
    for (int i = 0; i < m.width; ++i) {
      const auto hue = Hue(m.Pixel(i, j));
      if (Distance(hue, white) < 0.02) continue;  // did not converge within the scene's steps
      std::size_t k = 0;
      for (std::size_t r = 1; r < hues.size(); ++r)
        if (Distance(hue, hues[r]) < Distance(hue, hues[k])) k = r;
      ++coloured;
      const int reached = reference.root_index[static_cast<std::size_t>(j) * m.width + i];
      if (Distance(hue, hues[k]) > 0.1 || reached < 0 || std::abs(reference.roots[reached] - roots[k]) > 1e-9) {
        if (wrong++ < 5) ADD_FAILURE() << scene << ": pixel (" << i << ", " << j << ") has the colour of root " << roots[k];
      }
    }
  EXPECT_EQ(wrong, 0) << scene;
  EXPECT_GT(coloured, static_cast<long long>(m.width) * m.height * 99 / 100) << scene;
}

TEST(CubicNewtonFractal, EveryColouredPixelConvergesToTheRootOfItsColour) {
  ExpectBasins("cubic_newton_fractal", {-1, 0, 0, 1});
}

TEST(QuarticNewtonFractal, EveryColouredPixelConvergesToTheRootOfItsColour) {
  ExpectBasins("quartic_newton_fractal", {-1, 0, 0, std::complex<double>(0, 1), 1});
}

// ---- the pixel canvas ----

Frame CanvasFrame() {
  Frame frame;
  frame.view.kind = View::TwoD;
  frame.view.window = {-4, 4, -3, 3};
  return frame;
}

TEST(PixelCanvas, FitsTheVisibleWindowOfTheViewAndFindsThePixelOfAPoint) {
  Frame frame = CanvasFrame();
  ScopedFrame scope(frame);
  PixelCanvas canvas(320, 180);  // fitted at the first use
  const Window2d w = frame.view.VisibleWindow(320, 180);
  EXPECT_DOUBLE_EQ(canvas.X1(), w.x1);
  EXPECT_DOUBLE_EQ(canvas.Y2(), w.y2);
  EXPECT_FALSE(canvas.Fit(320, 180));  // unchanged
  int i, j;
  ASSERT_TRUE(canvas.PixelOf(canvas.Center(17, 99), i, j));
  EXPECT_EQ(i, 17);
  EXPECT_EQ(j, 99);
  EXPECT_TRUE(canvas.PixelOf(P2d(w.x1, w.y2), i, j));
  EXPECT_EQ(i, 0);
  EXPECT_EQ(j, 0);
  EXPECT_FALSE(canvas.PixelOf(P2d(w.x2, 0), i, j));  // the cells are half open
  EXPECT_FALSE(canvas.PixelOf(P2d(w.x1 - 1e-9, 0), i, j));
  canvas.Mark(Complex(canvas.Center(5, 6).x, canvas.Center(5, 6).y), PureRed);
  EXPECT_EQ(canvas.Pixel(5, 6)[0], 255);
  EXPECT_EQ(canvas.Pixel(5, 6)[3], 255);
  EXPECT_EQ(canvas.Pixel(6, 6)[3], 0);  // unmarked pixels are transparent
  canvas.Mark(P2d(100, 100), PureRed);  // outside: nothing
  frame.view.window = {-8, 8, -6, 6};
  EXPECT_TRUE(canvas.Fit(320, 180));
  EXPECT_EQ(canvas.Pixel(5, 6)[3], 0);  // refitted, cleared
  EXPECT_THROW(canvas.Pixel(320, 0), Error);
  EXPECT_THROW(canvas.SetPixels(std::vector<std::uint8_t>(7)), Error);
}

TEST(PixelCanvas, DrawnPixelsStayAsTheyWereAndUnchangedOnesAreShared) {
  Frame frame = CanvasFrame();
  ScopedFrame scope(frame);
  PixelCanvas canvas(-1, 1, -1, 1, 4, 4);
  canvas.Set(0, 0, PureBlue);
  canvas.Draw();
  canvas.Draw();
  ASSERT_EQ(frame.Size(), 2u);
  const auto& first = std::get<PixelImage>(frame.items[0]);
  EXPECT_EQ(first.rgba.get(), std::get<PixelImage>(frame.items[1]).rgba.get());
  EXPECT_EQ(first.x1, -1);
  EXPECT_EQ(first.y2, 1);
  canvas.Set(1, 0, PureBlue);  // copies: the frame keeps what was drawn
  EXPECT_EQ(first.Pixel(1, 0)[3], 0);
  EXPECT_EQ(canvas.Pixel(1, 0)[3], 255);
  const auto first_pixels = first.rgba;  // the next Draw may move the frame's items
  canvas.Draw(0.5);
  const auto& third = std::get<PixelImage>(frame.items[2]);
  EXPECT_NE(third.rgba.get(), first_pixels.get());
  EXPECT_FLOAT_EQ(third.style.color.a, 0.5f);
}

TEST(PixelCanvas, AttachedCanvasShowsLaterMarksInItsPlace) {
  Frame frame = CanvasFrame();
  ScopedFrame scope(frame);
  frame.AddSegment(P3d(0, 0, 0), P3d(1, 1, 0), Style());
  PixelCanvas canvas(-1, 1, -1, 1, 4, 4);
  canvas.Attach();
  frame.AddSegment(P3d(0, 0, 0), P3d(1, 0, 0), Style());
  EXPECT_TRUE(canvas.IsAttached());
  canvas.Set(3, 3, PureGreen);
  const auto& image = std::get<PixelImage>(frame.items[1]);
  EXPECT_EQ(image.Pixel(3, 3)[1], 255);
  frame.Clear();
  EXPECT_FALSE(canvas.IsAttached());
}

TEST(MarkPixel, MarksThePixelOfTheFramesCanvasWhichEntersTheFrameAtTheFirstCall) {
  Frame frame = CanvasFrame();
  frame.width = 640;  // the picture the frame is drawn for: the canvas has its pixels
  frame.height = 360;
  ScopedFrame scope(frame);
  frame.AddSegment(P3d(0, 0, 0), P3d(1, 1, 0), Style());
  EXPECT_FALSE(frame.uses_size);
  MarkPixel(Complex(0.5, 0.25), PureRed);
  EXPECT_TRUE(frame.uses_size);
  frame.AddSegment(P3d(0, 0, 0), P3d(1, 0, 0), Style());
  MarkPixel(P2d(-0.5, -0.25), PureBlue);
  ASSERT_EQ(frame.Size(), 3u);
  const auto& image = std::get<PixelImage>(frame.items[1]);
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 360);
  const Window2d w = frame.view.VisibleWindow(640, 360);
  EXPECT_DOUBLE_EQ(image.x1, w.x1);
  EXPECT_DOUBLE_EQ(image.y1, w.y1);
  int i, j;
  ASSERT_TRUE(PixelAt(image, {0.5, 0.25}, i, j));
  EXPECT_EQ(image.Pixel(i, j)[0], 255);
  ASSERT_TRUE(PixelAt(image, {-0.5, -0.25}, i, j));
  EXPECT_EQ(image.Pixel(i, j)[2], 255);
  EXPECT_EQ(image.Pixel(0, 0)[3], 0);
  // The next frame gets a canvas of its own, with none of these pixels.
  frame.Clear();
  MarkPixel(Complex(0, 0), PureGreen);
  ASSERT_EQ(frame.Size(), 1u);
  const auto& next = std::get<PixelImage>(frame.items[0]);
  ASSERT_TRUE(PixelAt(next, {0.5, 0.25}, i, j));
  EXPECT_EQ(next.Pixel(i, j)[3], 0);
}

}  // namespace
}  // namespace og
