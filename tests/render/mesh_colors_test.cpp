// Meshes with a colour a vertex (the surfaces' curvature and texture shading): the CPU rasteriser
// interpolates the corners' colours, and so do the vector writers where the mesh is smooth.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "og/render/cpu_renderer.h"
#include "og/render/vector_writer.h"
#include "vector_svg_fills.h"

namespace og {
namespace {

// A square facing an orthographic camera, red on the left edge, blue on the right, lit head-on.
Frame TwoColouredSquare() {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = P3d(0, 0, 10);
  frame.view.camera.up = V3d(0, 1, 0);
  frame.view.camera.ortho = true;
  frame.view.camera.ortho_height = 4;
  frame.light = V3d(0, 0, 1);
  Mesh mesh;
  mesh.vertices = {P3d(-1, -1, 0), P3d(1, -1, 0), P3d(1, 1, 0), P3d(-1, 1, 0)};
  mesh.normals.assign(4, V3d(0, 0, 1));
  mesh.colors = {PureRed, PureBlue, PureBlue, PureRed};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  mesh.style.color = White;
  frame.items.push_back(mesh);
  return frame;
}

TEST(MeshColors, CpuRendererInterpolatesTheCornerColours) {
  CpuRenderer cpu;
  const Image image = cpu.Render(TwoColouredSquare(), 200, 200);
  // the square spans x from 50 to 150 pixels: reddest at the left, bluest at the right
  const auto left = image.Pixel(55, 100), middle = image.Pixel(100, 100), right = image.Pixel(145, 100);
  EXPECT_GT(left[0], 3 * left[2]) << int(left[0]) << " " << int(left[2]);
  EXPECT_GT(right[2], 3 * right[0]) << int(right[0]) << " " << int(right[2]);
  EXPECT_NEAR(middle[0], middle[2], 12);
  EXPECT_GT(middle[0], 40);
}

TEST(MeshColors, SvgShadesTheSquareFromItsRedToItsBlueSide) {
  const std::string path = std::string(OG_BINARY_DIR) + "/mesh_colors_test.svg";
  WriteVector(TwoColouredSquare(), 200, 200, VectorFormat::Svg, path);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(path.c_str());
  const std::string svg = text.str();
  // The mesh is smooth and its colour changes linearly across the whole square, red on the left,
  // blue on the right, lit head-on at full strength: one gradient covers both triangles exactly,
  // so they are one path, the square's outline, filled with it.
  const std::vector<vector_tools::SvgFill> fills = vector_tools::SvgFills(svg);
  ASSERT_EQ(fills.size(), 1u) << svg;
  const vector_tools::SvgFill& square = fills[0];
  ASSERT_FALSE(square.gradient.empty()) << svg;
  ASSERT_EQ(square.loops.size(), 1u) << svg;
  const std::vector<vector_tools::SvgPoint> corners = {{150, 50}, {150, 150}, {50, 150}, {50, 50}};
  EXPECT_EQ(square.loops[0], corners) << svg;
  for (const Real y : {50.0, 100.0, 150.0}) {
    EXPECT_EQ(square.linear.At(50, y), (std::array<Real, 3>{255, 0, 0})) << "pure red on the left";
    EXPECT_EQ(square.linear.At(150, y), (std::array<Real, 3>{0, 0, 255})) << "and pure blue on the right";
  }
  const std::array<Real, 3> middle = square.linear.At(100, 100);
  EXPECT_NEAR(middle[0], 127.5, 0.5);
  EXPECT_NEAR(middle[2], 127.5, 0.5);
}

}  // namespace
}  // namespace og
