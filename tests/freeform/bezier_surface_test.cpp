// Bézier surfaces: tensor de Casteljau against the double Bernstein sum, corners, splitting,
// degree elevation, exact derivatives and normals, the batch grid, an exact sphere patch.
#include <gtest/gtest.h>

#include "../curves/test_helpers.h"
#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/str_l3d.h"
#include "og/freeform/bezier_surface.h"
#include "surface_test_helpers.h"

namespace og {
namespace {

using test::Bernstein;

P3d BernsteinSum(const freeform::Net& b, const freeform::NetWeights& w, Real u, Real v) {
  const int m = static_cast<int>(b.size()) - 1, n = static_cast<int>(b[0].size()) - 1;
  V3d sum(0, 0, 0);
  Real weight = 0;
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j <= n; ++j) {
      const Real f = Bernstein(m, i, u) * Bernstein(n, j, v) * (w.empty() ? 1 : w[i][j]);
      sum += f * b[i][j].ToVector();
      weight += f;
    }
  return P3d(sum / weight);
}

TEST(BezierSurface, TensorDeCasteljauEqualsTheDoubleBernsteinSum) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<Real> param(-0.25, 1.25), unit(0, 1);
  for (int trial = 0; trial < 400; ++trial) {
    const int m = 1 + trial % 6, n = 1 + (trial / 6) % 5;
    const auto net = test::RandomNet(rng, m + 1, n + 1);
    const bool rational = trial % 2 == 1;
    const auto w = rational ? test::RandomWeights(rng, m + 1, n + 1) : freeform::NetWeights{};
    BezierSurface integral;
    RatBezierSurface ratio;
    if (rational) ratio.Def(Yellow, 10, 10, net, w);
    else integral.Def(Yellow, 10, 10, net);
    ParamSurface& s = rational ? static_cast<ParamSurface&>(ratio) : integral;
    const Real scale = test::NetScale(net) * std::pow(2.0, m + n);
    for (int k = 0; k < 10; ++k) {
      // Rational patches only over [0, 1]²: beyond it the weights' sum may come near zero.
      const Real u = rational ? unit(rng) : param(rng), v = rational ? unit(rng) : param(rng);
      EXPECT_LE(s.SurfacePoint(u, v).Distance(BernsteinSum(net, w, u, v)), 1e-12 * scale)
          << "trial " << trial << " degree " << m << " × " << n << " u " << u << " v " << v;
    }
  }
}

TEST(BezierSurface, MeetsItsCornerPointsTangentToTheBorderEdges) {
  std::mt19937_64 rng(12);
  const auto net = test::RandomNet(rng, 4, 5);
  BezierSurface s;
  s.Def(Yellow, 10, 10, net);
  EXPECT_LE(s.SurfacePoint(0, 0).Distance(net[0][0]), 1e-14);
  EXPECT_LE(s.SurfacePoint(1, 0).Distance(net[3][0]), 1e-13);
  EXPECT_LE(s.SurfacePoint(0, 1).Distance(net[0][4]), 1e-13);
  EXPECT_LE(s.SurfacePoint(1, 1).Distance(net[3][4]), 1e-13);
  V3d su, sv;
  s.FirstDerivatives(0, 0, su, sv);
  EXPECT_LE((su - 3 * (net[1][0] - net[0][0])).Length(), 1e-12);
  EXPECT_LE((sv - 4 * (net[0][1] - net[0][0])).Length(), 1e-12);
}

TEST(BezierSurface, BothPartsOfASplitReproduceTheSurface) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<Real> unit(0, 1);
  for (int trial = 0; trial < 40; ++trial) {
    const auto net = test::RandomNet(rng, 2 + trial % 4, 2 + trial % 5);
    const auto w = test::RandomWeights(rng, static_cast<int>(net.size()), static_cast<int>(net[0].size()));
    const Real a = trial % 10 == 9 ? 1.3 : 0.1 + 0.8 * unit(rng);  // 1.3: enlarging
    const bool in_u = trial % 2 == 0;
    RatBezierSurface s, first, second;
    s.Def(Yellow, 10, 10, net, w);
    first.Def(Yellow, 10, 10, net, w);
    second.Def(Yellow, 10, 10, net, w);
    if (in_u) {
      first.SplitU(a);
      second.SplitU(a, true);
    } else {
      first.SplitV(a);
      second.SplitV(a, true);
    }
    for (int k = 0; k < 20; ++k) {
      const Real x = unit(rng), y = unit(rng);
      const P3d p1 = in_u ? s.SurfacePoint(a * x, y) : s.SurfacePoint(x, a * y);
      const P3d p2 = in_u ? s.SurfacePoint(a + (1 - a) * x, y) : s.SurfacePoint(x, a + (1 - a) * y);
      EXPECT_LE(first.SurfacePoint(x, y).Distance(p1), 1e-11 * test::NetScale(net)) << "trial " << trial;
      EXPECT_LE(second.SurfacePoint(x, y).Distance(p2), 1e-11 * test::NetScale(net)) << "trial " << trial;
    }
    // The orientation is kept: the normals agree (enlarging beyond 1 reverses the second part).
    if (a > 1) continue;
    const Real x = 0.3, y = 0.6;
    const V3d n = in_u ? s.NormalVector(a + (1 - a) * x, y) : s.NormalVector(x, a + (1 - a) * y);
    EXPECT_GT(second.NormalVector(x, y) * n, 0.999999) << "trial " << trial;
  }
}

TEST(BezierSurface, DegreeElevationLeavesTheSurfaceUnchanged) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<Real> unit(0, 1);
  for (int trial = 0; trial < 30; ++trial) {
    const auto net = test::RandomNet(rng, 2 + trial % 4, 3 + trial % 3);
    const auto w = test::RandomWeights(rng, static_cast<int>(net.size()), static_cast<int>(net[0].size()));
    RatBezierSurface s, e;
    s.Def(Yellow, 10, 10, net, w);
    e.Def(Yellow, 10, 10, net, w);
    e.ElevateDegreeU(1 + trial % 3);
    e.ElevateDegreeV(trial % 2);
    EXPECT_EQ(e.GetDegreeU(), s.GetDegreeU() + 1 + trial % 3);
    EXPECT_EQ(e.GetDegreeV(), s.GetDegreeV() + trial % 2);
    for (int k = 0; k < 20; ++k) {
      const Real u = unit(rng), v = unit(rng);
      EXPECT_LE(e.SurfacePoint(u, v).Distance(s.SurfacePoint(u, v)), 1e-12 * test::NetScale(net)) << "trial " << trial;
    }
  }
}

TEST(BezierSurface, ExactDerivativesAgreeWithExtrapolatedDifferences) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<Real> unit(0, 1);
  for (int trial = 0; trial < 40; ++trial) {
    const int m = 1 + trial % 4, n = 2 + trial % 3;
    const auto net = test::RandomNet(rng, m + 1, n + 1);
    const auto w = test::RandomWeights(rng, m + 1, n + 1);
    RatBezierSurface s;
    s.Def(Yellow, 10, 10, net, w);
    const Real u = unit(rng), v = unit(rng);
    V3d su, sv, nu, nv, suu, suv, svv, muu, muv, mvv;
    s.FirstDerivatives(u, v, su, sv);
    test::NumericalFirst(s, u, v, nu, nv, 0.05);
    const Real scale = test::NetScale(net) * 50;
    EXPECT_LE((su - nu).Length(), 1e-8 * scale) << "trial " << trial;
    EXPECT_LE((sv - nv).Length(), 1e-8 * scale) << "trial " << trial;
    s.SecondDerivatives(u, v, suu, suv, svv);
    test::NumericalSecond(s, u, v, muu, muv, mvv, 0.05);
    EXPECT_LE((suu - muu).Length(), 1e-7 * scale * 10) << "trial " << trial;
    EXPECT_LE((suv - muv).Length(), 1e-7 * scale * 10) << "trial " << trial;
    EXPECT_LE((svv - mvv).Length(), 1e-7 * scale * 10) << "trial " << trial;
    EXPECT_LE((s.Derivative(u, v, 1, 1) - suv).Length(), 1e-12 * scale * 10);
    const V3d normal = s.NormalVector(u, v);
    EXPECT_NEAR(normal.Length(), 1, 1e-14);
    EXPECT_NEAR(normal * su, 0, 1e-12 * su.Length());
    EXPECT_NEAR(normal * sv, 0, 1e-12 * sv.Length());
  }
}

TEST(BezierSurface, TheBatchGridAgreesWithSinglePoints) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<Real> unit(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const bool rational = trial % 2 == 0;
    const auto net = test::RandomNet(rng, 2 + trial % 5, 2 + trial % 4);
    const auto w = test::RandomWeights(rng, static_cast<int>(net.size()), static_cast<int>(net[0].size()));
    BezierSurface a;
    RatBezierSurface b;
    if (rational) b.Def(Yellow, 10, 10, net, w);
    else a.Def(Yellow, 10, 10, net);
    ParamSurface& s = rational ? static_cast<ParamSurface&>(b) : a;
    std::vector<Real> us, vs;
    for (int i = 0; i < 13; ++i) us.push_back(unit(rng));
    for (int j = 0; j < 29; ++j) vs.push_back(unit(rng));  // unsorted, as a caller may give them
    if (trial % 3 == 0) std::sort(vs.begin(), vs.end());
    std::vector<P3d> points(us.size() * vs.size()), only(points.size());
    std::vector<V3d> normals(points.size());
    s.GridPoints(us, vs, points.data(), normals.data());
    s.GridPoints(us, vs, only.data(), nullptr);
    for (std::size_t i = 0; i < us.size(); ++i)
      for (std::size_t j = 0; j < vs.size(); ++j) {
        const std::size_t k = i * vs.size() + j;
        const P3d p = s.SurfacePoint(us[i], vs[j]);
        EXPECT_LE(points[k].Distance(p), 1e-12 * test::NetScale(net)) << "trial " << trial;
        EXPECT_LE(only[k].Distance(p), 1e-12 * test::NetScale(net)) << "trial " << trial;
        EXPECT_LE((normals[k] - s.NormalVector(us[i], vs[j])).Length(), 1e-9) << "trial " << trial;
      }
  }
}

TEST(RatBezierSurface, ABiquadraticPatchIsAnExactOctantOfTheSphere) {
  // The quarter circle (weights 1, √2/2, 1) turned through 90°: weights are products.
  const Real r = 3, s = std::sqrt(0.5);
  const Real c[3][2] = {{1, 0}, {1, 1}, {0, 1}};  // the quarter circle's polygon in (radius, height)
  const Real a[3][2] = {{1, 0}, {1, 1}, {0, 1}};  // and round the axis
  const Real wc[3] = {1, s, 1};
  freeform::Net net(3);
  freeform::NetWeights w(3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      net[i].emplace_back(r * c[j][0] * a[i][0], r * c[j][0] * a[i][1], r * c[j][1]);
      w[i].push_back(wc[i] * wc[j]);
    }
  RatBezierSurface octant;
  octant.Def(Yellow, 20, 20, net, w);
  std::vector<Real> us, vs;
  for (int i = 0; i <= 20; ++i) us.push_back(i / 20.0), vs.push_back(i / 20.0);
  std::vector<P3d> points(us.size() * vs.size());
  std::vector<V3d> normals(points.size());
  octant.GridPoints(us, vs, points.data(), normals.data());
  for (std::size_t k = 0; k < points.size(); ++k) {
    EXPECT_NEAR(points[k].ToVector().Length(), r, 1e-12 * r) << k;
    // Outward normals, the pole (v = 1, a collapsed border) included.
    EXPECT_NEAR(normals[k] * points[k].ToVector().Normalized(), 1, 1e-9) << k;
  }
}

TEST(RatBezierSurface, AZeroWeightKeepsItsControlPointAsADirection) {
  const freeform::Net net = {{{0, 0, 0}, {1, 0, 0}}, {{0, 1, 0}, {0, 0, 1}}};
  const freeform::NetWeights w = {{1, 1}, {1, 0}};
  RatBezierSurface s;
  s.Def(Yellow, 10, 10, net, w);
  EXPECT_EQ(s.GetControlPoint(1, 1), P3d(0, 0, 1));
  EXPECT_EQ(s.GetWeight(1, 1), 0);
  const P3d p = s.SurfacePoint(0.5, 0.5);
  EXPECT_TRUE(std::isfinite(p.z));
  EXPECT_FALSE(std::isfinite(s.SurfacePoint(1, 1).z));  // the corner itself is at infinity
}

TEST(BezierSurface, ControlPointsAreReadAndWrittenAndTheNetIsDrawn) {
  P3d p[3][4];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) p[i][j] = P3d(i, j, (i + j) % 2);
  BezierSurface s;
  s.Def(Yellow, 12, 9, p);
  EXPECT_EQ(s.GetPointNumU(), 3);
  EXPECT_EQ(s.GetPointNumV(), 4);
  EXPECT_EQ(s.GetControlPoint(2, 3), P3d(2, 3, 1));
  s.SetControlPoint(2, 3, P3d(5, 5, 5));
  EXPECT_LE(s.SurfacePoint(1, 1).Distance(P3d(5, 5, 5)), 1e-13);
  EXPECT_EQ(s.GetControlNet()[2][3], P3d(5, 5, 5));
  Frame frame;
  SetCurrentFrame(&frame);
  s.DrawControlNet(Blue, THIN);
  s.Shade();
  SetCurrentFrame(nullptr);
  int polylines = 0, meshes = 0;
  for (const auto& item : frame.items) {
    if (const auto* line = std::get_if<Polyline>(&item)) {
      ++polylines;
      EXPECT_TRUE(line->points.size() == 3 || line->points.size() == 4);
    }
    if (const auto* mesh = std::get_if<Mesh>(&item)) {
      ++meshes;
      EXPECT_EQ(mesh->vertices.size(), 12u * 9u);
      EXPECT_EQ(mesh->normals.size(), 12u * 9u);
    }
  }
  EXPECT_EQ(polylines, 3 + 4);
  EXPECT_EQ(meshes, 1);
}

// Shaded smoothly, a patch of degrees ≤ 3 records itself as POV-Ray's bicubic_patch: its own net
// (lower degrees raised exactly), placed as the mesh is; other kinds stay triangles.
TEST(BezierSurface, ShadeRecordsTheBicubicPatchPlacedAsTheMesh) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 12; ++trial) {
    const int m = 1 + trial % 3, n = 1 + (trial / 3) % 3;  // degrees 1 … 3, then (3, 3) again
    const auto net = test::RandomNet(rng, m + 1, n + 1);
    BezierSurface s;
    s.Def(Yellow, 9, 7, net);
    s.Rotate(StrL3d(P3d(1, 2, 3), V3d(1, -1, 2)), 35 * trial);
    s.Translate(3, -1, 2);
    Frame frame;
    frame.view.kind = View::ThreeD;
    ScopedFrame scope(frame);
    s.Shade(SMOOTH);
    const Mesh& mesh = std::get<Mesh>(frame.items.at(0));
    ASSERT_TRUE(mesh.shape) << "trial " << trial;
    const auto& patches = std::get<BezierPatchShape>(mesh.shape->form).patches;
    ASSERT_EQ(patches.size(), 1u);
    const BezierPatchShape::Patch& b = patches[0];
    if (m == 3 && n == 3) {
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_EQ(b[static_cast<std::size_t>(4 * i + j)], net[i][j]) << i << ", " << j;
    }
    for (const int i : {0, 3})  // the corners stay
      for (const int j : {0, 3}) EXPECT_EQ(b[static_cast<std::size_t>(4 * i + j)], net[i / 3 * m][j / 3 * n]);
    // Every vertex of the mesh is the patch's point at its grid parameters, moved by to_world.
    const Real tolerance = 1e-12 * (test::NetScale(net) + 10);
    for (int i = 0; i < 9; ++i)
      for (int j = 0; j < 7; ++j) {
        const P3d own = test::BicubicPoint(b, i / 8.0, j / 6.0);
        const auto w = mesh.shape->to_world.Apply(own);
        const P3d placed(w.x, w.y, w.z);
        EXPECT_LE(placed.Distance(mesh.vertices[static_cast<std::size_t>(7 * i + j)]), tolerance)
            << "trial " << trial << " at grid point (" << i << ", " << j << ")";
      }
  }
  // Flat shading shows facets on purpose; weights and degree 4 have no bicubic_patch.
  const auto net = test::RandomNet(rng, 4, 5);
  BezierSurface quartic;
  quartic.Def(Yellow, 5, 5, net);
  RatBezierSurface rational;
  rational.Def(Yellow, 5, 5, test::RandomNet(rng, 4, 4), test::RandomWeights(rng, 4, 4));
  EXPECT_FALSE(quartic.NativeShape());
  EXPECT_FALSE(rational.NativeShape());
  Frame frame;
  frame.view.kind = View::ThreeD;
  ScopedFrame scope(frame);
  BezierSurface cubic;
  cubic.Def(Yellow, 5, 5, test::RandomNet(rng, 4, 4));
  cubic.Shade(FLAT);
  EXPECT_FALSE(std::get<Mesh>(frame.items.at(0)).shape);
}

}  // namespace
}  // namespace og
