// Boolean operations of solids: the volumes of overlapping, touching, identical, nested and separate
// operands, the Steinmetz solid against its polyhedral volume, volume additivity on seeded random
// pairs, and the validity of every result (CGAL's checks as the oracle).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>

#include "../../src/solids/mesh_kernel.h"
#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/surf_of_revol.h"
#include "solid_tools.h"

namespace og {
namespace {

using test::BoxSolid;
using test::Cube;
using test::ExpectValid;
using test::Prism;

TEST(SolidBoolean, UnitCubesOverlappingByHalf) {
  const Solid a = Cube(P3d(0, 0, 0)), b = Cube(P3d(0.5, 0.5, 0.5));
  const Solid u = a + b, i = a * b, d = a - b, e = b - a;
  EXPECT_NEAR(u.Volume(), 1.875, 1e-12);
  EXPECT_NEAR(i.Volume(), 0.125, 1e-12);
  EXPECT_NEAR(d.Volume(), 0.875, 1e-12);
  EXPECT_NEAR(e.Volume(), 0.875, 1e-12);
  for (const Solid* s : {&u, &i, &d, &e}) ExpectValid(*s);
  EXPECT_EQ(u.Genus(), 0);
  // The named methods are the operators.
  EXPECT_EQ(a.Union(b).NumberOfTriangles(), u.NumberOfTriangles());
  EXPECT_NEAR(a.Difference(b).Volume(), 0.875, 1e-12);
  EXPECT_NEAR(a.Intersection(b).Volume(), 0.125, 1e-12);
}

TEST(SolidBoolean, CubesSharingAFaceBecomeOneSolidOfGenusZero) {
  const Solid u = Cube(P3d(0, 0, 0)) + Cube(P3d(1, 0, 0));
  EXPECT_NEAR(u.Volume(), 2, 1e-12);
  EXPECT_EQ(u.Genus(), 0);
  EXPECT_EQ(u.NumberOfPieces(), 1);
  ExpectValid(u);
  P3d lo, hi;
  u.GetBoundingBox(lo, hi);
  EXPECT_EQ(hi, P3d(2, 1, 1));
  // Sharing part of a face: a step.
  const Solid step = Cube(P3d(0, 0, 0)) + Cube(P3d(1, 0.5, 0));
  EXPECT_NEAR(step.Volume(), 2, 1e-12);
  ExpectValid(step);
}

TEST(SolidBoolean, IdenticalOperands) {
  const Solid a = Cube(P3d(0, 0, 0));
  EXPECT_TRUE((a - a).IsEmpty());
  EXPECT_NEAR((a + a).Volume(), 1, 1e-12);
  EXPECT_NEAR((a * a).Volume(), 1, 1e-12);
  // A copy made again: the same surface, not the same object.
  const Solid copy = Cube(P3d(0, 0, 0));
  EXPECT_TRUE((a - copy).IsEmpty());
  EXPECT_NEAR((a + copy).Volume(), 1, 1e-12);
  EXPECT_NEAR((a * copy).Volume(), 1, 1e-12);
  ExpectValid(a + copy);
  ExpectValid(a * copy);
  Sphere sphere;
  sphere.Def(Gray, Origin, 1);
  Solid s, t;
  s.Def(Gray, sphere, MeshTolerance::Length(0.01));
  t.Def(Gray, sphere, MeshTolerance::Length(0.01));
  EXPECT_TRUE((s - t).IsEmpty());
  EXPECT_NEAR((s + t).Volume(), s.Volume(), 1e-12);
  ExpectValid(s + t);
}

// Operands large enough to be copied into CGAL's meshes on two threads at once, with a result
// large enough that its check scans the faces in two halves: the facts hold as on one thread.
TEST(SolidBoolean, LargeOperandsOnTwoThreads) {
  Sphere sphere;
  sphere.Def(Gray, Origin, 1);
  Solid a;
  a.Def(Gray, sphere, MeshTolerance::Length(6e-5));
  Solid b = a;
  b.Translate(0.5, 0.5, 0.5);
  ASSERT_GE(a.NumberOfTriangles() + b.NumberOfTriangles(), 40000u);
  const Solid d = a - b;
  EXPECT_GT(solids_detail::LastBooleanTimes().rounded_points, 0u);  // checked, not exact already
  EXPECT_FALSE(solids_detail::LastBooleanTimes().used_exact);
  ASSERT_GE(d.NumberOfTriangles(), 100000u);
  const Solid i = a * b;
  EXPECT_NEAR(d.Volume() + i.Volume(), a.Volume(), 1e-9);
  ExpectValid(d);
  ExpectValid(i);
}

TEST(SolidBoolean, TouchingAlongAnEdgeOrAtAVertex) {
  const Solid a = Cube(P3d(0, 0, 0));
  for (const P3d& corner : {P3d(1, 1, 0), P3d(1, 1, 1)}) {
    const Solid b = Cube(corner);
    const Solid u = a + b;
    EXPECT_NEAR(u.Volume(), 2, 1e-12) << test::Str(corner);
    EXPECT_EQ(u.NumberOfPieces(), 2) << test::Str(corner);  // they only touch: two pieces
    ExpectValid(u, "union");
    EXPECT_TRUE((a * b).IsEmpty()) << test::Str(corner);
    EXPECT_NEAR((a - b).Volume(), 1, 1e-12) << test::Str(corner);
    ExpectValid(a - b, "difference");
  }
}

TEST(SolidBoolean, ResultsThatFallApartOrVanish) {
  const Solid bar = BoxSolid(P3d(0, 0, 0), P3d(3, 1, 1));
  const Solid slab = BoxSolid(P3d(1, -1, -1), P3d(2, 2, 2));
  const Solid apart = bar - slab;
  EXPECT_EQ(apart.NumberOfPieces(), 2);
  EXPECT_NEAR(apart.Volume(), 2, 1e-12);
  ExpectValid(apart);
  const std::vector<Solid> pieces = apart.Pieces();
  ASSERT_EQ(pieces.size(), 2u);
  for (const Solid& p : pieces) {
    EXPECT_NEAR(p.Volume(), 1, 1e-12);
    ExpectValid(p);
  }
  // Disjoint operands: nothing in common; the empty solid draws nothing and has no volume.
  const Solid far = Cube(P3d(5, 5, 5));
  const Solid none = bar * far;
  EXPECT_TRUE(none.IsEmpty());
  EXPECT_EQ(none.Volume(), 0);
  EXPECT_EQ(none.Area(), 0);
  P3d lo, hi;
  EXPECT_THROW(none.GetBoundingBox(lo, hi), Error);
  EXPECT_THROW(none.Centroid(), Error);
  Frame frame;
  {
    ScopedFrame scoped(frame);
    none.ShadeWithContour(Black, THIN);
    none.WireFrame(Black, THIN);
  }
  EXPECT_EQ(frame.Size(), 0u);
  EXPECT_TRUE((none - bar).IsEmpty());
  EXPECT_NEAR((none + bar).Volume(), 3, 1e-12);
  EXPECT_NEAR((bar + far).Volume(), 4, 1e-12);
  EXPECT_EQ((bar + far).NumberOfPieces(), 2);
  EXPECT_NEAR((bar - far).Volume(), 3, 1e-12);
  // A box entirely inside: the difference is hollow (a cavity is a piece), the union the outer box.
  const Solid big = Cube(P3d(0, 0, 0), 3), small = Cube(P3d(1, 1, 1));
  const Solid hollow = big - small;
  EXPECT_NEAR(hollow.Volume(), 26, 1e-12);
  EXPECT_EQ(hollow.NumberOfPieces(), 2);
  EXPECT_EQ(hollow.Genus(), 0);
  ExpectValid(hollow);
  EXPECT_NEAR((big + small).Volume(), 27, 1e-12);
  EXPECT_NEAR((big * small).Volume(), 1, 1e-12);
  EXPECT_TRUE((small - big).IsEmpty());
}

TEST(SolidBoolean, DrilledBlockHasTheGenusOfItsBores) {
  Solid block = BoxSolid(P3d(-2, -1, 0), P3d(2, 1, 1));  // volume 8
  for (const Real x : {-1.0, 0.0, 1.0}) block -= Prism(0.3, 3, 24, StrL3d(P3d(x, 0, -1), V3d(0, 0, 1)));
  EXPECT_EQ(block.Genus(), 3);
  EXPECT_EQ(block.NumberOfPieces(), 1);
  ExpectValid(block);
  const Real hole = 24 * 0.09 * std::sin(2 * PI / 24) / 2;  // the 24-gon's area
  EXPECT_NEAR(block.Volume(), 8 - 3 * hole, 1e-9);  // the prisms' corners snapped to 2^-32
}

// The volume of the convex polyhedron {x : n_i·x ≤ d_i}, from its vertices (feasible triples of
// planes) and the divergence theorem over its faces — independent of the Boolean engine.
Real ConvexVolume(const std::vector<std::pair<V3d, Real>>& planes) {
  std::vector<P3d> vertices;
  const std::size_t n = planes.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const V3d &a = planes[i].first, &b = planes[j].first, &c = planes[k].first;
        const Real det = a * (b ^ c);
        if (std::fabs(det) < 1e-12) continue;
        const P3d p = P3d((planes[i].second * (b ^ c) + planes[j].second * (c ^ a) + planes[k].second * (a ^ b)) / det);
        bool inside = true;
        for (const auto& [m, d] : planes) inside = inside && m * p.ToVector() <= d + 1e-9;
        if (inside && std::none_of(vertices.begin(), vertices.end(), [&](const P3d& q) { return q.Distance(p) < 1e-9; })) vertices.push_back(p);
      }
  Real volume = 0;
  for (const auto& [m, d] : planes) {
    std::vector<P3d> face;
    for (const P3d& p : vertices)
      if (std::fabs(m * p.ToVector() - d) < 1e-9) face.push_back(p);
    if (face.size() < 3) continue;
    P3d c(0, 0, 0);
    for (const P3d& p : face) c = c + p.ToVector() / static_cast<Real>(face.size());
    const V3d u = (face[0] - c).Normalized(), w = m ^ u;
    std::sort(face.begin(), face.end(), [&](const P3d& p, const P3d& q) {
      return std::atan2((p - c) * w, (p - c) * u) < std::atan2((q - c) * w, (q - c) * u);
    });
    Real area = 0;
    for (std::size_t k = 0; k < face.size(); ++k) area += ((face[k] - c) ^ (face[(k + 1) % face.size()] - c)) * m / 2;
    volume += area * d / 3;  // a pyramid from the origin, which lies inside
  }
  return volume;
}

TEST(SolidBoolean, SteinmetzSolidOfThreePrismsHasThePolyhedralVolume) {
  const int n = 16;
  const Real r = 1, half = 1.5;
  const Solid x = Prism(r, 2 * half, n, StrL3d(P3d(-half, 0, 0), V3d(1, 0, 0)));
  const Solid y = Prism(r, 2 * half, n, StrL3d(P3d(0, -half, 0), V3d(0, 1, 0)));
  const Solid z = Prism(r, 2 * half, n, StrL3d(P3d(0, 0, -half), V3d(0, 0, 1)));
  const Solid steinmetz = x * y * z;
  ExpectValid(steinmetz);
  EXPECT_EQ(steinmetz.Genus(), 0);
  // Each prism's side faces as half-spaces, from its vertices.
  std::vector<std::pair<V3d, Real>> planes;
  for (const Solid* p : {&x, &y, &z}) {
    const TriangleMesh& m = p->Mesh();
    for (const auto& t : m.triangles) {
      const V3d nrm = ((m.vertices[t[1]] - m.vertices[t[0]]) ^ (m.vertices[t[2]] - m.vertices[t[0]])).Normalized();
      const Real d = nrm * m.vertices[t[0]].ToVector();
      if (d > half - 1e-9) continue;  // the caps lie outside the other prisms
      if (std::none_of(planes.begin(), planes.end(), [&](const auto& q) { return (q.first - nrm).Length() < 1e-9 && std::fabs(q.second - d) < 1e-9; }))
        planes.emplace_back(nrm, d);
    }
  }
  ASSERT_EQ(planes.size(), 3u * n);
  EXPECT_NEAR(steinmetz.Volume(), ConvexVolume(planes), 1e-9);
  // Inscribed in the three cylinders' solid of volume 8(2 − √2) r³, and close to it.
  EXPECT_LT(steinmetz.Volume(), 8 * (2 - std::sqrt(2.0)));
  EXPECT_GT(steinmetz.Volume(), 0.95 * 8 * (2 - std::sqrt(2.0)));
}

TEST(SolidBoolean, ColoursOfTheOperandsStayOnTheirFaces) {
  const Solid red = Cube(P3d(0, 0, 0), 1, Red), blue = Cube(P3d(0.5, 0.5, 0.5), 1, Blue);
  const Solid d = red - blue;
  ASSERT_EQ(d.Colors().size(), 2u);
  EXPECT_EQ(d.Colors()[0], Red);
  EXPECT_EQ(d.Colors()[1], Blue);
  // The cut faces come from the blue cube: the three inner squares of the notch.
  Real blue_area = 0;
  const TriangleMesh& m = d.Mesh();
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const auto& t = m.triangles[f];
    if (d.Parts()[f] == 1) blue_area += ((m.vertices[t[1]] - m.vertices[t[0]]) ^ (m.vertices[t[2]] - m.vertices[t[0]])).Length() / 2;
  }
  EXPECT_NEAR(blue_area, 0.75, 1e-12);
  Frame frame;
  {
    ScopedFrame scoped(frame);
    d.Shade();
  }
  ASSERT_EQ(frame.Size(), 2u);  // one mesh a colour
  Solid painted = d;
  painted.SetColor(Green);
  ASSERT_EQ(painted.Colors().size(), 1u);
  frame.Clear();
  {
    ScopedFrame scoped(frame);
    painted.Shade();
  }
  EXPECT_EQ(frame.Size(), 1u);
}

// Random rotated boxes, prisms and polyhedral spheres, seeded: V(A ∪ B) + V(A ∩ B) = V(A) + V(B)
// and every result valid. OG_SOLID_PAIRS sets the number of pairs (default 60, a few seconds).
Solid RandomSolid(std::mt19937& rng, std::string& what) {
  std::uniform_real_distribution<Real> unit(-1, 1), size(0.3, 1.2), angle(0, 360);
  std::uniform_int_distribution<int> kind(0, 2), sides(3, 24);
  const P3d at(0.6 * unit(rng), 0.6 * unit(rng), 0.6 * unit(rng));
  Solid s;
  std::ostringstream d;
  switch (kind(rng)) {
    case 0: {
      const V3d e(size(rng), size(rng), size(rng));
      s = BoxSolid(at - 0.5 * e, at + 0.5 * e);
      d << "box " << test::Str(e) << " at " << test::Str(at);
      break;
    }
    case 1: {
      const int n = sides(rng);
      const Real r = size(rng), h = 2 * size(rng);
      s = Prism(r, h, n, StrL3d(at, V3d(0, 0, 1)));
      d << "prism r " << r << " h " << h << " n " << n << " at " << test::Str(at);
      break;
    }
    default: {
      Sphere sphere;
      const Real r = size(rng);
      sphere.Def(Gray, at, r);
      s.Def(Gray, sphere, MeshTolerance::Length(0.02 * r));
      d << "sphere r " << r << " at " << test::Str(at);
    }
  }
  // Half of them turned by multiples of 90° (faces stay parallel, coplanar cases), half freely.
  const V3d axis = V3d(unit(rng), unit(rng), unit(rng) + 2).Normalized();
  const Real degrees = rng() % 2 ? 90.0 * static_cast<int>(rng() % 4) : angle(rng);
  s.Rotate(StrL3d(Origin, rng() % 2 ? V3d(0, 0, 1) : axis), degrees);
  d << " turned " << degrees;
  what = d.str();
  return s;
}

TEST(SolidBoolean, VolumeIsAdditiveOnRandomPairs) {
  const char* env = std::getenv("OG_SOLID_PAIRS");
  const int pairs = env ? std::atoi(env) : 60;
  std::mt19937 rng(20240515);
  for (int k = 0; k < pairs; ++k) {
    std::string wa, wb;
    const Solid a = RandomSolid(rng, wa), b = RandomSolid(rng, wb);
    const std::string what = "pair " + std::to_string(k) + ": " + wa + " | " + wb;
    const Solid u = a + b, i = a * b;
    const Real sum = a.Volume() + b.Volume();
    EXPECT_NEAR(u.Volume() + i.Volume(), sum, 1e-9 * sum) << what;
    ExpectValid(u, what + " (union)");
    ExpectValid(i, what + " (intersection)");
    const Solid d = a - b;
    EXPECT_NEAR(d.Volume() + i.Volume(), a.Volume(), 1e-9 * sum) << what;
    ExpectValid(d, what + " (difference)");
    if (HasFailure()) break;
  }
}

}  // namespace
}  // namespace og
