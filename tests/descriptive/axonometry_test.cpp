// Axonometry and Pohlke's theorem.
#include "og/descriptive/axonometry.h"

#include <gtest/gtest.h>

#include <random>

#include "og/core/error.h"

namespace og {
namespace {

TEST(Axonometry, AnOrthogonalProjectionIsRecognised) {
  // The normal projection onto the plane normal to w, in an orthonormal basis of that plane.
  std::mt19937 rng(1);
  std::uniform_real_distribution<Real> u(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    const V3d w = V3d(u(rng), u(rng), u(rng)).Normalized();
    const V3d r = (w ^ V3d(0.3, 0.2, 1)).Normalized(), t = w ^ r;  // r, t, w right-handed
    const Real scale = 2.5;
    Axonometry a;
    a.Def(P2d(1, 2), P2d(1, 2) + scale * V2d(r.x, t.x), P2d(1, 2) + scale * V2d(r.y, t.y), P2d(1, 2) + scale * V2d(r.z, t.z));
    EXPECT_NEAR(a.RayAngle(), 90, 1e-5) << "trial " << trial;  // √ of rounding errors
    EXPECT_NEAR(a.Scale(), scale, 1e-12) << "trial " << trial;
    EXPECT_TRUE(a.IsOrthogonal(1e-12)) << "trial " << trial;
    // The rays run from the viewer (on the side of w) into the scene.
    EXPECT_NEAR((a.ProjectionDirection() + w).Length(), 0, 1e-12) << "trial " << trial;
  }
}

TEST(Axonometry, TheCabinetProjectionHasRaysAtArctanTwo) {
  // y and z in true size, x receding at 45° shortened to one half.
  Axonometry a;
  const P2d O(0, 0);
  a.Def(O, O + 0.5 * V2d(-std::cos(Arc(45)), -std::sin(Arc(45))), O + V2d(1, 0), O + V2d(0, 1));
  EXPECT_NEAR(a.RayAngle(), Deg(std::atan(2.0)), 1e-12);
  EXPECT_NEAR(a.Scale(), 1, 1e-12);
  EXPECT_FALSE(a.IsOrthogonal());
  // Every point moves along the ray direction without changing its image.
  const P3d P(0.3, -1.2, 2);
  EXPECT_TRUE(a.Image(P + 3.7 * a.ProjectionDirection()).IsNear(a.Image(P), 1e-12));
}

TEST(Axonometry, TheViewReproducesThePicture) {
  Axonometry a;
  a.Def(P2d(0, 0), P2d(-0.6, -0.5), P2d(0.9, -0.3), P2d(0.1, 1));
  V3d d, r, t;
  a.View(d, r, t);
  std::mt19937 rng(3);
  std::uniform_real_distribution<Real> u(-4, 4);
  for (int trial = 0; trial < 50; ++trial) {
    const P3d P(u(rng), u(rng), u(rng));
    const P2d image = a.Image(P);
    // P = x r + y t + c d with (x, y) the picture's coordinates.
    const V3d rest = P.ToVector() - image.x * r - image.y * t;
    EXPECT_LT((rest ^ d).Length(), 1e-12 * (1 + rest.Length()));
  }
  EXPECT_LT((r ^ t) * d, 0);  // the viewer sees the picture counter-clockwise from r to t
}

TEST(Axonometry, BadInputNamesTheRule) {
  Axonometry a;
  try {
    a.Def(P2d(0, 0), P2d(1, 1), P2d(2, 2), P2d(-1, -1));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("Axonometry::Def: the three axis images lie on one line"), std::string::npos);
  }
}

}  // namespace
}  // namespace og
