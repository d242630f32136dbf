#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "og/draw/frame.h"

namespace og {
namespace {

const Real kNan = std::nan("");

TEST(Frame, APolylineHasAGapAtEachPointThatIsNotFinite) {
  Frame frame;
  const Style style{Black, 1};
  // Two runs of finite points (0–2 and 4–5), a lone finite point (7) that makes no line, and the
  // closed loop opened at its gaps.
  frame.AddPolyline({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {kNan, 0, 0}, {4, 0, 0}, {5, 0, 0}, {INFINITY, 0, 0}, {7, 0, 0},
                     {0, kNan, 0}},
                    true, style);
  ASSERT_EQ(frame.items.size(), 2u);
  const auto& first = std::get<Polyline>(frame.items[0]);
  const auto& second = std::get<Polyline>(frame.items[1]);
  EXPECT_EQ(first.points, (std::vector<P3d>{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}));
  EXPECT_EQ(second.points, (std::vector<P3d>{{4, 0, 0}, {5, 0, 0}}));
  EXPECT_FALSE(first.closed);
  EXPECT_FALSE(second.closed);
  // All points finite: one polyline, closed as asked.
  frame.AddPolyline({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, true, style);
  ASSERT_EQ(frame.items.size(), 3u);
  EXPECT_TRUE(std::get<Polyline>(frame.items[2]).closed);
  // Nothing finite: nothing recorded.
  frame.AddPolyline({{kNan, 0, 0}, {0, kNan, 0}}, false, style);
  EXPECT_EQ(frame.items.size(), 3u);
}

TEST(Frame, AFilledAreaWithAPointThatIsNotFiniteIsNotRecorded) {
  Frame frame;
  const Style style{Gray, 0};
  frame.AddPolygon({{0, 0, 0}, {1, 0, 0}, {0, kNan, 0}}, style);
  frame.AddPolygon({{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}}, {{1, 1, 0}, {2, 1, 0}, {1, -INFINITY, 0}}}, style);
  EXPECT_TRUE(frame.items.empty());
  frame.AddPolygon({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, style);
  EXPECT_EQ(frame.items.size(), 1u);
}

}  // namespace
}  // namespace og
