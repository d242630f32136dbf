// Sections of solids with planes: the cut polygons, their areas and orientation, the filled cut
// face, and the two parts of SplitByPlane.
#include <gtest/gtest.h>

#include <cmath>

#include "og/draw/frame.h"
#include "og/geo3d/surf_of_revol.h"
#include "solid_tools.h"

namespace og {
namespace {

using test::BoxSolid;
using test::Cube;
using test::ExpectValid;

TEST(SolidSection, CubeCutByPlanes) {
  const Solid cube = Cube(P3d(0, 0, 0), 2);
  const SolidSection mid = cube.SectionWithPlane(Plane(P3d(0, 0, 0.5), V3d(0, 0, 1)));
  ASSERT_EQ(mid.NumberOfLoops(), 1);
  EXPECT_NEAR(mid.Area(), 4, 1e-12);  // counter-clockwise about the normal: positive
  for (const P3d& p : mid.Loops()[0]) EXPECT_EQ(p.z, 0.5);
  // The other normal turns the loop around.
  EXPECT_NEAR(cube.SectionWithPlane(Plane(P3d(0, 0, 0.5), V3d(0, 0, -1))).Area(), 4, 1e-12);
  // Through the diagonal: a rectangle 2 × 2√2; a corner cut: an equilateral triangle.
  EXPECT_NEAR(cube.SectionWithPlane(Plane(P3d(0, 0, 0), V3d(1, -1, 0))).Area(), 4 * std::sqrt(2.0), 1e-12);
  const SolidSection corner = cube.SectionWithPlane(Plane(P3d(1, 0, 0), V3d(1, 1, 1)));
  EXPECT_NEAR(corner.Area(), std::sqrt(3.0) / 2, 1e-12);
  // Missing: nothing. Touching in a face: the face when the solid lies behind the plane (the side
  // its normal points away from), nothing when it lies in front.
  EXPECT_TRUE(cube.SectionWithPlane(Plane(P3d(0, 0, 5), V3d(0, 0, 1))).IsEmpty());
  EXPECT_NEAR(cube.SectionWithPlane(Plane(P3d(0, 0, 2), V3d(0, 0, 1))).Area(), 4, 1e-12);
  EXPECT_TRUE(cube.SectionWithPlane(Plane(P3d(0, 0, 0), V3d(0, 0, 1))).IsEmpty());
}

TEST(SolidSection, HolesRunTheOtherWay) {
  const Solid frame = BoxSolid(P3d(0, 0, 0), P3d(3, 3, 1)) - BoxSolid(P3d(1, 1, -1), P3d(2, 2, 2));
  const SolidSection s = frame.SectionWithPlane(Plane(P3d(0, 0, 0.5), V3d(0, 0, 1)));
  ASSERT_EQ(s.NumberOfLoops(), 2);
  EXPECT_NEAR(s.Area(), 8, 1e-12);
  Frame drawn;
  {
    ScopedFrame scoped(drawn);
    s.ShadeWithContour(Yellow, Black, THIN);
  }
  ASSERT_EQ(drawn.Size(), 3u);  // the cut face and its two loops
  const auto& face = std::get<Mesh>(drawn.items[0]);
  Real area = 0;
  for (std::size_t k = 0; k < face.indices.size(); k += 3) {
    const P3d &a = face.vertices[face.indices[k]], &b = face.vertices[face.indices[k + 1]], &c = face.vertices[face.indices[k + 2]];
    area += ((b - a) ^ (c - a)).z / 2;  // counter-clockwise: positive
  }
  EXPECT_NEAR(area, 8, 1e-12);
}

TEST(SolidSection, TorusCutThroughItsAxis) {
  Torus torus;
  torus.Def(Blue, Origin, 2, 0.5);
  Solid t;
  t.Def(Blue, torus, MeshTolerance::Length(0.001));
  const SolidSection s = t.SectionWithPlane(Plane(Origin, V3d(0, 1, 0)));
  ASSERT_EQ(s.NumberOfLoops(), 2);  // the two discs of the tube
  EXPECT_NEAR(s.Area(), 2 * PI * 0.25, 0.01);
  const SolidSection ring = t.SectionWithPlane(Plane(Origin, V3d(0, 0, 1)));
  ASSERT_EQ(ring.NumberOfLoops(), 2);  // the annulus: an outer loop and a hole
  EXPECT_NEAR(ring.Area(), PI * (2.5 * 2.5 - 1.5 * 1.5), 0.05);
}

TEST(SolidSection, SplitByPlaneGivesTwoValidParts) {
  Sphere sphere;
  sphere.Def(Gray, Origin, 1);
  Solid s;
  s.Def(Gray, sphere, MeshTolerance::Length(0.002));
  Solid front, back;
  const Plane plane(P3d(0, 0, 0.3), V3d(0.2, 0.1, 1));
  s.SplitByPlane(plane, front, back);
  ExpectValid(front);
  ExpectValid(back);
  EXPECT_NEAR(front.Volume() + back.Volume(), s.Volume(), 1e-9);
  for (const P3d& p : front.Mesh().vertices) EXPECT_GE(plane.OrientedDistance(p), -1e-9);
  for (const P3d& p : back.Mesh().vertices) EXPECT_LE(plane.OrientedDistance(p), 1e-9);
  // The cut face of each part is the section's area.
  const Real cut = s.SectionWithPlane(plane).Area();
  EXPECT_NEAR(front.Area() + back.Area() - s.Area(), 2 * cut, 1e-9);
  // A plane that misses: one part is the solid, the other empty.
  s.SplitByPlane(Plane(P3d(0, 0, 5), V3d(0, 0, 1)), front, back);
  EXPECT_TRUE(front.IsEmpty());
  EXPECT_NEAR(back.Volume(), s.Volume(), 1e-12);
}

}  // namespace
}  // namespace og
