// The free-form surface scenes, read off their frames: the exact torus and sphere patch, the
// pipe at its radius, the Frenet frame facing the helix's axis, the manipulator's keys, closed grids.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "og/app/scene_state.h"
#include "scene_tools.h"

namespace og {
namespace {

using namespace scene_tools;

std::vector<const Mesh*> Meshes(const Frame& frame, const Color& col) {
  std::vector<const Mesh*> meshes;
  for (const auto& item : frame.items)
    if (const auto* m = std::get_if<Mesh>(&item))
      if (m->style.color == col) meshes.push_back(m);
  return meshes;
}

Real TorusDistance(const P3d& p, Real R, Real r) { return std::fabs(std::hypot(std::hypot(p.x, p.y) - R, p.z) - r); }

TEST(FreeformScenes, TheNurbsTorusIsExactAtItsWeightsAndDeformedAtOthersAndAlwaysClosed) {
  SceneRunner runner = Runner("nurbs_surf");
  runner.Start();
  for (int k : {1, 60}) {
    const Frame& frame = runner.DrawFrame(k);
    const auto meshes = Meshes(frame, Yellow);
    ASSERT_EQ(meshes.size(), 1u);
    const Mesh& m = *meshes[0];
    ASSERT_EQ(m.vertices.size(), 73u * 37u);
    Real worst = 0;
    for (const P3d& p : m.vertices) worst = std::max(worst, TorusDistance(p, 6, 2));
    if (k == 1) {
      EXPECT_LT(worst, 1e-12 * 8) << "weights √2/2: the exact torus";
    } else {
      EXPECT_GT(worst, 0.1) << "frame " << k << ": other weights, another surface";
    }
    // A clean closed grid: the seams repeat their first row and column bit for bit.
    for (int j = 0; j < 37; ++j) EXPECT_EQ(m.vertices[j], m.vertices[72 * 37 + j]);
    for (int i = 0; i < 73; ++i) EXPECT_EQ(m.vertices[i * 37], m.vertices[i * 37 + 36]);
  }
}

TEST(FreeformScenes, TheRationalPatchLiesOnTheSphereAndThePolynomialOneDoesNot) {
  SceneRunner runner = Runner("rat_bezier_surface");
  runner.Start();
  const Frame& frame = runner.DrawFrame(1);
  const auto exact = Meshes(frame, Yellow), approx = Meshes(frame, Orange);
  ASSERT_EQ(exact.size(), 1u);
  ASSERT_EQ(approx.size(), 1u);
  Real on = 0, off = 0;
  for (const P3d& p : exact[0]->vertices) on = std::max(on, std::fabs(p.Distance(P3d(0, -6.5, 0)) - 5));
  for (const P3d& p : approx[0]->vertices) off = std::max(off, std::fabs(p.Distance(P3d(0, 6.5, 0)) - 5));
  EXPECT_LT(on, 1e-12 * 10);
  EXPECT_GT(off, 0.3);
}

TEST(FreeformScenes, ThePipeRoundTheKnotKeepsItsRadius) {
  SceneRunner runner = Runner("tube_knot");
  runner.Start();
  const Frame& frame = runner.DrawFrame(1);
  const auto meshes = Meshes(frame, Orange);
  ASSERT_EQ(meshes.size(), 1u);
  const Mesh& m = *meshes[0];
  constexpr int kColumns = 49;  // round the tube
  ASSERT_EQ(m.vertices.size(), 361u * kColumns);
  for (int i = 0; i < 361; ++i) {
    const Real t = 2 * PI * i / 360;
    const P3d c(2 * (std::sin(t) + 2 * std::sin(2 * t)), 2 * (std::cos(t) - 2 * std::cos(2 * t)), -2 * std::sin(3 * t));
    for (int j = 0; j < kColumns; ++j) ASSERT_NEAR(m.vertices[i * kColumns + j].Distance(c), 0.8, 1e-9) << i << ", " << j;
  }
  for (int j = 0; j < kColumns; ++j) EXPECT_EQ(m.vertices[j], m.vertices[360 * kColumns + j]);  // closed, bit for bit
}

TEST(FreeformScenes, TheFrenetFrameFacesTheHelixAxisAndTheRotationMinimizingOneDoesNot) {
  SceneRunner runner = Runner("sweep_frames");
  runner.Start();
  for (int k : {1, 50, 120}) {
    const Frame& frame = runner.DrawFrame(k);
    std::vector<const Polyline*> arrows;
    for (const auto& item : frame.items)
      if (const auto* l = std::get_if<Polyline>(&item))
        if (l->style.color == Red && l->points.size() == 2) arrows.push_back(l);
    ASSERT_EQ(arrows.size(), 2u);
    // e1 of the Frenet frame (left, axis x = −5.5) is the principal normal: toward the axis.
    const V3d frenet = arrows[0]->points[1] - arrows[0]->points[0];
    const P3d o = arrows[0]->points[0];
    const V3d to_axis = V3d(-5.5 - o.x, -o.y, 0).Normalized();
    EXPECT_NEAR(frenet.Normalized() * to_axis, 1, 1e-9) << "frame " << k;
    const V3d rmf = arrows[1]->points[1] - arrows[1]->points[0];
    const P3d q = arrows[1]->points[0];
    const V3d to_right_axis = V3d(5.5 - q.x, -q.y, 0).Normalized();
    if (k > 1) {
      EXPECT_LT(rmf.Normalized() * to_right_axis, 0.99) << "frame " << k;
    }
  }
}

TEST(FreeformScenes, TheManipulatorMovesTheActiveControlPointWithTheKeys) {
  SceneRunner runner = Runner("bezier_manip3d");
  runner.Start();
  auto draw_with = [&](int key) { return DrawWithKey(runner, key); };
  auto active = [&](const Frame& f) {
    const auto red = Meshes(f, Red);
    return red.size() == 1 ? MarkCentre(*red[0]) : P3d(NAN, NAN, NAN);
  };
  EXPECT_LE(active(runner.Draw()).Distance(P3d(-1.5, -1.5, 4)), 1e-12);
  EXPECT_LE(active(draw_with('u')).Distance(P3d(-1.5, -1.5, 4.25)), 1e-12);
  EXPECT_LE(active(draw_with('r')).Distance(P3d(-1.25, -1.5, 4.25)), 1e-12);
  draw_with('I');  // increment 0.5
  EXPECT_LE(active(draw_with('b')).Distance(P3d(-1.25, -1, 4.25)), 1e-12);
  EXPECT_LE(active(draw_with('+')).Distance(P3d(-1.5, 1.5, 4)), 1e-12);  // the next point of the row
  EXPECT_EQ(Meshes(runner.Draw(), Blue).size(), 16u);
  EXPECT_EQ(Meshes(draw_with('E'), Blue).size(), 20u);  // degree 4 in v: 4 × 5 points
}

TEST(FreeformScenes, TheLoftedVaseAndTheClosedNubsSurfaceHaveClosedGrids) {
  for (const char* scene : {"lofting", "nubs_surf"}) {
    SceneRunner runner = Runner(scene);
    runner.Start();
    const Frame& frame = runner.DrawFrame(1);
    const Mesh* m = nullptr;
    for (const auto& item : frame.items)
      if (const auto* mesh = std::get_if<Mesh>(&item))
        if (mesh->vertices.size() > 1000) m = mesh;
    ASSERT_NE(m, nullptr) << scene;
    const int n2 = 81, n1 = static_cast<int>(m->vertices.size()) / n2;  // both scenes shade 81 columns
    for (int i = 0; i < n1; ++i) EXPECT_EQ(m->vertices[i * n2], m->vertices[i * n2 + n2 - 1]) << scene << " row " << i;
  }
}

}  // namespace
}  // namespace og
