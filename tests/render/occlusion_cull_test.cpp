// The shapes of 3D vector output that opaque areas hide wholly are left out (OcclusionCull), and
// only those: what is near the visible surface, beside it or seen through translucent areas stays.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../../src/render/vector/depth_list.h"
#include "og/render/vector_writer.h"
#include "vector_tools.h"

namespace og {
namespace {

constexpr int kWidth = 320, kHeight = 240;

Frame TopView() {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = {0, 0, 30};
  frame.view.camera.target = {0, 0, 0};
  frame.view.camera.up = {0, 1, 0};
  frame.background = PureWhite;
  return frame;
}

// A square in the plane z = `z`, centred at (x, y), of half side `h`, as two triangles.
Mesh Square(Real x, Real y, Real z, Real h, const Color& color) {
  Mesh mesh;
  mesh.vertices = {{x - h, y - h, z}, {x + h, y - h, z}, {x + h, y + h, z}, {x - h, y + h, z}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  mesh.style.color = color;
  return mesh;
}

// A closed sphere of `n` × 2n quads (as triangles), smooth.
Mesh SphereMesh(const P3d& c, Real r, int n, const Color& color) {
  Mesh mesh;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= 2 * n; ++j) {
      const Real v = PI * i / n - PI / 2, u = PI * j / n;
      const V3d d(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
      mesh.vertices.push_back(c + r * d);
      mesh.normals.push_back(d);
    }
  const auto at = [n](int i, int j) { return static_cast<std::uint32_t>(i * (2 * n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 2 * n; ++j)
      mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i + 1, j)});
  mesh.style.color = color;
  return mesh;
}

// The colours of the shapes left after ordering the frame's items, counted.
std::size_t ShapesLeft(const Frame& frame, std::size_t* of_colour = nullptr, const Color* colour = nullptr) {
  const vector::PixelMapper mapper(frame.view, kWidth, kHeight);
  vector::DepthList list(mapper, frame.light);
  for (const Primitive& item : frame.items) list.Add(item);
  list.OrderBackToFront();
  if (of_colour != nullptr) {
    *of_colour = 0;
    for (const vector::DepthShape& s : list.Shapes()) {
      const Color& c = list.PaintOf(s).color;
      // Shaded colours keep the hue: the dominant channel tells them apart.
      if ((colour->r > colour->b) == (c.r > c.b)) ++*of_colour;
    }
  }
  return list.Shapes().size();
}

TEST(OcclusionCull, ASquareFarBehindAnOpaqueOneIsLeftOut) {
  Frame frame = TopView();
  frame.Add(Square(0, 0, 2, 4, Red));
  frame.Add(Square(0, 0, -3, 1, Blue));
  std::size_t blue = 0;
  EXPECT_EQ(ShapesLeft(frame, &blue, &Blue), 2u);
  EXPECT_EQ(blue, 0u);
}

TEST(OcclusionCull, WhatReachesBeyondTheOccluderStays) {
  Frame frame = TopView();
  frame.Add(Square(0, 0, 2, 4, Red));
  frame.Add(Square(3.9, 0, -3, 1, Blue));  // its right part shows beside the red square
  std::size_t blue = 0;
  ShapesLeft(frame, &blue, &Blue);
  EXPECT_EQ(blue, 2u);
}

// Just behind the front (less than a hundredth of the depth range): left to the exact order.
TEST(OcclusionCull, ShapesCloseBehindTheFrontStay) {
  Frame frame = TopView();
  frame.Add(Square(0, 0, 2, 4, Red));
  frame.Add(Square(0, 0, 1.99, 1, Blue));
  frame.Add(Square(-12, 0, -20, 1, Green));  // beside them, and a depth range of 22 units
  EXPECT_EQ(ShapesLeft(frame), 6u);
}

TEST(OcclusionCull, TranslucentAreasHideNothing) {
  Frame frame = TopView();
  Mesh front = Square(0, 0, 2, 4, Red);
  front.style.color.a = 0.5f;
  frame.Add(front);
  frame.Add(Square(0, 0, -3, 1, Blue));
  EXPECT_EQ(ShapesLeft(frame), 4u);
}

TEST(OcclusionCull, LinesBehindAreLeftOutAndLinesInFrontStay) {
  Frame frame = TopView();
  frame.Add(Square(0, 0, 0, 5, Red));
  Polyline behind, front;
  behind.points = {{-2, 0, -3}, {2, 0, -3}};
  front.points = {{-2, 1, 3}, {2, 1, 3}};
  behind.style.color = front.style.color = Blue;
  frame.Add(behind);
  frame.Add(front);
  std::size_t blue = 0;
  ShapesLeft(frame, &blue, &Blue);
  EXPECT_EQ(blue, 1u);
}

TEST(OcclusionCull, ShapesOutsideTheImageAreLeftOut) {
  Frame frame = TopView();
  frame.Add(Square(0, 0, 0, 1, Red));
  frame.Add(Square(200, 0, -1, 1, Blue));
  std::size_t blue = 0;
  ShapesLeft(frame, &blue, &Blue);
  EXPECT_EQ(blue, 0u);
}

// A closed surface: about half of its triangles face away and lie behind the others.
TEST(OcclusionCull, TheBackOfASphereIsLeftOut) {
  Frame frame = TopView();
  const Mesh sphere = SphereMesh({0, 0, 0}, 4, 24, Red);
  frame.Add(sphere);
  const std::size_t triangles = sphere.indices.size() / 3, left = ShapesLeft(frame);
  RecordProperty("left", std::to_string(left) + " of " + std::to_string(triangles));
  EXPECT_LT(left, triangles * 6 / 10);
  EXPECT_GT(left, triangles * 4 / 10);
}

// The file is the same, byte for byte, with and without a sphere wholly hidden behind another:
// what is left out is exactly what would have been painted over.
TEST(OcclusionCull, AHiddenSphereLeavesTheFileUnchanged) {
  Frame without = TopView();
  without.Add(SphereMesh({0, 0, 0}, 4, 24, Red));
  Frame with = without;
  with.Add(SphereMesh({0.5, 0, -3}, 1, 24, Blue));  // no farther than the first: the same depth range
  const std::filesystem::path a = vector_tools::Folder() / "cull_without.svg", b = vector_tools::Folder() / "cull_with.svg";
  WriteVector(without, kWidth, kHeight, VectorFormat::Svg, a.string());
  WriteVector(with, kWidth, kHeight, VectorFormat::Svg, b.string());
  EXPECT_EQ(vector_tools::Slurp(a), vector_tools::Slurp(b));
}

}  // namespace
}  // namespace og
