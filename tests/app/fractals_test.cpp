// The Koch-type fractals of handbook 2.4: point counts, lengths and dimension, read off the frames.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"

namespace og {
namespace {

std::vector<P3d> Teragon(SceneRunner& runner, int frame) {
  std::vector<P3d> points;
  for (const auto& item : runner.DrawFrame(frame).items)
    if (const auto* l = std::get_if<Polyline>(&item)) points.insert(points.end(), l->points.begin(), l->points.end());
  return points;
}

Real Length(const std::vector<P3d>& p) {
  Real sum = 0;
  for (std::size_t i = 1; i < p.size(); ++i) sum += p[i - 1].Distance(p[i]);
  return sum;
}

TEST(KochCurve, PointCountsAndLengthsFollowTheRecursion) {
  SceneRunner runner(*SceneRegistry::Instance().Find("koch_curve"));
  runner.Start();
  std::size_t expected = 2;
  for (int step = 0; step <= 8; ++step) {
    const auto points = Teragon(runner, step + 1);
    ASSERT_EQ(points.size(), expected) << "step " << step;  // p(n) = 4 p(n − 1) − 3
    EXPECT_NEAR(Length(points), 20 * std::pow(4.0 / 3, step), 1e-9 * Length(points)) << "step " << step;
    expected = 4 * expected - 3;
  }
  EXPECT_EQ(Teragon(runner, 10).size(), 65537u * 4 - 3);
}

TEST(KochCurve, RedrawingTheSameTeragonReusesTheFramesStorage) {
  SceneRunner runner(*SceneRegistry::Instance().Find("koch_curve"));
  const auto first = Teragon(runner, 8);  // step 7: 16,385 points
  const P3d* storage = std::get<Polyline>(runner.LastFrame().items[0]).points.data();
  runner.Draw();
  const auto& again = std::get<Polyline>(runner.LastFrame().items[0]).points;
  EXPECT_EQ(again.data(), storage) << "the second drawing writes into the first one's storage";
  EXPECT_EQ(again, first);
}

TEST(KochSnowflake, PerimeterIsThreeTimesFourThirdsToTheN) {
  SceneRunner runner(*SceneRegistry::Instance().Find("koch_snowflake"));
  runner.Start();
  const Real side = 5 * std::sqrt(3.0);  // the triangle inscribed in the circle of radius 5
  for (int step = 0; step <= 6; ++step)
    EXPECT_NEAR(Length(Teragon(runner, step + 1)), 3 * side * std::pow(4.0 / 3, step), 1e-9) << "step " << step;
}

TEST(KochCurve, BoxCountingDimensionIsLog4OverLog3) {
  SceneRunner runner(*SceneRegistry::Instance().Find("koch_curve"));
  runner.Start();
  const auto points = Teragon(runner, 9);  // step 8
  // Count the boxes of side s that hold points, for s = 20 / 3^k: N(s) ~ s^−D.
  std::vector<Real> log_n, log_inv_s;
  for (int k = 2; k <= 6; ++k) {
    const Real s = 20 / std::pow(3.0, k);
    std::set<std::pair<long, long>> boxes;
    for (const auto& p : points) boxes.insert({std::lround(std::floor((p.x + 10) / s + 1e-9)), std::lround(std::floor((p.y + 3) / s + 1e-9))});
    log_n.push_back(std::log(static_cast<Real>(boxes.size())));
    log_inv_s.push_back(std::log(1 / s));
  }
  // least-squares slope
  Real mx = 0, my = 0;
  for (std::size_t i = 0; i < log_n.size(); ++i) {
    mx += log_inv_s[i];
    my += log_n[i];
  }
  mx /= log_n.size();
  my /= log_n.size();
  Real sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < log_n.size(); ++i) {
    sxy += (log_inv_s[i] - mx) * (log_n[i] - my);
    sxx += Sqr(log_inv_s[i] - mx);
  }
  EXPECT_NEAR(sxy / sxx, std::log(4.0) / std::log(3.0), 0.05);
}

TEST(RandomKochFractal, RestartRepeatsTheSameRandomCurve) {
  for (const char* name : {"random_koch_fractal1", "random_koch_fractal2", "autumn_leaves"}) {
    SceneRunner runner(*SceneRegistry::Instance().Find(name));
    runner.Start();
    const auto first = Teragon(runner, 5);
    runner.Start();
    const auto again = Teragon(runner, 5);
    ASSERT_EQ(first.size(), again.size()) << name;
    for (std::size_t i = 0; i < first.size(); ++i) ASSERT_EQ(first[i], again[i]) << name;
  }
}

}  // namespace
}  // namespace og
