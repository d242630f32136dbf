// The visibility order of the vector path on whole gallery scenes: the SVG, read back by librsvg,
// against the z-buffered OpenGL picture of the same frame.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <variant>

#include "../render/vector_tools.h"
#include "og/render/headless_gl.h"
#include "og/render/image.h"
#include "og/render/vector_writer.h"
#include "scene_tools.h"

namespace og {
namespace {

constexpr int kWidth = 640, kHeight = 360;

bool IsSurface(const Primitive& item) {
  if (const CircleArc* arc = std::get_if<CircleArc>(&item)) return arc->filled;
  return std::holds_alternative<Mesh>(item) || std::holds_alternative<FilledPolygon>(item);
}

// The fraction of pixels where the rasterised SVG and the OpenGL image differ by more than 32
// in some channel. Antialiasing along every edge differs a little; wrong visibility shows as
// whole patches of the wrong colour.
double SvgAgainstGl(const std::string& scene, bool surfaces_only) {
  SceneRunner runner = scene_tools::Runner(scene);
  runner.Start();
  Frame frame = runner.DrawFrame(1);
  if (surfaces_only) std::erase_if(frame.items, [](const Primitive& item) { return !IsSurface(item); });
  HeadlessGl gl(kWidth, kHeight);
  const Image reference = gl.Render(frame);
  const std::filesystem::path svg = vector_tools::Folder() / (scene + ".svg");
  WriteVector(frame, kWidth, kHeight, VectorFormat::Svg, svg.string());
  const Image drawn = vector_tools::Rasterise(svg, VectorFormat::Svg);
  if (const char* dir = std::getenv("OG_RENDER_PNG_DIR")) {  // to look at both pictures
    WritePng(reference, std::string(dir) + "/" + scene + "_gl.png");
    WritePng(drawn, std::string(dir) + "/" + scene + "_svg.png");
    Image differs = drawn;  // the differing pixels in red
    for (std::size_t i = 0; i + 3 < differs.rgba.size(); i += 4) {
      bool over = false;
      for (int c = 0; c < 3; ++c) over = over || std::abs(int(drawn.rgba[i + c]) - int(reference.rgba[i + c])) > 32;
      if (over) differs.rgba[i] = 255, differs.rgba[i + 1] = differs.rgba[i + 2] = 0;
    }
    WritePng(differs, std::string(dir) + "/" + scene + "_differs.png");
  }
  return CompareImages(reference, drawn).fraction_over;
}

// The torus lies on the tray and pierces nothing, but its triangles and the tray's overlap in
// depth, and a sort by mean depth let the tray show through the torus along their contact.
// Measured at 640 × 360: 0.0112 of the pixels differed with the mean-depth sort, 0.0079 with the
// new order (what remains is antialiasing along the outlines and flat against smooth shading).
TEST(DepthOrderScenes, SomeObjectsSvgAgreesWithOpenGl) {
  if (!vector_tools::HasTool("rsvg-convert")) GTEST_SKIP() << "rsvg-convert is not installed";
  const double fraction = SvgAgainstGl("some_objects", false);
  RecordProperty("fraction", std::to_string(fraction));
  EXPECT_LT(fraction, 0.0095);
}

// The floor is a large slab under the horse whose faces' mean depths lie among the horse's, so the
// sort by mean depth painted the floor over most of the far rocker. Measured at 640 × 360: 0.0123
// of the pixels differed with the mean-depth sort, 0.0074 with the new order.
TEST(DepthOrderScenes, RockingHorseSvgAgreesWithOpenGl) {
  if (!vector_tools::HasTool("rsvg-convert")) GTEST_SKIP() << "rsvg-convert is not installed";
  const double fraction = SvgAgainstGl("rocking_horse", false);
  RecordProperty("fraction", std::to_string(fraction));
  EXPECT_LT(fraction, 0.0095);
}

// The surface of revolution overlaps itself; the mean-depth sort happened to paint it right at
// this size, so this guards against a regression: of its surfaces alone 0.00469 of the pixels
// differed with the mean-depth sort and 0.00471 with the new order (outlines and shading). With
// the lines the new order differs more (0.0052 against 0.0048), because it paints the thin circle
// lying on the surface whole, darker than OpenGL's faint line, where the sort hid parts of it.
TEST(DepthOrderScenes, TorusAsLocus2SvgAgreesWithOpenGl) {
  if (!vector_tools::HasTool("rsvg-convert")) GTEST_SKIP() << "rsvg-convert is not installed";
  const double fraction = SvgAgainstGl("torus_as_locus2", true);
  RecordProperty("fraction", std::to_string(fraction));
  RecordProperty("with_lines", std::to_string(SvgAgainstGl("torus_as_locus2", false)));
  EXPECT_LT(fraction, 0.0055);
}

}  // namespace
}  // namespace og
