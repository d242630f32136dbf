// HiddenLines: exact visibility of edges — against hand-computed cases, against the rule for a
// single convex polyhedron, for piercing edges, for quantitative invisibility and for surfaces.
#include "og/descriptive/hidden_lines.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/polyhedron.h"
#include "og/geo3d/reg_dodecahedron.h"
#include "og/geo3d/surf_of_revol.h"

namespace og {
namespace {

std::string Show(const P3d& p) {
  std::ostringstream out;
  out << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return out.str();
}

// Front view: rays along +y, x to the right, z up.
const V3d kAlongY(0, 1, 0), kRight(1, 0, 0), kUp(0, 0, 1);

TEST(HiddenLines, ALineBehindASquareIsCutAtTheSquaresBorder) {
  HiddenLines h;
  h.AddPolygon({{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}}, Black, THICK);
  h.AddLine({{-3, 2, 0.2}, {3, 2, 0.2}}, Red, MEDIUM);  // behind the square (larger y)
  h.AddLine({{-3, -2, 0.5}, {3, -2, 0.5}}, Blue, MEDIUM);  // in front of it
  const auto& pieces = h.Compute(kAlongY, kRight, kUp);
  // The square's border: four visible pieces; the red line: visible, hidden, visible.
  std::vector<HiddenLines::Piece> red, blue;
  for (const auto& p : pieces) {
    if (p.line == 1) red.push_back(p);
    else if (p.line == 2) blue.push_back(p);
    else EXPECT_EQ(p.invisibility, 0);  // the square's border
  }
  ASSERT_EQ(red.size(), 3u);
  EXPECT_EQ(red[0].invisibility, 0);
  EXPECT_EQ(red[1].invisibility, 1);
  EXPECT_EQ(red[2].invisibility, 0);
  EXPECT_NEAR(red[1].a.x, -1, 1e-12);
  EXPECT_NEAR(red[1].b.x, 1, 1e-12);
  ASSERT_EQ(blue.size(), 1u);
  EXPECT_EQ(blue[0].invisibility, 0);
}

TEST(HiddenLines, QuantitativeInvisibilityCountsTheFacesInFront) {
  HiddenLines h;
  h.AddPolygon({{-2, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-2, 0, 1}}, Black, THIN);
  h.AddPolygon({{-1, 1, -1}, {2, 1, -1}, {2, 1, 1}, {-1, 1, 1}}, Black, THIN);
  h.AddLine({{-3, 3, 0}, {3, 3, 0}}, Red, MEDIUM);
  std::vector<std::pair<Real, int>> qi;  // (x at the middle, invisibility) of the red pieces
  for (const auto& p : h.Compute(kAlongY, kRight, kUp))
    if (p.line == 2) qi.push_back({0.5 * (p.a.x + p.b.x), p.invisibility});
  ASSERT_EQ(qi.size(), 5u);
  const int expected[5] = {0, 1, 2, 1, 0};  // x < −2, −2…−1, −1…1, 1…2, > 2
  for (int i = 0; i < 5; ++i) EXPECT_EQ(qi[static_cast<std::size_t>(i)].second, expected[i]) << "piece " << i;
}

TEST(HiddenLines, AnEdgePiercingAFaceChangesVisibilityThere) {
  HiddenLines h;
  h.AddPolygon({{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}}, Black, THIN);
  h.AddLine({{0, -2, 0}, {0.5, 2, 0.5}}, Red, MEDIUM);  // through the square at y = 0
  Camera camera;
  camera.eye = P3d(8, -20, 6);
  camera.target = P3d(0, 0, 0);
  std::vector<HiddenLines::Piece> red;
  for (const auto& p : h.Compute(camera))
    if (p.line == 1) red.push_back(p);
  ASSERT_GE(red.size(), 2u);
  EXPECT_EQ(red.front().invisibility, 0);  // the part in front
  // The first change of visibility is where the line meets the plane y = 0, or later (where the
  // square's border passes in front of the part behind).
  EXPECT_GE(red.front().b.y, -1e-9);
  bool hidden = false;
  for (const auto& p : red) hidden = hidden || p.invisibility > 0;
  EXPECT_TRUE(hidden);
  for (const auto& p : red) {
    if (p.invisibility > 0) {
      EXPECT_GE(std::min(p.a.y, p.b.y), -1e-9) << Show(p.a) << " " << Show(p.b);
    }
  }
}

// For one convex polyhedron an edge is visible exactly when one of its faces is turned toward
// the eye; check it in many random perspective and parallel views.
TEST(HiddenLines, ConvexPolyhedronMatchesTheFacingRule) {
  RegDodecahedron d;
  d.Def(Gray, 2);
  Polyhedron p;
  p.Def(Gray, d);
  const auto& v = p.Vertices();
  const auto& faces = p.Faces();
  std::mt19937 rng(11);
  std::uniform_real_distribution<Real> u(-1, 1);
  for (int trial = 0; trial < 60; ++trial) {
    Camera camera;
    V3d dir(u(rng), u(rng), u(rng));
    if (dir.Length() < 0.2) continue;
    camera.eye = P3d(0, 0, 0) + (12 / dir.Length()) * dir;
    camera.ortho = trial % 2 == 0;
    camera.up = std::fabs(dir.Normalized().z) > 0.95 ? V3d(0, 1, 0) : V3d(0, 0, 1);
    HiddenLines h;
    h.Add(p, Black, THIN, 1);  // every edge is sharp
    const auto& pieces = h.Compute(camera);
    auto front = [&](const O3d::Face& f) {
      const V3d n = ((v[f[1]] - v[f[0]]) ^ (v[f[2]] - v[f[0]]));
      const V3d toward = camera.ortho ? camera.eye - camera.target : camera.eye - v[f[0]];
      return n * toward > 0;
    };
    for (const auto& piece : pieces) {
      const P3d m = 0.5 * (piece.a + piece.b);
      // The faces of the edge this piece lies on.
      bool any_front = false;
      int found = 0;
      for (const auto& f : faces)
        for (std::size_t k = 0; k < f.size(); ++k) {
          const P3d& a = v[f[k]];
          const P3d& b = v[f[(k + 1) % f.size()]];
          if (StrL3d(a, b).Distance(m) < 1e-9 && (m - a) * (m - b) < 0) ++found, any_front = any_front || front(f);
        }
      ASSERT_EQ(found, 2) << "trial " << trial;
      EXPECT_EQ(piece.invisibility == 0, any_front) << "trial " << trial << " piece " << Show(piece.a) << " – " << Show(piece.b);
    }
  }
}

TEST(HiddenLines, ASphereHidesTheMiddleOfAnEdgeBehindIt) {
  Sphere s;
  s.Def(Orange, P3d(0, 0, 0), 1, 40);
  s.Rotate(Zaxis, 10);  // keeps the seam of the parameter grid off the silhouette
  HiddenLines h;
  h.Add(s, Black, MEDIUM);
  h.AddLine({{-3, 3, 0}, {3, 3, 0}}, Red, MEDIUM);
  std::vector<HiddenLines::Piece> red;
  for (const auto& p : h.Compute(kAlongY, kRight, kUp)) {
    if (p.line == 1) red.push_back(p);
    else EXPECT_EQ(p.invisibility, 0);  // the silhouette of a lone sphere is visible
  }
  ASSERT_EQ(red.size(), 3u);
  EXPECT_EQ(red[1].invisibility, 1);
  // Cut where the silhouette circle of radius 1 crosses, up to the mesh that hides.
  EXPECT_NEAR(red[1].a.x, -1, 2e-3);
  EXPECT_NEAR(red[1].b.x, 1, 2e-3);
}

TEST(HiddenLines, DrawRecordsSolidAndDashedPolylinesWithoutDepthTest) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = P3d(0, -30, 0);
  frame.view.camera.ortho = true;
  ScopedFrame scope(frame);
  HiddenLines h;
  h.AddPolygon({{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}}, Black, THICK);
  h.AddLine({{-3, 2, 0}, {3, 2, 0}}, Red, MEDIUM);
  h.Draw(HIDDEN_DASHED, THIN, 7, 4);
  int solid_red = 0, dashes = 0;
  for (const auto& item : frame.items) {
    const auto& line = std::get<Polyline>(item);
    EXPECT_FALSE(line.style.zbuffer);
    if (line.style.color == Red && line.style.weight == static_cast<float>(MEDIUM)) ++solid_red;
    if (line.style.color == Red && line.style.weight == static_cast<float>(THIN)) {
      ++dashes;
      for (const P3d& p : line.points) EXPECT_LE(std::fabs(p.x), 1 + 1e-9);
    }
  }
  EXPECT_EQ(solid_red, 2);
  // 2 world units at 720 / 20 pixels a unit: 72 pixels of dashes of 7 and gaps of 4.
  EXPECT_GE(dashes, 6);
  EXPECT_LE(dashes, 7);
  frame.Clear();
  h.Draw(HIDDEN_OMITTED);
  for (const auto& item : frame.items) EXPECT_NE(std::get<Polyline>(item).style.weight, static_cast<float>(THIN));
}

TEST(HiddenLines, BadInputNamesTheRule) {
  HiddenLines h;
  h.AddPolygon({{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}}, Black, THIN);
  try {
    h.Compute(V3d(1, 0, 0), V3d(1, 0, 0), V3d(0, 0, 1));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("HiddenLines::Compute: the projection direction is parallel to the image plane"),
              std::string::npos)
        << e.what();
  }
  Camera camera;
  camera.eye = P3d(0, 0.5, 0);  // beyond the triangle, looking away from it
  camera.target = P3d(0, 2, 0);
  EXPECT_THROW(h.Compute(camera), Error);  // the triangle reaches behind the eye
  EXPECT_THROW(h.AddPolygon({{0, 0, 0}, {1, 0, 0}}, Black, THIN), Error);
  EXPECT_THROW(h.AddLine({{0, 0, 0}, {std::nan(""), 0, 0}}, Black, THIN), Error);
}

}  // namespace
}  // namespace og
