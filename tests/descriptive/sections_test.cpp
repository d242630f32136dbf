// Sections of polyhedra by planes, cutting polyhedra, and the penetration of two polyhedra.
#include <gtest/gtest.h>

#include <random>

#include "og/core/error.h"
#include "og/geo3d/box.h"
#include "og/geo3d/polyhedron.h"
#include "og/geo3d/reg_frustum.h"

namespace og {
namespace {

Real Volume(const O3d& o) {
  Real v = 0;
  for (const auto& f : o.Faces())
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
      v += o.Vertices()[f[0]].ToVector() * (o.Vertices()[f[k]].ToVector() ^ o.Vertices()[f[k + 1]].ToVector()) / 6;
  return v;
}

Real Area(const std::vector<P3d>& loop, const V3d& n) {
  V3d s;
  for (std::size_t k = 0; k < loop.size(); ++k) s += loop[k].ToVector() ^ loop[(k + 1) % loop.size()].ToVector();
  return 0.5 * (s * n);
}

Polyhedron UnitCube() {
  Box b;
  b.Def(Gray, 1, 1, 1);
  Polyhedron p;
  p.Def(Gray, b);
  return p;
}

TEST(Section, TheCubeCutNormalToItsDiagonalIsARegularHexagon) {
  const Polyhedron cube = UnitCube();
  const V3d n = V3d(1, 1, 1).Normalized();
  const auto loops = SectionWithPlane(cube, Plane(P3d(0.5, 0.5, 0.5), n));
  ASSERT_EQ(loops.size(), 1u);
  ASSERT_EQ(loops[0].size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_NEAR(loops[0][k].Distance(loops[0][(k + 1) % 6]), std::sqrt(0.5), 1e-12);
  // Counter-clockwise seen from the normal's side: positive area 3√3/2 · (√2/2)².
  EXPECT_NEAR(Area(loops[0], n), 3 * std::sqrt(3.0) / 2 * 0.5, 1e-12);
  EXPECT_TRUE(SectionWithPlane(cube, Plane(P3d(0, 0, 3), V3d(0, 0, 1))).empty());
}

TEST(Section, CuttingKeepsAClosedPolyhedronOfTheRightVolume) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<Real> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    Polyhedron cube = UnitCube();
    const V3d n(u(rng), u(rng), u(rng));
    if (n.Length() < 0.1) continue;
    // A plane through the centre halves the cube.
    cube.CutByPlane(Plane(P3d(0.5, 0.5, 0.5), n));
    EXPECT_NEAR(Volume(cube), 0.5, 1e-12) << "trial " << trial;
    // Every edge has two faces.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (const auto& f : cube.Faces())
      for (std::size_t k = 0; k < f.size(); ++k) ++edges[{std::min(f[k], f[(k + 1) % f.size()]), std::max(f[k], f[(k + 1) % f.size()])}];
    for (const auto& [key, count] : edges) EXPECT_EQ(count, 2) << "trial " << trial;
  }
  // A hexagonal prism cut obliquely: the volume by Cavalieri is the base times the mean height.
  RegPrism prism;
  prism.Def(Gray, 2, 6, 6);
  Polyhedron p;
  p.Def(Gray, prism);
  p.CutByPlane(Plane(P3d(0, 0, 3), V3d(0.3, 0, 1)));
  const Real base = 1.5 * std::sqrt(3.0) * 4;  // regular hexagon of circumradius 2
  EXPECT_NEAR(Volume(p), base * 3, 1e-9);
  Polyhedron q = UnitCube();
  EXPECT_THROW(q.CutByPlane(Plane(P3d(0, 0, -1), V3d(0, 0, 1))), Error);
}

TEST(Penetration, TwoPrismsMeetInClosedChainsOnBothSurfaces) {
  Polyhedron a, b;
  a.DefPrism(Gray, {{-3, -1}, {3, -1}, {3, 1}, {-3, 1}}, 2);
  b.DefPrism(Gray, {{-1, -3}, {1, -3}, {0, 3}}, 3);
  b.Translate(0, 0, -0.5);
  const auto chains = Penetration(a, b);
  ASSERT_FALSE(chains.empty());
  auto on_surface = [](const O3d& o, const P3d& p) {
    for (const auto& f : o.Faces()) {
      const Plane plane(o.Vertices()[f[0]], o.Vertices()[f[1]], o.Vertices()[f[2]]);
      if (plane.Distance(p) < 1e-9) return true;
    }
    return false;
  };
  for (const auto& chain : chains) {
    EXPECT_LT(chain.front().Distance(chain.back()), 1e-9);  // closed
    for (const P3d& p : chain) {
      EXPECT_TRUE(on_surface(a, p));
      EXPECT_TRUE(on_surface(b, p));
    }
  }
  // The triangular prism passes through the slab: two loops, at z = 0 and z = 2.
  EXPECT_EQ(chains.size(), 2u);
}

}  // namespace
}  // namespace og
