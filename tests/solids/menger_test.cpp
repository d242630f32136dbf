// The Menger sponge of depth 3, built as Manifold's sample builds it (the unit cube minus three
// copies of a carpet of square bars, the copies turned by 90°): coplanar faces everywhere, which
// the fast kernel's rounded intersection points get wrong and the exact constructions get right.
#include <gtest/gtest.h>

#include <cmath>

#include "../../src/solids/mesh_kernel.h"
#include "og/geo3d/surf_of_revol.h"
#include "solid_tools.h"

namespace og {
namespace {

TEST(MengerSponge, DepthThreeHasGenus1409AndIsValid) {
  const Solid sponge = test::MengerSponge(3);
  EXPECT_EQ(sponge.Genus(), 1409);
  EXPECT_EQ(sponge.NumberOfPieces(), 1);
  EXPECT_NEAR(sponge.Volume(), std::pow(20.0 / 27, 3), 1e-9);  // 20 of 27 cubes kept, three times
  test::ExpectValid(sponge);
}

// The first difference, the cube minus the bars along z, meets coplanar faces only where every
// intersection point lies on the solids' grid: exact in doubles, so the step stays on doubles
// without a check. The sphere minus a moved copy has rounded points, and is checked.
TEST(MengerSponge, IntersectionPointsExactInDoublesKeepTheStepOnDoubles) {
  std::vector<Solid> pieces;
  test::CarpetHoles(pieces, 1, 0, 0, 1, 3);
  Solid holes;
  for (const Solid& h : pieces) holes += h;
  const Solid carpet = test::BoxSolid(P3d(-0.5, -0.5, -0.5), P3d(0.5, 0.5, 0.5)) - holes;
  const solids_detail::BooleanTimes times = solids_detail::LastBooleanTimes();
  EXPECT_FALSE(times.used_exact);
  EXPECT_EQ(times.rounded_points, 0u);
  EXPECT_EQ(carpet.Genus(), 1 + 8 + 64);  // a hole through the cube for every bar
  EXPECT_NEAR(carpet.Volume(), 1 - (1.0 / 9 + 8.0 / 81 + 64.0 / 729), 1e-9);
  test::ExpectValid(carpet);

  Sphere ball;
  ball.Def(Gray, Origin, 1);
  Solid a;
  a.Def(Gray, ball, MeshTolerance::Length(0.01));
  Solid b = a;
  b.Translate(0.5, 0.5, 0.5);
  const Solid d = a - b;
  EXPECT_GT(solids_detail::LastBooleanTimes().rounded_points, 0u);
  test::ExpectValid(d);
}

TEST(MengerSponge, ShallowerDepths) {
  const int genus[] = {5, 81};
  for (int depth = 1; depth <= 2; ++depth) {
    const Solid sponge = test::MengerSponge(depth);
    EXPECT_EQ(sponge.Genus(), genus[depth - 1]) << depth;
    EXPECT_NEAR(sponge.Volume(), std::pow(20.0 / 27, depth), 1e-9) << depth;
    test::ExpectValid(sponge);
  }
}

}  // namespace
}  // namespace og
