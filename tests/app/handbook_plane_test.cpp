// The theorems the plane-geometry scenes of handbook 2.1 illustrate, read off their frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/geo2d/conic.h"
#include "og/geo2d/str_l2d.h"
#include "scene_tools.h"

namespace og {
namespace {

using namespace scene_tools;

std::vector<CircleArc> Circles(const Frame& frame, float weight) {
  std::vector<CircleArc> circles;
  for (const auto& item : frame.items)
    if (const auto* a = std::get_if<CircleArc>(&item))
      if (!a->filled && a->IsFullCircle() && a->style.weight == weight) circles.push_back(*a);
  return circles;
}

TEST(Fukuta, FinalHexagonIsRegularWithTheTrianglesBarycentre) {
  for (const char* name : {"fukuta1", "fukuta2"}) {
    SceneRunner runner = Runner(name);
    runner.Start();
    for (int k : {6, 50, 150}) {
      const Frame& frame = runner.DrawFrame(k);
      const auto g = Marks(frame, Blue, 0.15);
      ASSERT_EQ(g.size(), 6u) << name << " frame " << k;
      const auto s = Marks(frame, Green, 0.25);
      ASSERT_EQ(s.size(), 1u) << name;
      P2d centre;
      for (const P2d& p : g) centre += p;
      centre /= 6;
      EXPECT_TRUE(centre.IsNear(s[0], 1e-9)) << name << " frame " << k;
      for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(g[i].Distance(centre), g[0].Distance(centre), 1e-9) << name << " frame " << k;
        EXPECT_NEAR(g[i].Distance(g[(i + 1) % 6]), g[0].Distance(centre), 1e-9) << name << " frame " << k;
      }
    }
  }
}

TEST(KeplersLaw, TruePlanetSweepsEqualAreasInEqualTimes) {
  SceneRunner runner = Runner("keplers_law");
  runner.Start();
  const Real a = 8, b = 5, e = std::sqrt(a * a - b * b);
  // The focal sector from the perihelion to the point of eccentric anomaly t has area ab/2 (t − (e/a) sin t).
  auto swept = [&](const P2d& p) {
    const Real t = std::atan2(p.y / b, p.x / a);
    return 0.5 * a * b * (t - e / a * std::sin(t));
  };
  std::vector<Real> areas;
  P2d previous = Marks(runner.DrawFrame(2), Red, 0.25).at(0);
  for (int k = 3; k <= 140; ++k) {
    const P2d p = Marks(runner.DrawFrame(k), Red, 0.25).at(0);
    ASSERT_NEAR((p.x * p.x) / (a * a) + (p.y * p.y) / (b * b), 1, 1e-12) << "frame " << k;
    areas.push_back(swept(p) - swept(previous));
    previous = p;
  }
  for (Real area : areas) EXPECT_NEAR(area, areas[0], 1e-10 * areas[0]);
  EXPECT_NEAR(areas[0], 0.5 * a * b * PI / 149, 1e-10);  // N = 150 steps over half the period
}

TEST(Cassini, MarkedPointsHaveConstantProductOfFocalDistances) {
  SceneRunner runner = Runner("cassini");
  runner.Start();
  const P2d f1(-3.5, 0), f2(3.5, 0);
  for (int k : {1, 40, 90}) {
    const Frame& frame = runner.DrawFrame(k);
    Real a = -1;
    for (const auto& item : frame.items)
      if (const auto* t = std::get_if<Text>(&item)) a = std::atof(t->text.c_str() + 4);
    const auto points = Marks(frame, Red, 0.05);
    ASSERT_GT(points.size(), 300u) << "frame " << k;  // two small ovals get fewer marks than one
    // a is printed to three decimals, and the marks at the tangents through the origin step along
    // the tangent, off the oval by the square of the step
    for (const P2d& p : points) ASSERT_NEAR(p.Distance(f1) * p.Distance(f2), a * a, 1e-2 * a * a) << k;
  }
}

TEST(PencilOfCircles, CirclesOfTheTwoPencilsMeetAtRightAngles) {
  SceneRunner runner = Runner("pencil_of_circles");
  runner.Start();
  for (int k : {1, 30, 77, 200}) {
    const auto thick = Circles(runner.DrawFrame(k), static_cast<float>(MEDIUM));
    ASSERT_EQ(thick.size(), 2u);
    const Real d = thick[0].center.Distance(thick[1].center);
    // orthogonal circles: d² = r1² + r2²
    EXPECT_NEAR(d * d, Sqr(thick[0].radius) + Sqr(thick[1].radius), 1e-9 * d * d) << "frame " << k;
  }
}

Real DistanceToPolylines(const Frame& frame, const Color& col, float weight, const P2d& p) {
  Real best = 1e9;
  for (const auto& item : frame.items)
    if (const auto* l = std::get_if<Polyline>(&item))
      if (l->style.color == col && l->style.weight == weight)
        for (std::size_t i = 0; i + 1 < l->points.size(); ++i) {
          const P2d a = l->points[i].XY(), b = l->points[i + 1].XY();
          const V2d ab = b - a;
          const Real t = std::clamp((p - a) * ab / std::max(ab.SquaredLength(), 1e-300), 0.0, 1.0);
          best = std::min(best, p.Distance(a + t * ab));
        }
  return best;
}

TEST(ConfocalConics, MarkedPointsAreTheIntersectionsOfTheDrawnEllipseAndHyperbola) {
  SceneRunner runner = Runner("confocal_conics");
  runner.Start();
  for (int k : {1, 25, 120}) {
    const Frame& frame = runner.DrawFrame(k);
    const auto points = Marks(frame, Black, 0.2);
    ASSERT_EQ(points.size(), 4u);
    for (const P2d& p : points) {
      EXPECT_LT(DistanceToPolylines(frame, Red, static_cast<float>(THICK), p), 5e-3) << "frame " << k;
      EXPECT_LT(DistanceToPolylines(frame, Green, static_cast<float>(THICK), p), 5e-3) << "frame " << k;
    }
  }
}

std::vector<std::string> Texts(const Frame& frame) {
  std::vector<std::string> texts;
  for (const auto& item : frame.items)
    if (const auto* t = std::get_if<Text>(&item)) texts.push_back(t->text);
  return texts;
}

std::vector<Polyline> Lines(const Frame& frame, const Color& col, float weight) {
  std::vector<Polyline> lines;
  for (const auto& item : frame.items)
    if (const auto* l = std::get_if<Polyline>(&item))
      if (l->style.color == col && l->style.weight == weight) lines.push_back(*l);
  return lines;
}

// The largest angle between the sun's direction and a ray leaving the drop after one inner
// reflection: 4 r − 2 i at cos² i = (n² − 1) / 3 (Descartes); about 42° for water.
Real RainbowAngle(Real n) {
  const Real i = std::acos(std::sqrt((n * n - 1) / 3)), r = std::asin(std::sin(i) / n);
  return Deg(4 * r - 2 * i);
}

TEST(Rainbow, TheLargestAngleOfTheOutgoingRaysIsDescartesRainbowAngle) {
  EXPECT_NEAR(RainbowAngle(4.0 / 3), 42.0, 0.1);
  SceneRunner runner = Runner("rainbow");
  runner.Start();
  Real red = 0, violet = 0;
  for (int k = 1; k <= 800; k += 2) {
    const Frame& frame = runner.DrawFrame(k);
    const auto incoming = Lines(frame, Black, static_cast<float>(MEDIUM));
    if (incoming.empty()) continue;
    const V2d in = (incoming[0].points[1].XY() - incoming[0].points[0].XY()).Normalized();
    auto outgoing = [&](const Color& col) {
      for (const auto& l : Lines(frame, col, static_cast<float>(THIN)))
        if (l.points[1].XY().ToVector().Length() > 5.5)  // leaves the drop (radius 5)
          return Deg(std::acos(-(in * (l.points[1].XY() - l.points[0].XY()).Normalized())));
      return 0.0;
    };
    red = std::max(red, outgoing(Red));
    violet = std::max(violet, outgoing(DarkMagenta));
  }
  const Real delta = 0.0018;
  EXPECT_NEAR(red, RainbowAngle(1 / (0.75 + 4.8 * delta)), 0.2);     // the red ray, j = 6
  EXPECT_NEAR(violet, RainbowAngle(1 / (0.75 - 1.2 * delta)), 0.2);  // the violet ray, j = 0
  EXPECT_GT(red, violet);  // red is outside in a rainbow
}

TEST(PascalBrianchon, PascalPointsAreCollinear) {
  SceneRunner runner = Runner("pascal_brianchon");
  runner.Start();
  for (int k : {1, 60, 170, 290}) {
    const auto axis = Lines(runner.DrawFrame(k), Red, static_cast<float>(THICK));
    ASSERT_EQ(axis.size(), 2u);  // S0S1 and S1S2
    const P2d s0 = axis[0].points[0].XY(), s1 = axis[0].points[1].XY(), s2 = axis[1].points[1].XY();
    const Real scale = std::max({1.0, s0.Distance(s1), s1.Distance(s2)});
    EXPECT_LT(std::fabs(Cross(s1 - s0, s2 - s0)) / (scale * scale), 1e-9) << "frame " << k;
  }
}

TEST(PoleAndPolar, PolesOfTheLinesThroughQRunOnItsPolar) {
  SceneRunner runner = Runner("pole_and_polar");
  runner.Start();
  for (int k : {1, 40, 100, 250}) {
    const Frame& frame = runner.DrawFrame(k);
    const auto q = Lines(frame, Green, static_cast<float>(MEDIUM));
    const auto t = Marks(frame, Blue, 0.2);
    const auto p = Marks(frame, Red, 0.2);
    ASSERT_EQ(q.size(), 1u);
    ASSERT_EQ(t.size(), 1u);
    const StrL2d polar(q[0].points[0].XY(), q[0].points[1].XY());
    EXPECT_LT(polar.Distance(t[0]) / std::max(1.0, t[0].ToVector().Length()), 1e-9) << "frame " << k;
    EXPECT_LT(polar.Distance(p[0]), 1e-9) << "frame " << k;  // the polar of Q passes through P
  }
}

TEST(RefractionOnLine, RefractedRaysAreNormalsOfTheCharacteristicConic) {
  SceneRunner runner = Runner("refraction_on_line");
  runner.Start();
  int checked = 0;
  for (int k : {1, 80, 300}) {
    const Frame& frame = runner.DrawFrame(k);
    const Real ior = std::atof(Texts(frame).at(0).c_str() + std::string("index of refraction ").size());
    if (std::fabs(ior - 1) < 0.05) continue;
    // The conic with foci Eye (0, −2) and its mirror image (0, −8), main semi-axis e / ior (e = 3).
    const Real a = 3 / ior;
    Conic conic;
    conic.Def(Black, 100, P2d(0, -5 + a), P2d(0, -2), P2d(0, -8), ior > 1 ? HYPERBOLA : ELLIPSE);
    for (const auto& ray : Lines(frame, DarkGray, static_cast<float>(THIN))) {
      const StrL2d r(ray.points[0].XY(), ray.points[1].XY());
      P2d s1, s2;
      if (conic.SectionWithStraightLine(r, s1, s2) < 1) continue;
      // at one of its points on the conic the ray is the normal
      Real best = 1;
      for (const P2d& x : {s1, s2}) best = std::min(best, std::fabs(conic.GetTangent(x).GetDir() * r.GetDir()));
      EXPECT_LT(best, 2e-3) << "frame " << k << " ior " << ior;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

TEST(Isoptic, PointsOfTheIsopticSeeTheEllipseUnderOmega) {
  SceneRunner runner = Runner("isoptic");
  runner.Start();
  Conic ellipse;
  ellipse.Def(Black, 100, Origin2d, P2d(6, 0), P2d(0, 4));
  for (int k : {1, 120}) {
    const Frame& frame = runner.DrawFrame(k);
    Real omega = -1;
    for (const std::string& t : Texts(frame))
      if (t.rfind("ω = ", 0) == 0) omega = std::atof(t.c_str() + std::string("ω = ").size());
    ASSERT_GT(omega, 0) << "ω is printed";
    const auto blue = Lines(frame, Blue, static_cast<float>(MEDIUM));
    ASSERT_FALSE(blue.empty());
    int checked = 0;
    for (const auto& line : blue)
      for (std::size_t i = 0; i < line.points.size(); i += 23) {
        const P2d p = line.points[i].XY();
        P2d t1, t2;  // the points of contact of the tangents from p lie on its polar
        ASSERT_EQ(ellipse.SectionWithStraightLine(ellipse.GetPolar(p), t1, t2), 2);
        const Real seen = std::fabs(Angle(t1 - p, t2 - p));
        EXPECT_NEAR(seen, omega, 0.06) << "frame " << k << " point " << i;  // ω is printed to 0.1°
        ++checked;
      }
    EXPECT_GT(checked, 5);
  }
}


// Figure 2.44: both theorems on the screen in every frame — Brianchon's point in the picture, on
// the three drawn diagonals of the tangent hexagon; the six tangents drawn through the vertices
// of that hexagon; every Pascal point on the two drawn sides it belongs to; the six points and
// the three Pascal points spread out.
TEST(PascalBrianchon, BothTheoremsShowInEveryFrame) {
  SceneRunner runner = Runner("pascal_brianchon");
  runner.Start();
  const Real tol = 1e-9;
  for (int k = 1; k <= 300; k += 23) {
    const Frame& frame = runner.DrawFrame(k);
    const auto s = Marks(frame, Red, 0.25), q = Marks(frame, Blue, 0.3), six = Marks(frame, Black, 0.18),
               tu = Marks(frame, Blue, 0.15);
    ASSERT_EQ(s.size(), 3u);
    ASSERT_EQ(q.size(), 1u);
    ASSERT_EQ(six.size(), 6u);
    ASSERT_EQ(tu.size(), 6u);
    std::vector<P2d> all = s;
    all.insert(all.end(), q.begin(), q.end());
    all.insert(all.end(), six.begin(), six.end());
    all.insert(all.end(), tu.begin(), tu.end());
    for (const P2d& p : all) EXPECT_TRUE(std::fabs(p.x) < 15 && std::fabs(p.y) < 10) << "frame " << k;
    const auto diagonals = Segments(frame, Blue, static_cast<float>(MEDIUM));
    ASSERT_EQ(diagonals.size(), 3u);
    for (const auto& [a, b] : diagonals) EXPECT_LT(DistanceToSegment(q[0], a, b), tol) << "frame " << k;
    const auto sides = Segments(frame, Green, static_cast<float>(THIN));
    ASSERT_EQ(sides.size(), 6u);
    for (const P2d& p : s) {
      int on = 0;
      for (const auto& [a, b] : sides) on += DistanceToSegment(p, a, b) < tol;
      EXPECT_EQ(on, 2) << "frame " << k << ": a Pascal point on two drawn sides";
    }
    const auto tangents = Segments(frame, LightBlue, static_cast<float>(THIN));
    ASSERT_EQ(tangents.size(), 6u);
    for (const P2d& p : tu) {
      int on = 0;
      for (const auto& [a, b] : tangents) on += DistanceToSegment(p, a, b) < tol;
      EXPECT_EQ(on, 2) << "frame " << k << ": a vertex of the tangent hexagon on two drawn tangents";
    }
    Real span = 0, closest = 1e9;
    for (const P2d& a : s)
      for (const P2d& b : s) span = std::max(span, a.Distance(b));
    for (std::size_t i = 0; i < 6; ++i)
      for (std::size_t j = 0; j < i; ++j) closest = std::min(closest, six[i].Distance(six[j]));
    EXPECT_GT(span, 14) << "frame " << k << ": a long Pascal line";
    EXPECT_GT(closest, 2.5) << "frame " << k << ": the six points apart";
  }
}

// The handbook's step (Figure 2.13): no circle of either pencil is drawn twice.
TEST(PencilOfCircles, NoCircleIsDrawnTwice) {
  SceneRunner runner = Runner("pencil_of_circles");
  runner.Start();
  const auto circles = Circles(runner.DrawFrame(1), static_cast<float>(THIN));
  int red = 0, green = 0;
  for (std::size_t i = 0; i < circles.size(); ++i) {
    red += circles[i].style.color == LightRed;
    green += circles[i].style.color == LightGreen;
    for (std::size_t j = 0; j < i; ++j) {
      const CircleArc &a = circles[i], &b = circles[j];
      const Real apart = a.center.Distance(b.center) + std::fabs(a.radius - b.radius);
      EXPECT_GT(apart, 0.02 * (a.radius + b.radius)) << "circles " << i << " and " << j;
    }
  }
  EXPECT_EQ(red, 20);
  EXPECT_EQ(green, 20);
}

// Figure 2.15: the animation shows both shapes, two ovals (a < e) for a good part of its frames.
TEST(Cassini, TwoOvalsAndOneOvalTakeTurns) {
  SceneRunner runner = Runner("cassini");
  runner.Start();
  const int frames = runner.Info().frames;
  int two = 0;
  for (int k = 1; k <= frames; ++k) {
    const auto points = Marks(runner.DrawFrame(k), Red, 0.05);  // every frame drawn: A moves in Draw
    bool apart = !points.empty();
    for (const P2d& p : points) apart = apart && std::fabs(p.x) > 0.1;  // no point on the y-axis
    two += apart;
  }
  EXPECT_GT(two, frames / 5) << "two ovals in " << two << " of " << frames << " frames";
  EXPECT_LT(two, frames * 3 / 5) << "two ovals in " << two << " of " << frames << " frames";
}

// Figure 2.45: the caustics up to order k of the ellipse (frames 1 to 4) and of the circle with E
// at infinity (frames 5 to 7); the circle's first one is the nephroid.
TEST(ConicCaustic, CausticsUpToOrderKAndTheNephroidOfTheCircle) {
  SceneRunner runner = Runner("conic_caustic");
  runner.Start();
  const Color order[5] = {Black, Blue, Green, Magenta, Orange};
  for (int k = 1; k <= 7; ++k) {
    const Frame& frame = runner.DrawFrame(k);
    const int n = k <= 4 ? k : k - 4;
    for (int i = 1; i <= 4; ++i)
      EXPECT_EQ(Lines(frame, order[i], static_cast<float>(THIN)).empty(), i > n) << "frame " << k << " order " << i;
  }
  // (x² + y² − R²/4)³ = 108 (R/4)⁴ y² for parallel light along x on the circle of radius R = 5
  const Frame& frame = runner.DrawFrame(5);
  const Real R = 5, a = R / 4;
  int checked = 0;
  for (const auto& l : Lines(frame, Blue, static_cast<float>(THIN)))
    for (const P3d& p : l.points) {
      if (!std::isfinite(p.x)) continue;
      const Real r2 = p.x * p.x + p.y * p.y;
      EXPECT_NEAR(std::pow(r2 - 4 * a * a, 3), 108 * std::pow(a, 4) * p.y * p.y, 1e-6 * std::pow(R, 6));
      ++checked;
    }
  EXPECT_GE(checked, 200);
}

// Figure 2.63: the lines through F2 at the angle ω meet the circle over the major axis in four
// points; the normals there are tangents of the ellipse, and the parallelogram they form has its
// vertices on the isoptics (seen under ω or 180° − ω).
TEST(Isoptic, TheConstructionOfFigure263) {
  SceneRunner runner = Runner("isoptic");
  runner.Start();
  Conic ellipse;
  ellipse.Def(Black, 100, Origin2d, P2d(6, 0), P2d(0, 4));
  for (int k : {1, 90, 200}) {
    const Frame& frame = runner.DrawFrame(k);
    Real omega = -1;
    for (const std::string& t : Texts(frame))
      if (t.rfind("ω = ", 0) == 0) omega = std::atof(t.c_str() + std::string("ω = ").size());
    for (const char* name : {"1", "1'", "2", "2'"}) EXPECT_TRUE(HasLabel(frame, name)) << name;
    const auto tangents = Segments(frame, Green, static_cast<float>(THIN));
    ASSERT_EQ(tangents.size(), 4u);
    for (const auto& [a, b] : tangents) {
      P2d s1, s2;  // a tangent meets the ellipse in one point
      const StrL2d t(a, b);
      const int n = ellipse.SectionWithStraightLine(t, s1, s2);
      EXPECT_TRUE(n == 1 || (n == 2 && s1.Distance(s2) < 1e-4)) << "frame " << k;
    }
    std::vector<P2d> vertices = Marks(frame, Red, 0.2), blue = Marks(frame, Blue, 0.2);
    ASSERT_EQ(vertices.size(), 2u);
    ASSERT_EQ(blue.size(), 2u);
    vertices.insert(vertices.end(), blue.begin(), blue.end());
    for (std::size_t i = 0; i < 4; ++i) {
      P2d t1, t2;
      ASSERT_EQ(ellipse.SectionWithStraightLine(ellipse.GetPolar(vertices[i]), t1, t2), 2);
      const Real seen = std::fabs(Angle(t1 - vertices[i], t2 - vertices[i]));
      EXPECT_NEAR(seen, i < 2 ? 180 - omega : omega, 0.06) << "frame " << k << " vertex " << i;
      int on = 0;  // each vertex on two of the drawn tangents
      for (const auto& [a, b] : tangents) on += DistanceToSegment(vertices[i], a, b) < 1e-9;
      EXPECT_EQ(on, 2);
    }
  }
}

// The names the text uses: P, p, Q, q, t (and T while it is in the picture).
TEST(PoleAndPolar, ThePointsAndLinesAreNamed) {
  SceneRunner runner = Runner("pole_and_polar");
  runner.Start();
  for (int k : {1, 80}) {
    const Frame& frame = runner.DrawFrame(k);
    for (const char* name : {"P", "p", "Q", "q", "t"}) EXPECT_TRUE(HasLabel(frame, name)) << name << " frame " << k;
  }
  EXPECT_TRUE(HasLabel(runner.DrawFrame(80), "T"));
}

}  // namespace
}  // namespace og
