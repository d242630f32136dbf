#include "og/projective/collineation2d.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo2d/texture_map.h"
#include "random_projective.h"

namespace og {
namespace {

std::string Show(const P2d& p) {
  std::ostringstream out;
  out << "(" << p.x << ", " << p.y << ")";
  return out.str();
}

bool ThreeCollinear(const P2d p[4]) {
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      for (int k = j + 1; k < 4; ++k)
        if (std::fabs(Cross(p[j] - p[i], p[k] - p[i])) < 1) return true;
  return false;
}

TEST(Collineation2d, FromFourPairsMapsThemAndKeepsCollinearity) {
  std::mt19937 rng(99);
  int done = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    P2d P[4], Q[4];
    for (int i = 0; i < 4; ++i) P[i] = test::RandomPoint(rng), Q[i] = test::RandomPoint(rng);
    if (ThreeCollinear(P) || ThreeCollinear(Q)) continue;
    // Keep both quadrangles convex in the same order, so no point of the segments goes to infinity.
    Collineation2d h;
    h.Def(P, Q);
    ++done;
    for (int i = 0; i < 4; ++i)
      ASSERT_TRUE(h.Map(P[i]).IsNear(Q[i], 1e-9)) << "trial " << trial << " pair " << i << ": " << Show(P[i]) << " → "
                                                  << Show(h.Map(P[i])) << " instead of " << Show(Q[i]);
    // Points of a line go to points of one line: the image of the line.
    const StrL2d line(P[0], P[1]);
    const StrL2d image = h.Map(line);
    for (Real t : {-3.0, -0.5, 0.25, 2.0, 7.0}) {
      const auto X = h.TryMap(line.InBetweenPoint(t));
      if (!X || X->Distance(Origin2d) > 1e4) continue;
      ASSERT_LT(image.Distance(*X), 1e-8 * (1 + X->Distance(Origin2d))) << "trial " << trial << " t=" << t;
    }
  }
  EXPECT_GT(done, 700);
}

TEST(Collineation2d, PerspectiveCollineationFixesAxisAndRaysThroughTheCentre) {
  const P2d Z(0, 8), P(1, 2), P1(1.5, -1);
  const StrL2d axis(P2d(-5, 0), V2d(1, 0.1));
  Collineation2d h;
  h.DefPerspective(Z, axis, P, P1);
  EXPECT_TRUE(h.Map(P).IsNear(P1, 1e-12));
  EXPECT_TRUE(h.Map(Z).IsNear(Z, 1e-12));
  for (Real t : {-3.0, 0.0, 4.0}) EXPECT_TRUE(h.Map(axis.InBetweenPoint(t)).IsNear(axis.InBetweenPoint(t), 1e-12));
  // A point goes along its ray from Z; a line and its image meet on the axis.
  const P2d X(-3, 3);
  const P2d X1 = h.Map(X);
  EXPECT_LT(std::fabs(Cross(X - Z, X1 - Z)), 1e-10);
  const StrL2d l(X, P), l1 = h.Map(l);
  EXPECT_LT(axis.Distance(*l.Intersection(l1)), 1e-9);
  // An elation: the centre on the axis.
  const P2d E = axis.InBetweenPoint(2);
  const P2d Q = E + V2d(0.3, 2), Q1 = E + V2d(0.6, 4);
  h.DefPerspective(E, axis, Q, Q1);
  EXPECT_TRUE(h.Map(Q).IsNear(Q1, 1e-12));
  const P2d Y(-2, 5), Y1 = h.Map(Y);
  EXPECT_LT(std::fabs(Cross(Y - E, Y1 - E)), 1e-10);  // along its line through the centre
  EXPECT_FALSE(Y1.IsNear(Y, 1e-3));
}

TEST(Collineation2d, ConicsGoToConics) {
  Conic circle;
  const Real d[6] = {1, 0, 1, 0, 0, -4};
  circle.Def(Black, 100, d);
  const P2d P[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, Q[4] = {{-2, -1}, {3, -1.5}, {1.5, 2}, {-1, 1.5}};
  Collineation2d h;
  h.Def(P, Q);
  const Conic image = h.Map(circle, Black);
  for (Real t = 0; t < 6.28; t += 0.3) {
    const auto X = h.TryMap(P2d(2 * std::cos(t), 2 * std::sin(t)));
    if (X) {
      EXPECT_TRUE(image.ContainsPoint(*X, 1e-9)) << "t=" << t;
    }
  }
}

TEST(Collineation2d, TexturesAreResampledThroughTheInverse) {
  // A 2 × 1 picture, red on the left and blue on the right, on [0, 2] × [0, 1], sheared.
  TextureMap map;
  map.Def(2, 1, {255, 0, 0, 255, 0, 0, 255, 255});
  Frame frame;
  frame.view.window = {-1, 5, -1, 3};
  ScopedFrame scoped(frame);
  const P2d P[4] = {{0, 0}, {2, 0}, {2, 1}, {0, 1}}, Q[4] = {{0, 0}, {4, 0}, {3, 2}, {1, 2}};
  Collineation2d h;
  h.Def(P, Q);
  h.ShadeWithTexture(map, 0, 2, 0, 1);
  ASSERT_EQ(frame.items.size(), 1u);
  const auto& image = std::get<PixelImage>(frame.items[0]);
  const auto sample = [&](const P2d& w) {
    const int i = static_cast<int>((w.x - image.x1) / (image.x2 - image.x1) * image.width);
    const int j = static_cast<int>((image.y2 - w.y) / (image.y2 - image.y1) * image.height);
    return image.Pixel(i, j);
  };
  EXPECT_EQ(sample(h.Map(P2d(0.4, 0.5)))[0], 255);  // red half
  EXPECT_EQ(sample(h.Map(P2d(1.6, 0.5)))[2], 255);  // blue half
  EXPECT_EQ(sample(P2d(0.2, 1.9))[3], 0);           // outside the trapezoid: transparent
}

TEST(Collineation2d, BadInputNamesTheRule) {
  const P2d collinear[4] = {{0, 0}, {1, 1}, {2, 2}, {0, 3}}, fine[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  Collineation2d h;
  try {
    h.Def(collinear, fine);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("Collineation2d::Def: three of the four points P are collinear"), std::string::npos) << e.what();
  }
  EXPECT_THROW(h.Def(fine, collinear), Error);
  EXPECT_THROW(h.DefPerspective(P2d(0, 5), StrL2d(P2d(0, 0), V2d(1, 0)), P2d(1, 1), P2d(3, 1)), Error);  // not on a ray
  // A point on the vanishing line has no image.
  const P2d Q[4] = {{0, 0}, {1, 0}, {3, 3}, {0, 1}};
  h.Def(fine, Q);
  const auto v = h.VanishingLine();
  ASSERT_TRUE(v.has_value());
  EXPECT_FALSE(h.TryMap(v->InBetweenPoint(0.5)).has_value());
  EXPECT_THROW(h.Map(v->InBetweenPoint(0.5)), Error);
}

}  // namespace
}  // namespace og
