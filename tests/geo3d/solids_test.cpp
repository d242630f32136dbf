// Solids of handbook 3.1–3.2: RegFrustum, RegPrism, RegDodecahedron, their transformations, the
// Zbuffer( false ) blocks of a frame, and their errors.
#include <gtest/gtest.h>

#include <cmath>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/box.h"
#include "og/geo3d/drawing3d.h"
#include "og/geo3d/reg_dodecahedron.h"
#include "og/geo3d/reg_frustum.h"
#include "polyhedron_volume.h"

namespace og {
namespace {

using test::Volume;

TEST(RegFrustum, PrismHasTheVolumeOfItsBaseTimesHeight) {
  RegPrism p;
  p.Def(Gray, 2, 3, 6);
  EXPECT_EQ(p.NumberOfVertices(), 12);
  EXPECT_EQ(p.NumberOfFaces(), 8);
  const Real base = 6 * std::sqrt(3.0) / 4 * 4;  // hexagon of circumradius 2
  EXPECT_NEAR(Volume(p), base * 3, 1e-12);
  P3d lo, hi;
  p.GetBoundingBox(lo, hi);
  EXPECT_NEAR(lo.z, 0, 1e-12);
  EXPECT_NEAR(hi.z, 3, 1e-12);
  EXPECT_NEAR(hi.x, 2, 1e-12);  // the first vertex lies in the x-direction
}

TEST(RegFrustum, FrustumVolumeAndHollowHasNoCaps) {
  RegFrustum f;
  const int n = 200;
  f.Def(Gray, 2, 1, 3, n);
  const Real area = [](Real r, int m) { return m * r * r * std::sin(2 * PI / m) / 2; }(1, n);
  const Real a1 = 4 * area, a2 = area;
  EXPECT_NEAR(Volume(f), 3.0 / 3 * (a1 + a2 + std::sqrt(a1 * a2)), 1e-9);
  f.Def(Gray, 2, 1, 3, 5, HOLLOW);
  EXPECT_EQ(f.NumberOfFaces(), 5);
}

// The handbook's RegTetrahedron: side / sqrt(3), 0, side * sqrt(2/3) gives a regular tetrahedron.
TEST(RegFrustum, TetrahedronOfTheHandbookIsRegular) {
  RegFrustum t;
  const Real side = 6;
  t.Def(Yellow, side / std::sqrt(3.0), 0, side * std::sqrt(2.0 / 3), 3);
  ASSERT_EQ(t.NumberOfVertices(), 4);
  const auto& v = t.Vertices();
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j) EXPECT_NEAR(v[i].Distance(v[j]), side, 1e-12) << i << " " << j;
  EXPECT_NEAR(Volume(t), side * side * side / (6 * std::sqrt(2.0)), 1e-10);
}

TEST(RegDodecahedron, AllEdgesHaveTheSideLengthAndATopFace) {
  RegDodecahedron d;
  d.Def(Green, 4);
  EXPECT_EQ(d.NumberOfVertices(), 20);
  ASSERT_EQ(d.NumberOfFaces(), 12);
  int top = 0;
  for (const auto& f : d.Faces()) {
    ASSERT_EQ(f.size(), 5u);
    for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(d.Vertices()[f[k]].Distance(d.Vertices()[f[(k + 1) % 5]]), 4, 1e-12);
    bool flat = true;
    for (const auto i : f) flat = flat && std::fabs(d.Vertices()[i].z - d.Vertices()[f[0]].z) < 1e-12;
    top += flat;
  }
  EXPECT_EQ(top, 2);  // a face on top and its parallel one below
  EXPECT_NEAR(Volume(d), std::pow(4.0, 3) * (15 + 7 * std::sqrt(5.0)) / 4, 1e-9);  // a³(15 + 7√5)/4
}

TEST(O3d, TransformationsMoveEveryVertexAndKeepTheVolume) {
  RegPrism p;
  p.Def(Gray, 1, 2, 7);
  const Real v0 = Volume(p);
  const P3d first = p.Vertices()[0];
  p.Translate(1, 2, 3);
  EXPECT_EQ(p.Vertices()[0], first + V3d(1, 2, 3));
  p.Rotate(Zaxis, 90);
  EXPECT_NEAR(p.Vertices()[0].x, -(first.y + 2), 1e-12);
  EXPECT_NEAR(p.Vertices()[0].y, first.x + 1, 1e-12);
  RotMatrix r;
  r.Def(Arc(33), V3d(1, 1, 0));
  p.MatrixMult(r);
  EXPECT_NEAR(Volume(p), v0, 1e-12);
  p.Scale(-2);  // a point reflection keeps the faces outward: the volume stays positive
  EXPECT_NEAR(Volume(p), 8 * v0, 1e-11);
}

TEST(O3d, BadInputIsAnError) {
  RegFrustum f;
  EXPECT_THROW(f.Def(Gray, 1, 1, 1, 2), Error);
  EXPECT_THROW(f.Def(Gray, 0, 0, 1, 5), Error);
  EXPECT_THROW(f.Def(Gray, -1, 1, 1, 5), Error);
  EXPECT_THROW(f.Def(Gray, 1, 1, 0, 5), Error);
  RegDodecahedron d;
  EXPECT_THROW(d.Def(Green, 0), Error);
  RegPrism p;
  p.Def(Gray, 1, 1, 4);
  EXPECT_THROW(p.Scale(0), Error);
  Box b;
  EXPECT_THROW(b.Def(Gray, P3d(0, 0, 0), P3d(1, 1, 0)), Error);  // flat
  try {
    f.Def(Gray, 1, 1, 1, 2);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("RegFrustum::Def"), std::string::npos);
  }
}

TEST(O3d, ContourOfAPrismIsItsOutline) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = P3d(0, -50, 0);  // from the front: a rectangle
  frame.view.camera.ortho = true;
  ScopedFrame scope(frame);
  RegPrism p;
  p.Def(Gray, 1, 2, 40);  // a vertex toward x; neighbouring sides meet at 9°, under the crease angle
  p.Contour(Black, THIN);
  // The 80 cap edges (sharp) and the two silhouette edges at x = ±1: the other side edges lie
  // between two faces turned toward the eye, or two turned away.
  ASSERT_EQ(frame.items.size(), 82u);
  int vertical = 0;
  for (const auto& item : frame.items) {
    const auto& line = std::get<Polyline>(item);
    if (std::fabs(line.points[0].z - line.points[1].z) > 1) {
      ++vertical;
      EXPECT_NEAR(std::fabs(line.points[0].x), 1, 1e-12);
    }
  }
  EXPECT_EQ(vertical, 2);
}

TEST(Box, ShadeWithContourAddsTheTwelveEdgesTowardTheEye) {
  Frame frame;
  ScopedFrame scope(frame);
  Box b;
  b.Def(Green, P3d(-1, -2, -3), P3d(1, 2, 3));
  b.ShadeWithContour(Black, THICK);
  ASSERT_EQ(frame.items.size(), 13u);
  Real length = 0;
  for (std::size_t i = 1; i < 13; ++i) {
    const auto& line = std::get<Polyline>(frame.items[i]);
    EXPECT_GT(line.style.offset, 0);
    length += line.points[0].Distance(line.points[1]);
  }
  EXPECT_NEAR(length, 4 * (2 + 4 + 6), 1e-12);
}

TEST(Zbuffer, ItemsDrawnWhileOffAreMarkedAndSortedBackToFront) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = P3d(0, 0, 30);
  ScopedFrame scope(frame);
  Box before, after;
  before.Def(Red, 1, 1, 1);
  after.Def(Blue, 1, 1, 1);
  before.Shade();
  Zbuffer(false);
  after.Shade();
  StraightLine3d(Black, Origin, P3d(1, 1, 1), THIN);
  Zbuffer(true);
  ASSERT_EQ(frame.items.size(), 3u);
  EXPECT_TRUE(std::get<Mesh>(frame.items[0]).style.zbuffer);
  EXPECT_FALSE(std::get<Mesh>(frame.items[1]).style.zbuffer);
  EXPECT_FALSE(std::get<Polyline>(frame.items[2]).style.zbuffer);
  // the top face (z = 1, nearest the eye above) comes last, the bottom face first
  const Mesh& m = std::get<Mesh>(frame.items[1]);
  auto z_of = [&](std::size_t t) {
    return (m.vertices[m.indices[3 * t]].z + m.vertices[m.indices[3 * t + 1]].z + m.vertices[m.indices[3 * t + 2]].z) / 3;
  };
  const std::size_t n = m.indices.size() / 3;
  EXPECT_NEAR(z_of(0), 0, 1e-12);
  EXPECT_NEAR(z_of(n - 1), 1, 1e-12);
  for (std::size_t t = 1; t < n; ++t) EXPECT_LE(z_of(t - 1), z_of(t) + 1e-12);
  // a block left open is closed at the end of the frame
  Zbuffer(false);
  before.Shade();
  frame.EndRecording();
  EXPECT_FALSE(std::get<Mesh>(frame.items[3]).style.zbuffer);
}

}  // namespace
}  // namespace og
