// The spline scenes of handbook 2.6, read off their frames: Monte Carlo scores that never grow,
// the keys of the Bézier manipulator, the osculating circles of the GC² transition.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/app/scene_state.h"
#include "og/curves/bezier_curve.h"
#include "og_command.h"
#include "scene_tools.h"

namespace og {
namespace {

using namespace scene_tools;

// The number printed after `label` in the frame's text, NaN when there is none.
Real Printed(const Frame& frame, const std::string& label) {
  for (const auto& item : frame.items)
    if (const auto* t = std::get_if<Text>(&item))
      if (t->text.rfind(label, 0) == 0) return std::stod(t->text.substr(label.size()));
  return std::nan("");
}

void ExpectScoresNeverIncrease(const char* scene, const char* label, int frames) {
  SceneRunner runner = Runner(scene);
  runner.Start();
  Real previous = Printed(runner.Draw(), label);
  ASSERT_TRUE(std::isfinite(previous)) << scene;
  const Real first = previous;
  for (int k = 2; k <= frames; ++k) {
    runner.Advance();
    const Real score = Printed(runner.Draw(), label);
    ASSERT_LE(score, previous) << scene << " frame " << k;
    previous = score;
  }
  EXPECT_LT(previous, 0.5 * first) << scene << ": the search should have made progress";
}

TEST(SplineScenes, EdgeOrthogonalScoreNeverIncreases) { ExpectScoresNeverIncrease("edge_orthogonal", "Score = ", 600); }

TEST(SplineScenes, BezierApproxScoreNeverIncreases) { ExpectScoresNeverIncrease("bezier_approx", "score = ", 1000); }

TEST(SplineScenes, BezierManipulatorFollowsTheHandbooksKeys) {
  SceneRunner runner = Runner("bezier_manip");
  runner.Start();
  auto draw_with = [&](int key) { return DrawWithKey(runner, key); };
  auto active = [&](const Frame& f) { return Marks(f, Red, 0.3).at(0); };
  EXPECT_TRUE(active(runner.Draw()).IsNear(P2d(-10, -7), 1e-12));
  EXPECT_TRUE(active(draw_with('u')).IsNear(P2d(-10, -6.9), 1e-12));
  EXPECT_TRUE(active(draw_with('r')).IsNear(P2d(-9.9, -6.9), 1e-12));
  draw_with('I');  // increment 0.2
  EXPECT_TRUE(active(draw_with('d')).IsNear(P2d(-9.9, -7.1), 1e-12));
  draw_with('i');
  draw_with('i');  // increment 0.05
  EXPECT_TRUE(active(draw_with('l')).IsNear(P2d(-9.95, -7.1), 1e-12));
  EXPECT_TRUE(active(draw_with('+')).IsNear(P2d(-8, 4), 1e-12));
  EXPECT_TRUE(active(draw_with('-')).IsNear(P2d(-9.95, -7.1), 1e-12));
  EXPECT_TRUE(active(draw_with('-')).IsNear(P2d(10, -7), 1e-12));  // wraps to the last point
  EXPECT_EQ(Marks(runner.Draw(), Blue, 0.15).size(), 4u);
  EXPECT_EQ(Marks(draw_with('e'), Blue, 0.15).size(), 5u);
  // 'p' prints the control polygon to standard output.
  testing::internal::CaptureStdout();
  draw_with('p');
  const std::string printed = testing::internal::GetCapturedStdout();
  EXPECT_NE(printed.find("(-9.95, -7.1)"), std::string::npos) << printed;
  EXPECT_NE(printed.find("(10, -7)"), std::string::npos) << printed;
}

TEST(SplineScenes, Gc2TransitionSharesTheOsculatingCirclesOfBothCurves) {
  SceneRunner runner = Runner("gc_2-continuity");
  runner.Start();
  const Frame& frame = runner.Draw();
  std::vector<CircleArc> circles;
  for (const auto& item : frame.items)
    if (const auto* a = std::get_if<CircleArc>(&item))
      if (!a->filled && a->style.color == Orange) circles.push_back(*a);
  ASSERT_EQ(circles.size(), 2u);
  // The scene's curves c and d (their control points from the scene file).
  BezierCurve2d c, d;
  c.Def(Black, 50, {{-11, -4}, {-9, 3}, {-6, -2}, {-3, 0}});
  d.Def(Black, 50, {{4, 1}, {7, -1}, {9, 5}, {11, -3}});
  const Circ2d kc = c.OsculatingCircle(Black, 1), kd = d.OsculatingCircle(Black, 0);
  EXPECT_TRUE(circles[0].center.IsNear(kc.GetCenter(), 1e-9));
  EXPECT_NEAR(circles[0].radius, kc.GetRadius(), 1e-9);
  EXPECT_TRUE(circles[1].center.IsNear(kd.GetCenter(), 1e-9));
  EXPECT_NEAR(circles[1].radius, kd.GetRadius(), 1e-9);
}

// A user's scene with a knot vector that decreases: one line on stderr naming the scene, the
// curve and the rule, a non-zero status, and no picture.
TEST(SplineScenes, BadKnotsInAUsersSceneAreOneLineError) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::temp_directory_path() / ("og_spline_test_" + std::to_string(getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  std::ofstream(folder / "bad_knots.cpp") << R"(#include "opengeom.h"
#include "defaults2d.h"
NUBS2d Spline;
void Scene::Init( )
{
  P2d P[4] = { P2d( 0, 0 ), P2d( 1, 2 ), P2d( 3, 2 ), P2d( 4, 0 ) };
  Real T[7] = { 0, 0, 0, 2, 1, 1, 1 };
  Spline.Def( Black, 100, 7, T, 4, P );
}
void Scene::Draw( ) { Spline.Draw( THIN ); }
)";
  const fs::path png = folder / "bad_knots.png";
  og_command::ExpectOneLineError(
      og_command::Og("run '" + (folder / "bad_knots.cpp").string() + "' --render --out '" + png.string() + "'"),
      "og: error: bad_knots.cpp: Scene::Init in frame 1: NUBS2d::Def: the knots must not decrease");
  EXPECT_FALSE(fs::exists(png));
  fs::remove_all(folder);
}

}  // namespace
}  // namespace og
