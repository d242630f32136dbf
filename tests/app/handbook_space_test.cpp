// The theorems of the first 3D scenes, read off their frames.
#include <gtest/gtest.h>

#include <cstdlib>

#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/geo3d/plane.h"

namespace og {
namespace {

// The centre of a marked point: the middle of its sphere's bounding box.
P3d MarkCentre(const Mesh& m) {
  P3d lo = m.vertices[0], hi = m.vertices[0];
  for (const auto& v : m.vertices) {
    lo = P3d(std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z));
    hi = P3d(std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z));
  }
  return 0.5 * (lo + hi);
}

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

}  // namespace
}  // namespace og
