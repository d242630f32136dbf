// Unit tests of the GL-free front end every backend shares (private headers of src/render/frontend).
#include <gtest/gtest.h>

#include <cmath>

#include "../../src/render/frontend/arc_tessellation.h"
#include "../../src/render/frontend/polygon_tessellator.h"
#include "../../src/render/frontend/utf8.h"

namespace og::frontend {
namespace {

Real MaxChordDeviation(Real sweep, Real radius, int segments) { return radius * (1 - std::cos(sweep / segments / 2)); }

TEST(ArcTessellationTest, ChordsStayWithinTheTolerance) {
  for (const Real tolerance : {kArcTolerancePixels, 0.5})
    for (const Real r : {3.0, 50.0, 400.0, 5000.0}) {
      const int n = ArcSegmentCount(2 * PI, r, tolerance);
      EXPECT_LE(MaxChordDeviation(2 * PI, r, n), tolerance) << "radius " << r;
      if (n > 8) {
        EXPECT_GT(MaxChordDeviation(2 * PI, r, n - 1), tolerance * 0.9) << "radius " << r << ": not minimal";
      }
    }
  EXPECT_EQ(ArcSegmentCount(2 * PI, 0.1), 8);  // tiny circles still get 8 chords
  EXPECT_EQ(ArcSegmentCount(PI / 2, 1e12), 65536);  // huge ones are bounded
  EXPECT_EQ(ArcSegmentCount(NAN, 400), 8);
  EXPECT_LT(ArcSegmentCount(PI / 2, 400), ArcSegmentCount(2 * PI, 400));
}

TEST(ArcTessellationTest, PointsRunFromStartToEnd) {
  CircleArc arc;
  arc.center = {1, 2};
  arc.radius = 3;
  arc.start = PI / 2;
  arc.sweep = -PI / 2;  // clockwise
  std::vector<P3d> points;
  ArcPoints(arc, 8, points);
  ASSERT_EQ(points.size(), 9u);
  EXPECT_NEAR(points.front().x, 1, 1e-12);
  EXPECT_NEAR(points.front().y, 5, 1e-12);
  EXPECT_NEAR(points.back().x, 4, 1e-12);
  EXPECT_NEAR(points.back().y, 2, 1e-12);
}

Real Area(const std::vector<P3d>& triangles) {
  Real area = 0;
  for (std::size_t i = 0; i + 2 < triangles.size(); i += 3)
    area += std::abs(((triangles[i + 1] - triangles[i]) ^ (triangles[i + 2] - triangles[i])).z) / 2;
  return area;
}

TEST(PolygonTessellatorTest, HoleIsLeftOutByTheEvenOddRule) {
  PolygonTessellator tessellator;
  std::vector<P3d> triangles;
  tessellator.Triangulate({{{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}}, {{1, 1, 0}, {3, 1, 0}, {3, 3, 0}, {1, 3, 0}}},
                          V3d(0, 0, 1), triangles);
  EXPECT_EQ(triangles.size() % 3, 0u);
  EXPECT_NEAR(Area(triangles), 16 - 4, 1e-9);
}

TEST(PolygonTessellatorTest, SelfIntersectingLoopNeedsNewVertices) {
  PolygonTessellator tessellator;
  std::vector<P3d> triangles;
  tessellator.Triangulate({{{0, 0, 0}, {2, 2, 0}, {2, 0, 0}, {0, 2, 0}}}, V3d(0, 0, 1), triangles);  // a bow tie
  EXPECT_NEAR(Area(triangles), 2, 1e-9);
}

TEST(PolygonTessellatorTest, NonFiniteLoopsAreIgnored) {
  PolygonTessellator tessellator;
  std::vector<P3d> triangles;
  tessellator.Triangulate({{{0, 0, 0}, {NAN, 0, 0}, {1, 1, 0}}, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}, V3d(0, 0, 1), triangles);
  EXPECT_NEAR(Area(triangles), 0.5, 1e-12);
}

TEST(Utf8Test, DecodesGreekAndDegreeAndReplacesGarbage) {
  std::vector<char32_t> cp;
  DecodeUtf8("γ°a", cp);
  EXPECT_EQ(cp, (std::vector<char32_t>{U'γ', U'°', U'a'}));
  DecodeUtf8("\xff" "b\xce", cp);  // a stray byte and a truncated sequence
  EXPECT_EQ(cp, (std::vector<char32_t>{U'\uFFFD', U'b', U'\uFFFD'}));
  // An overlong '/' and a surrogate are not valid UTF-8 either: one U+FFFD a byte.
  EXPECT_EQ(DecodeUtf8("\xC0\xAF" "\xED\xA0\x80"), std::vector<char32_t>(5, U'\uFFFD'));
}

TEST(Utf8Test, ValidUtf8KeepsValidTextAndReplacesEachBadByte) {
  EXPECT_EQ(ValidUtf8("γ=65°"), "γ=65°");
  EXPECT_EQ(ValidUtf8("a\xFF\xC3" "b"), "a\uFFFD\uFFFD" "b");
  EXPECT_EQ(DecodeUtf8(ValidUtf8("x\xF0\x9F")), DecodeUtf8("x\xF0\x9F"));  // one decoder for both
}

}  // namespace
}  // namespace og::frontend
