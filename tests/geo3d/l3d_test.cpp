// L3d: points 1..n, the motions (distances to the rotation axis and lengths are kept), and drawing
// as polylines a little in front of surfaces, broken where a point is not finite.
#include "og/geo3d/l3d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/drawing3d.h"
#include "og/geo3d/rot_matrix.h"
#include "og/geo3d/str_l3d.h"

namespace og {
namespace {

L3d Helix(int n) {
  L3d line;
  line.Def(Blue, n);
  for (int i = 1; i <= n; ++i) line[i] = P3d(3 * std::cos(0.1 * i), 3 * std::sin(0.1 * i), 0.2 * i);
  return line;
}

TEST(L3d, PointsCountFromOneAndOutOfRangeIsAnError) {
  L3d line = Helix(5);
  EXPECT_EQ(line.Size(), 5);
  EXPECT_DOUBLE_EQ(line[5].z, 1.0);
  try {
    line[6];
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "L3d: index 6 is out of range 1..5");
  }
  EXPECT_THROW(line[0], Error);
  EXPECT_THROW(line.Def(Red, -1), Error);
}

TEST(L3d, MotionsKeepLengthsAndDistancesToTheAxis) {
  L3d line = Helix(40);
  const Real length = line.Length();
  const StrL3d axis(P3d(1, 2, 0), V3d(1, 1, 1));
  std::vector<Real> distances;
  for (const P3d& p : line.Points()) distances.push_back(axis.Distance(p));
  line.Rotate(axis, 37);
  EXPECT_NEAR(line.Length(), length, 1e-12);
  for (int i = 1; i <= line.Size(); ++i) EXPECT_NEAR(axis.Distance(line[i]), distances[static_cast<std::size_t>(i - 1)], 1e-12);
  line.Rotate(axis, -37);
  EXPECT_NEAR((line[7] - Helix(40)[7]).Length(), 0, 1e-12);

  RotMatrix m;
  m.Def(Arc(90), Zdir);  // a quarter turn about z: (x, y, z) → (−y, x, z)
  const P3d before = line[3];
  line.MatrixMult(m).Translate(0, 0, 1);
  EXPECT_NEAR(line[3].x, -before.y, 1e-12);
  EXPECT_NEAR(line[3].y, before.x, 1e-12);
  EXPECT_NEAR(line[3].z, before.z + 1, 1e-12);
  EXPECT_NEAR(line.Length(), length, 1e-12);
}

TEST(L3d, DrawsOneChainWithTheLineOffsetAndBreaksAtNaN) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  ScopedFrame scope(frame);
  L3d line = Helix(10);
  line.Draw(MEDIUM);
  ASSERT_EQ(frame.items.size(), 1u);
  const auto& drawn = std::get<Polyline>(frame.items[0]);
  EXPECT_EQ(drawn.points.size(), 10u);
  EXPECT_FALSE(drawn.closed);
  EXPECT_FLOAT_EQ(drawn.style.weight, static_cast<float>(MEDIUM));
  EXPECT_FLOAT_EQ(drawn.style.offset, static_cast<float>(DefaultOffset()));
  EXPECT_EQ(drawn.style.color, Blue);

  frame.items.clear();
  line[4] = P3d(std::numeric_limits<Real>::quiet_NaN(), 0, 0);
  line.Draw(Red, THIN, 0);
  ASSERT_EQ(frame.items.size(), 2u);  // points 1–3 and 5–10
  EXPECT_EQ(std::get<Polyline>(frame.items[0]).points.size(), 3u);
  EXPECT_EQ(std::get<Polyline>(frame.items[1]).points.size(), 6u);
  EXPECT_FLOAT_EQ(std::get<Polyline>(frame.items[1]).style.offset, 0.0f);
}

}  // namespace
}  // namespace og
