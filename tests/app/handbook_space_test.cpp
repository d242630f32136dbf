// The theorems of the first 3D scenes, read off their frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/core/rand_num.h"
#include "og/geo3d/plane.h"
#include "og/render/cpu_renderer.h"
#include "scene_tools.h"

namespace og {
namespace {

using scene_tools::MarkCentre;

Real AngleAt(const P3d& p, const P3d& a, const P3d& b) {
  const V3d u = a - p, v = b - p;
  return Deg(std::acos(std::clamp((u * v) / (u.Length() * v.Length()), -1.0, 1.0)));
}

TEST(TorusAsLocus, EveryMeridianPointSeesABUnderGammaOr180MinusGamma) {
  SceneRunner runner(*SceneRegistry::Instance().Find("torus_as_locus1"));
  runner.Start();
  const P3d a(-4, 3, -3), b(4, 0, 3);
  for (int k : {1, 40}) {
    const Frame& frame = runner.DrawFrame(k);
    Real gamma = -1;
    int checked = 0;
    for (const auto& item : frame.items)
      if (const auto* t = std::get_if<Text>(&item)) gamma = std::atof(t->text.c_str() + std::string("γ=").size());
    ASSERT_GT(gamma, 0);
    for (const auto& item : frame.items) {
      const auto* l = std::get_if<Polyline>(&item);
      if (!l || !(l->style.color == Red) || !l->closed) continue;  // the meridian circles
      for (const P3d& p : l->points) {
        if (p.Distance(a) < 0.1 || p.Distance(b) < 0.1) continue;
        const Real seen = AngleAt(p, a, b);
        ASSERT_LT(std::min(std::fabs(seen - gamma), std::fabs(seen - (180 - gamma))), 1e-3) << "frame " << k;
        ++checked;
      }
    }
    EXPECT_GT(checked, 1000);
  }
}

TEST(TorusAsLocus2, TheShadedSurfaceIsTheLocusOfTheAngle) {
  SceneRunner runner(*SceneRegistry::Instance().Find("torus_as_locus2"));
  runner.Start();
  const P3d a(-4, 3, -3), b(4, 0, 3), c(3, 0, 5);
  const Real gamma = AngleAt(c, a, b);
  const Frame& frame = runner.DrawFrame(1);
  int checked = 0;
  for (const auto& item : frame.items)
    if (const auto* m = std::get_if<Mesh>(&item))
      if (m->style.color == Yellow) {
        EXPECT_TRUE(m->reflecting);
        EXPECT_EQ(m->normals.size(), m->vertices.size());  // smooth shading
        for (const P3d& p : m->vertices) {
          // the meridian is a spline through points of the circle A C B: close to it, not on it,
          // which near A and B, where the angle changes fastest, shows most
          if (p.Distance(a) < 1 || p.Distance(b) < 1) continue;
          const Real seen = AngleAt(p, a, b);
          ASSERT_LT(std::min(std::fabs(seen - gamma), std::fabs(seen - (180 - gamma))), 0.15);  // 6° point spacing
          ++checked;
        }
      }
  EXPECT_GT(checked, 4000);
}

TEST(ThreePlanes, TheMarkedPointLiesOnAllThreePlanes) {
  SceneRunner runner(*SceneRegistry::Instance().Find("three_planes"));
  runner.Start();
  const Frame& frame = runner.DrawFrame(1);
  std::vector<Plane> planes;
  P3d mark;
  bool found = false;
  for (const auto& item : frame.items)
    if (const auto* m = std::get_if<Mesh>(&item)) {
      if (m->style.color == Red) {  // the mark: a small sphere about the point
        mark = MarkCentre(*m);
        found = true;
      } else {
        planes.emplace_back(m->vertices[0], m->vertices[1], m->vertices[2]);
      }
    }
  ASSERT_TRUE(found);
  ASSERT_EQ(planes.size(), 3u);
  for (const Plane& p : planes) EXPECT_LT(p.Distance(mark), 1e-9);
}

TEST(Circumference3d, ThePrintedAngleIsTheAngleAtC) {
  SceneRunner runner(*SceneRegistry::Instance().Find("circumference3d"));
  runner.Start();
  const P3d a(-4, 3, -3), b(4, 0, 3);
  for (int k : {1, 100, 250}) {
    const Frame& frame = runner.DrawFrame(k);
    Real gamma = -1;
    P3d c;
    for (const auto& item : frame.items) {
      if (const auto* t = std::get_if<Text>(&item))
        if (t->text.rfind("γ=", 0) == 0) gamma = std::atof(t->text.c_str() + std::string("γ=").size());
      if (const auto* m = std::get_if<Mesh>(&item))
        if (m->style.color == Green) c = MarkCentre(*m);
    }
    EXPECT_NEAR(gamma, AngleAt(c, a, b), 6e-4) << "frame " << k;
  }
}


// Figure 1.7: C runs on the torus — the angle at C stays γ (or 180° − γ on the other arc), the
// angle under which every meridian point sees AB (TorusAsLocus above), so the torus stays.
TEST(TorusAsLocus1, CRunsOnTheTorus) {
  SceneRunner runner(*SceneRegistry::Instance().Find("torus_as_locus1"));
  runner.Start();
  const P3d a(-4, 3, -3), b(4, 0, 3), c0(3, 0, 5);
  const Real gamma = AngleAt(c0, a, b);
  int checked = 0;
  for (int k = 1; k <= 180; k += 7)
    for (const auto& item : runner.DrawFrame(k).items)
      if (const auto* m = std::get_if<Mesh>(&item))
        if (m->style.color == Green) {
          const Real seen = AngleAt(MarkCentre(*m), a, b);
          EXPECT_LT(std::min(std::fabs(seen - gamma), std::fabs(seen - (180 - gamma))), 1e-6) << "frame " << k;
          ++checked;
        }
  EXPECT_EQ(checked, 26);
}

// Figure 1.8: the triangle ABC is seen, not hidden inside the torus: its sides AC and BC show in
// the picture nearly as much as without the surface.
TEST(TorusAsLocus2, TheTriangleIsVisible) {
  SceneRunner runner(*SceneRegistry::Instance().Find("torus_as_locus2"));
  runner.Start();
  auto green_pixels = [](const Frame& frame) {
    static CpuRenderer cpu;
    const Image image = cpu.Render(frame, 640, 480);
    int n = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        const auto p = image.Pixel(x, y);
        n += p[1] > 100 && p[0] < 80 && p[2] < 90;  // the sides' green, not the yellow surface
      }
    return n;
  };
  for (int k : {1, 60, 120}) {
    Frame frame = runner.DrawFrame(k);
    const int with_surface = green_pixels(frame);
    std::erase_if(frame.items, [](const Primitive& p) { return std::holds_alternative<Mesh>(p) && std::get<Mesh>(p).style.color == Yellow; });
    const int without = green_pixels(frame);
    ASSERT_GT(without, 100);
    EXPECT_GT(with_surface, 0.7 * without) << "frame " << k;
  }
}

// Figure 2.32: the kinematic counter image of the coupler motion, whole from the first frame, is a
// closed curve of order four: no plane meets it in more than four points, and some in four; the
// point K of the frame's motion lies on it.
TEST(KinematicMap1, TheCounterImageIsAClosedCurveOfOrderFour) {
  SceneRunner runner(*SceneRegistry::Instance().Find("kinematic_map1"));
  runner.Start();
  for (int k : {1, 100, 250}) {
    const Frame& frame = runner.DrawFrame(k);
    std::vector<P3d> curve;
    P3d K;
    for (const auto& item : frame.items) {
      if (const auto* l = std::get_if<Polyline>(&item))
        if (l->style.color == DarkRed && l->points.size() > 300) curve = l->points;
      if (const auto* m = std::get_if<Mesh>(&item))
        if (m->style.color == Red) K = MarkCentre(*m);
    }
    ASSERT_EQ(curve.size(), 361u) << "frame " << k << ": one turn of the crank";
    EXPECT_LT(curve.front().Distance(curve.back()), 1e-6) << "closed";
    Real to_k = 1e9;
    for (const P3d& p : curve) to_k = std::min(to_k, p.Distance(K));
    EXPECT_LT(to_k, 1e-3) << "frame " << k;
    if (k != 1) continue;
    P3d lo = curve[0], hi = curve[0];
    for (const P3d& p : curve) {
      lo = P3d(std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z));
      hi = P3d(std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z));
    }
    RandNum r(0, 1);
    r.Seed(7);
    int most = 0;
    for (int i = 0; i < 3000; ++i) {
      V3d n(r() - 0.5, r() - 0.5, r() - 0.5);
      const P3d through(lo.x + r() * (hi.x - lo.x), lo.y + r() * (hi.y - lo.y), lo.z + r() * (hi.z - lo.z));
      int crossings = 0;
      for (std::size_t j = 0; j + 1 < curve.size(); ++j)
        crossings += ((curve[j] - through) * n > 0) != ((curve[j + 1] - through) * n > 0);
      ASSERT_LE(crossings, 4) << "plane " << i << " through " << through.x << ", " << through.y << ", " << through.z;
      most = std::max(most, crossings);
    }
    EXPECT_EQ(most, 4) << "a quartic, not a conic";
  }
}

// Figure 2.33: the first frame, the gallery's picture, shows the curve k, the trajectory and the
// two polodes whole.
TEST(KinematicMap2, TheFirstFrameShowsTheCurvesWhole) {
  SceneRunner runner(*SceneRegistry::Instance().Find("kinematic_map2"));
  runner.Start();
  const Frame& frame = runner.DrawFrame(1);
  for (const Color& col : {Black, Blue, PureRed, PureGreen}) {
    std::size_t points = 0;
    for (const auto& item : frame.items)
      if (const auto* l = std::get_if<Polyline>(&item))
        if (l->style.color == col) points = std::max(points, l->points.size());
    EXPECT_GT(points, 150u);
  }
}

}  // namespace
}  // namespace og
