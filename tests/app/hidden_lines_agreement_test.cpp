// The hidden-line drawing against the depth buffer: the visible edges HiddenLines writes into an
// SVG file (read back by librsvg) are the edges the CPU renderer shows when it draws the same
// objects shaded, with their edges and silhouettes depth-tested — within a pixel.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "../render/vector_tools.h"
#include "og/descriptive/hidden_lines.h"
#include "og/draw/frame.h"
#include "og/geo3d/polyhedron.h"
#include "og/geo3d/reg_dodecahedron.h"
#include "og/geo3d/surf_of_revol.h"
#include "og/render/cpu_renderer.h"
#include "og/render/image.h"
#include "og/render/vector_writer.h"

namespace og {
namespace {

constexpr int kWidth = 800, kHeight = 600;

bool IsRed(const Image& image, int x, int y) {
  const auto p = image.Pixel(x, y);
  return p[0] > 140 && p[0] - p[1] > 70 && p[0] - p[2] > 70;
}

// The fraction of the red pixels of `a` that have a red pixel of `b` at most one pixel away.
double Covered(const Image& a, const Image& b, int* count) {
  int red = 0, matched = 0;
  for (int y = 1; y + 1 < a.height; ++y)
    for (int x = 1; x + 1 < a.width; ++x) {
      if (!IsRed(a, x, y)) continue;
      ++red;
      bool near = false;
      for (int dy = -1; dy <= 1 && !near; ++dy)
        for (int dx = -1; dx <= 1 && !near; ++dx) near = IsRed(b, x + dx, y + dy);
      matched += near;
    }
  *count = red;
  return red ? static_cast<double>(matched) / red : 1;
}

struct Objects {
  Polyhedron house;
  RegDodecahedron dodecahedron;
  Torus torus;
  Objects() {
    house.Def(PureWhite,
              {{-3, -2, 0}, {3, -2, 0}, {3, 2, 0}, {-3, 2, 0}, {-3, -2, 3}, {3, -2, 3}, {3, 2, 3}, {-3, 2, 3}, {-3, 0, 5}, {3, 0, 5}},
              {{3, 2, 1, 0}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 9, 5}, {3, 0, 4, 8, 7}, {4, 5, 9, 8}, {6, 7, 8, 9}});
    house.Translate(-9, 1, 0);
    dodecahedron.Def(PureWhite, 2);
    dodecahedron.Translate(5, 4, 3);
    torus.Def(PureWhite, Origin, 3.5, 1.2, 120, 60);
    torus.Rotate(Xaxis, 70);
    torus.Translate(2, -3, 4.5);
  }
};

void Agree(const Camera& camera, const std::string& name) {
  Objects o;
  Frame reference;
  reference.view.kind = View::ThreeD;
  reference.view.camera = camera;
  {
    ScopedFrame scope(reference);
    o.house.Shade(FLAT);
    o.house.Contour(PureRed, MEDIUM);
    o.dodecahedron.Shade(FLAT);
    o.dodecahedron.Contour(PureRed, MEDIUM);
    o.torus.Shade(SMOOTH);
    o.torus.Contour(PureRed, MEDIUM);
  }
  CpuRenderer cpu;
  const Image depth_buffered = cpu.Render(reference, kWidth, kHeight);

  Frame drawing;
  drawing.view = reference.view;
  {
    ScopedFrame scope(drawing);
    HiddenLines h;
    h.Add(o.house, PureRed, MEDIUM);
    h.Add(o.dodecahedron, PureRed, MEDIUM);
    h.Add(o.torus, PureRed, MEDIUM, 240, 120);
    h.Draw(HIDDEN_OMITTED);
  }
  const std::filesystem::path svg = vector_tools::Folder() / (name + ".svg");
  WriteVector(drawing, kWidth, kHeight, VectorFormat::Svg, svg.string());
  const Image vector = vector_tools::Rasterise(svg, VectorFormat::Svg);
  if (const char* dir = std::getenv("OG_RENDER_PNG_DIR")) {
    WritePng(depth_buffered, std::string(dir) + "/" + name + "_cpu.png");
    WritePng(vector, std::string(dir) + "/" + name + "_svg.png");
  }
  int n_vector = 0, n_cpu = 0;
  const double vector_in_cpu = Covered(vector, depth_buffered, &n_vector);
  const double cpu_in_vector = Covered(depth_buffered, vector, &n_cpu);
  EXPECT_GT(n_vector, 2000) << name;
  EXPECT_GT(n_cpu, 2000) << name;
  // Every visible edge pixel of the file is one the depth buffer shows, and the other way round;
  // a few per cent differ where lines end at silhouettes and at junctions.
  EXPECT_GT(vector_in_cpu, 0.97) << name << ": of " << n_vector << " red pixels of the SVG";
  EXPECT_GT(cpu_in_vector, 0.97) << name << ": of " << n_cpu << " red pixels of the CPU picture";
}

TEST(HiddenLinesAgreement, PerspectiveView) {
  Camera camera;
  camera.eye = P3d(28, -34, 22);
  camera.target = P3d(0, 0, 2);
  Agree(camera, "perspective");
}

TEST(HiddenLinesAgreement, OrthographicViewFromAbove) {
  Camera camera;
  camera.eye = P3d(-15, -25, 40);
  camera.target = P3d(0, 0, 2);
  camera.ortho = true;
  camera.ortho_height = 22;
  Agree(camera, "orthographic");
}

}  // namespace
}  // namespace og
