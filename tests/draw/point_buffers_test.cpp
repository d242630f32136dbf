#include <gtest/gtest.h>

#include "og/draw/frame.h"
#include "og/draw/point_buffers.h"

namespace og {
namespace {

std::vector<P3d> Chain(std::size_t n) {
  std::vector<P3d> points;
  for (std::size_t i = 0; i < n; ++i) points.emplace_back(static_cast<Real>(i), 0.5 * static_cast<Real>(i), 0);
  return points;
}

TEST(PointBuffers, HandsBackTheStorageItKept) {
  PointBuffers buffers;
  std::vector<P3d> big = Chain(10000);
  const P3d* storage = big.data();
  buffers.Keep(std::move(big));
  ASSERT_EQ(buffers.SpareCount(), 1u);
  std::vector<P3d> taken = buffers.Take(9000);
  EXPECT_EQ(taken.data(), storage);
  EXPECT_TRUE(taken.empty()) << "a spare comes back empty";
  EXPECT_GE(taken.capacity(), 10000u);
  EXPECT_EQ(buffers.SpareCount(), 0u);
}

TEST(PointBuffers, SmallChainsAndTooLargeRequestsGetFreshStorage) {
  PointBuffers buffers;
  buffers.Keep(Chain(10));
  EXPECT_EQ(buffers.SpareCount(), 0u) << "small chains are not worth keeping";
  buffers.Keep(Chain(5000));
  const std::vector<P3d> larger = buffers.Take(20000);
  EXPECT_GE(larger.capacity(), 20000u);
  EXPECT_EQ(buffers.SpareCount(), 1u) << "the spare that does not fit stays";
}

TEST(PointBuffers, TakesTheSmallestSpareThatFits) {
  PointBuffers buffers;
  std::vector<P3d> large = Chain(50000), medium = Chain(8000);
  const P3d* medium_storage = medium.data();
  buffers.Keep(std::move(large));
  buffers.Keep(std::move(medium));
  EXPECT_EQ(buffers.Take(6000).data(), medium_storage);
}

TEST(PointBuffers, KeepsAtMostTheLargestSpares) {
  PointBuffers buffers;
  for (std::size_t i = 0; i < PointBuffers::kMaximumSpares + 5; ++i) buffers.Keep(Chain(5000 + 100 * i));
  EXPECT_EQ(buffers.SpareCount(), PointBuffers::kMaximumSpares);
  EXPECT_GE(buffers.Take(5000 + 100 * (PointBuffers::kMaximumSpares + 4)).capacity(),
            5000 + 100 * (PointBuffers::kMaximumSpares + 4));
}

TEST(Frame, ClearLeavesPolylineStorageForTheNextFrame) {
  Frame frame;
  const Style style{Black, 1};
  std::vector<P3d> points = frame.NewPoints(20000);
  points = Chain(20000);
  const P3d* storage = points.data();
  frame.AddPolyline(std::move(points), false, style);
  frame.Clear();
  EXPECT_EQ(frame.Size(), 0u);
  std::vector<P3d> again = frame.NewPoints(20000);
  EXPECT_EQ(again.data(), storage);
  EXPECT_TRUE(again.empty());
}

TEST(Frame, ACopyHasTheItemsButNotTheSpares) {
  Frame frame;
  frame.AddPolyline(Chain(6000), false, Style{Red, 2});
  Frame copy = frame;
  ASSERT_EQ(copy.Size(), 1u);
  EXPECT_EQ(std::get<Polyline>(copy.items[0]).points.size(), 6000u);
  frame.Clear();
  EXPECT_EQ(frame.buffers.SpareCount(), 1u);
  copy = frame;
  EXPECT_EQ(copy.buffers.SpareCount(), 0u);
}

}  // namespace
}  // namespace og
