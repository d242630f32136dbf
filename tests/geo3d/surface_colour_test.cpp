// ShadeByCurvature and ShadeWithTexture: one colour a vertex from the curvature or the picture,
// and the legend drawn on top.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo2d/texture_map.h"
#include "og/geo3d/rot_matrix.h"
#include "og/geo3d/surf_of_revol.h"

namespace og {
namespace {

class Saddle : public ParamSurface {
 public:
  P3d SurfacePoint(Real u, Real v) override { return P3d(u, v, u * u - v * v); }
};

class Patch : public ParamSurface {
 public:
  P3d SurfacePoint(Real u, Real v) override { return P3d(u, v, 0); }
};

Frame ThreeDFrame() {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = P3d(20, 10, 10);
  return frame;
}

TEST(ShadeByCurvature, ColoursFollowTheCurvatureAndTheLegendIsOnTop) {
  Frame frame = ThreeDFrame();
  ScopedFrame scope(frame);
  Saddle s;
  s.Def(Yellow, 9, 9, -1, 1, -1, 1);
  s.ShadeByCurvature(CurvatureKind::Gaussian);
  ASSERT_FALSE(frame.items.empty());
  const auto& mesh = std::get<Mesh>(frame.items[0]);
  ASSERT_EQ(mesh.colors.size(), mesh.vertices.size());
  const std::vector<Real> k = s.CurvatureGrid(CurvatureKind::Gaussian);
  // K = −4 / (1 + 4u² + 4v²)²: most negative (full blue) at the centre, paler outwards
  const std::size_t centre = 4 * 9 + 4, corner = 0;
  EXPECT_NEAR(k[centre], -4, 1e-8);
  EXPECT_LT(mesh.colors[centre].r, mesh.colors[corner].r);
  EXPECT_NEAR(mesh.colors[centre].b, 0.75, 1e-6);  // the map's end colour
  std::size_t on_top = 0, texts = 0;
  for (std::size_t i = 1; i < frame.items.size(); ++i) {
    std::visit([&](const auto& item) { on_top += item.style.zbuffer ? 0 : 1; }, frame.items[i]);
    texts += std::holds_alternative<Text>(frame.items[i]) ? 1 : 0;
  }
  EXPECT_EQ(on_top, frame.items.size() - 1);
  EXPECT_EQ(texts, 6u);  // five numbers and the title
}

class UserTorus : public ParamSurface {  // R = 3, r = 1, SurfacePoint only
 public:
  P3d SurfacePoint(Real u, Real v) override {
    const Real d = 3 + std::cos(v);
    return P3d(d * std::cos(u), d * std::sin(u), std::sin(v));
  }
};

// A surface that varies a thousand times faster than its parameter interval suggests: the compact
// stencil declines and the single-point path's adaptive differences take over.
class FastWaves : public ParamSurface {
 public:
  P3d SurfacePoint(Real u, Real v) override { return P3d(u, v, 1e-3 * std::sin(1e3 * u) * std::cos(1e3 * v)); }
};

TEST(CurvatureGrid, EveryVertexOfASurfaceThatWritesOnlySurfacePointHasItsExactCurvature) {
  UserTorus torus;
  torus.Def(Yellow, 37, 23, 0, 2 * PI, 0, 2 * PI);
  const std::vector<Real> k = torus.CurvatureGrid(CurvatureKind::Gaussian);
  const std::vector<Real> h = torus.CurvatureGrid(CurvatureKind::Mean);
  ASSERT_EQ(k.size(), 37u * 23u);
  Real worst_k = 0, worst_h = 0;
  for (int i = 0; i < 37; ++i)
    for (int j = 0; j < 23; ++j) {
      const Real v = 2 * PI * j / 22, d = 3 + std::cos(v);
      // K = cos v / (r (R + r cos v)), H = −(R + 2 r cos v) / (2 r (R + r cos v)) for su × sv
      worst_k = std::max(worst_k, std::fabs(k[i * 23 + j] - std::cos(v) / d));
      worst_h = std::max(worst_h, std::fabs(std::fabs(h[i * 23 + j]) - (3 + 2 * std::cos(v)) / (2 * d)));
    }
  EXPECT_LT(worst_k, 1e-9);
  EXPECT_LT(worst_h, 1e-9);
  // Turned and moved, the same curvatures, through the placed stencil.
  RotMatrix turn;
  turn.Def(0.7, V3d(1, 2, 3));
  torus.MatrixMult(turn).Translate(1, -2, 5);
  const std::vector<Real> k2 = torus.CurvatureGrid(CurvatureKind::Gaussian);
  for (std::size_t n = 0; n < k.size(); ++n) EXPECT_NEAR(k2[n], k[n], 1e-9) << n;
}

TEST(CurvatureGrid, ABadlyScaledSurfaceStillGetsItsCurvature) {
  FastWaves waves;
  waves.Def(Yellow, 5, 5, 0.1, 0.2, 0.1, 0.2);
  const std::vector<Real> k = waves.CurvatureGrid(CurvatureKind::Gaussian);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const Real u = 0.1 + 0.1 * i / 4, v = 0.1 + 0.1 * j / 4;
      EXPECT_NEAR(k[i * 5 + j], waves.GaussianCurvature(u, v), 1e-6 * (1 + std::fabs(k[i * 5 + j]))) << i << " " << j;
    }
}

// The user torus, noting every thread its SurfacePoint ran on.
class ThreadNotingTorus : public UserTorus {
 public:
  P3d SurfacePoint(Real u, Real v) override {
    {
      const std::lock_guard<std::mutex> lock(mutex);
      threads.insert(std::this_thread::get_id());
    }
    return UserTorus::SurfacePoint(u, v);
  }
  std::mutex mutex;
  std::set<std::thread::id> threads;
};

// A surface whose points stop existing beyond u = 0.9: the rows there throw.
class Torn : public UserTorus {
 public:
  P3d SurfacePoint(Real u, Real v) override {
    if (u > 0.9 * 2 * PI) throw Error("Torn::SurfacePoint: no surface beyond u = 0.9 · 2π");
    return UserTorus::SurfacePoint(u, v);
  }
};

// Threads share the rows of a large grid; every vertex is the same as on one thread, bit for bit,
// on the compact stencil and where it declines.
TEST(CurvatureGrid, AnyNumberOfThreadsGivesTheSameGrid) {
  UserTorus torus;
  torus.Def(Yellow, 64, 40, 0, 2 * PI, 0, 2 * PI);
  FastWaves waves;
  waves.Def(Yellow, 32, 32, 0.1, 0.2, 0.1, 0.2);
  for (ParamSurface* s : std::initializer_list<ParamSurface*>{&torus, &waves})
    for (const CurvatureKind kind : {CurvatureKind::Gaussian, CurvatureKind::Mean}) {
      const std::vector<Real> one = s->SetThreads(1).CurvatureGrid(kind);
      for (const int threads : {2, 3, 0}) {
        const std::vector<Real> many = s->SetThreads(threads).CurvatureGrid(kind);
        ASSERT_EQ(many.size(), one.size());
        for (std::size_t n = 0; n < one.size(); ++n)
          ASSERT_EQ(many[n], one[n]) << s->Name() << ", " << threads << " threads, vertex " << n;
      }
    }
}

TEST(CurvatureGrid, OneThreadKeepsEverySurfacePointOnTheCallingThread) {
  ThreadNotingTorus torus;
  torus.Def(Yellow, 64, 64, 0, 2 * PI, 0, 2 * PI);
  torus.SetThreads(1).CurvatureGrid(CurvatureKind::Gaussian);
  EXPECT_EQ(torus.threads, std::set<std::thread::id>{std::this_thread::get_id()});
  torus.threads.clear();
  torus.SetThreads(2).CurvatureGrid(CurvatureKind::Gaussian);
  EXPECT_LE(torus.threads.size(), 2u);
  EXPECT_EQ(torus.threads.count(std::this_thread::get_id()), 1u);
}

TEST(CurvatureGrid, AnErrorInAnyRowReachesTheCallerWhicheverThreadRanIt) {
  Torn torn;
  torn.Def(Yellow, 64, 64, 0, 2 * PI, 0, 2 * PI);
  try {
    torn.SetThreads(2).CurvatureGrid(CurvatureKind::Gaussian);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "Torn::SurfacePoint: no surface beyond u = 0.9 · 2π");
  }
  try {
    torn.SetThreads(-1);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("SetThreads: the number of threads must be 0"), std::string::npos) << e.what();
  }
}

TEST(ShadeWithTexture, VertexColoursSampleThePicture) {
  Frame frame = ThreeDFrame();
  ScopedFrame scope(frame);
  Patch p;
  p.Def(Yellow, 5, 5, 0, 1, 0, 1);
  // 2 × 1 pixels: red on the left, blue on the right
  TextureMap t;
  t.Def(2, 1, {255, 0, 0, 255, 0, 0, 255, 255});
  p.ShadeWithTexture(t);
  const auto& mesh = std::get<Mesh>(frame.items[0]);
  ASSERT_EQ(mesh.colors.size(), mesh.vertices.size());
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
    const Real x = mesh.vertices[k].x;
    // the left quarter is red, the right quarter blue, bilinear between the texel centres
    if (x <= 0.25) {
      EXPECT_NEAR(mesh.colors[k].r, 1, 1e-6) << x;
    }
    if (x >= 0.75) {
      EXPECT_NEAR(mesh.colors[k].b, 1, 1e-6) << x;
    }
  }
  TextureMap empty;
  EXPECT_THROW(p.ShadeWithTexture(empty), Error);
}

}  // namespace
}  // namespace og
