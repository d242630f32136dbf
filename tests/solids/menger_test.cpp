// The Menger sponge of depth 3, built as Manifold's sample builds it (the unit cube minus three
// copies of a carpet of square bars, the copies turned by 90°): coplanar faces everywhere, which
// the fast kernel's rounded intersection points get wrong and the exact constructions get right.
#include <gtest/gtest.h>

#include <cmath>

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
