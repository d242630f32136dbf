// Boolean operations of solids: the volumes of overlapping, touching, identical and separate
// operands, and the validity of every result (CGAL's checks).
#include <gtest/gtest.h>

#include "og/geo3d/box.h"
#include "og/solids/solid.h"

namespace og {
namespace {

Solid Cube(const P3d& corner, Real side = 1, const Color& col = Gray) {
  Box b;
  b.Def(col, corner, corner + V3d(side, side, side));
  Solid s;
  s.Def(col, b);
  return s;
}

void ExpectValid(const Solid& s) {
  std::string why;
  EXPECT_TRUE(s.IsValid(&why)) << why;
  EXPECT_TRUE(s.IsClosed());
}

TEST(SolidBoolean, UnitCubesOverlappingByHalf) {
  const Solid a = Cube(P3d(0, 0, 0)), b = Cube(P3d(0.5, 0.5, 0.5));
  const Solid u = a + b, i = a * b, d = a - b;
  EXPECT_NEAR(u.Volume(), 1.875, 1e-12);
  EXPECT_NEAR(i.Volume(), 0.125, 1e-12);
  EXPECT_NEAR(d.Volume(), 0.875, 1e-12);
  for (const Solid* s : {&u, &i, &d}) ExpectValid(*s);
}

TEST(SolidBoolean, CubesSharingAFaceBecomeOneSolidOfGenusZero) {
  const Solid u = Cube(P3d(0, 0, 0)) + Cube(P3d(1, 0, 0));
  EXPECT_NEAR(u.Volume(), 2, 1e-12);
  EXPECT_EQ(u.Genus(), 0);
  EXPECT_EQ(u.NumberOfPieces(), 1);
  ExpectValid(u);
}

TEST(SolidBoolean, SolidMinusItselfIsEmpty) {
  const Solid a = Cube(P3d(0, 0, 0));
  EXPECT_TRUE((a - a).IsEmpty());
  EXPECT_NEAR((a + a).Volume(), 1, 1e-12);
  const Solid copy = Cube(P3d(0, 0, 0));
  EXPECT_TRUE((a - copy).IsEmpty());
  EXPECT_NEAR((a + copy).Volume(), 1, 1e-12);
  EXPECT_NEAR((a * copy).Volume(), 1, 1e-12);
  ExpectValid(a + copy);
}

}  // namespace
}  // namespace og
