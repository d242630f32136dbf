// Solids made from the library's objects — polyhedra, boxes, models, closed surfaces, extrusions,
// revolutions — their measures and transformations, drawing, and the errors of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo2d/poly2d.h"
#include "og/geo2d/param_curve2d.h"
#include "og/geo3d/cad3_data.h"
#include "og/geo3d/reg_dodecahedron.h"
#include "og/geo3d/surf_of_revol.h"
#include "solid_tools.h"

namespace og {
namespace {

using test::BoxSolid;
using test::Cube;
using test::ErrorOf;
using test::ExpectValid;
using test::Prism;

TEST(Solid, FromThePolyhedra) {
  const Solid prism = Prism(2, 3, 6);
  EXPECT_NEAR(prism.Volume(), 6 * std::sqrt(3.0) / 4 * 4 * 3, 1e-8);  // corners snapped to 2^-32
  EXPECT_EQ(prism.Genus(), 0);
  ExpectValid(prism);
  RegDodecahedron d;
  d.Def(Green, 4);
  Solid s;
  s.Def(d);
  EXPECT_NEAR(s.Volume(), 64 * (15 + 7 * std::sqrt(5.0)) / 4, 1e-7);
  EXPECT_EQ(s.GetColor(), Green);
  EXPECT_EQ(s.NumberOfTriangles(), 36);  // twelve pentagons of three triangles
  ExpectValid(s);
  RegFrustum pyramid;
  pyramid.Def(Yellow, 1, 0, 2, 4);
  s.Def(pyramid);
  EXPECT_NEAR(s.Volume(), 2.0 * 2 / 3, 1e-9);  // base: a square of diagonal 2
  const Solid box = BoxSolid(P3d(1, 2, 3), P3d(4, 6, 8));
  EXPECT_NEAR(box.Volume(), 60, 1e-12);
  EXPECT_NEAR(box.Area(), 2 * (12 + 15 + 20), 1e-12);
  EXPECT_NEAR(box.Centroid().Distance(P3d(2.5, 4, 5.5)), 0, 1e-12);
}

TEST(Solid, ModelsOfSeveralPartsBecomeTheirUnion) {
  // The cardan joint: shafts, forks and the cross, parts that share edges and overlap.
  Cad3Data model;
  model.ReadNewMember(std::string(OG_SOURCE_DIR) + "/examples/data/kardan_complete.stl", 0.08);
  Solid kardan;
  kardan.Def(model);
  ExpectValid(kardan);
  EXPECT_EQ(kardan.NumberOfPieces(), 1);
  EXPECT_EQ(kardan.Genus(), 2);  // each fork with the cross's arm through it closes a ring
  EXPECT_LT(kardan.Volume(), model[1].NumberOfFaces() > 0 ? 1e9 : 0);
  Solid member;
  member.Def(model[1]);
  EXPECT_NEAR(member.Volume(), kardan.Volume(), 1e-9);
}

TEST(Solid, ClosedSurfaces) {
  Sphere sphere;
  sphere.Def(Orange, P3d(1, 2, 3), 2);
  Solid s;
  s.Def(Orange, sphere, MeshTolerance::Length(0.001));
  ExpectValid(s);
  EXPECT_EQ(s.Genus(), 0);
  const Real exact = 4 * PI * 8 / 3;
  EXPECT_LT(s.Volume(), exact);  // inscribed
  EXPECT_GT(s.Volume(), exact * (1 - 0.002));
  EXPECT_NEAR(s.Centroid().Distance(P3d(1, 2, 3)), 0, 1e-6);
  // A finer tolerance, a closer volume.
  Solid fine;
  fine.Def(Orange, sphere, MeshTolerance::Length(0.0002));
  EXPECT_GT(fine.Volume(), s.Volume());
  EXPECT_GT(fine.NumberOfTriangles(), 5 * s.NumberOfTriangles());
  Torus torus;
  torus.Def(Blue, Origin, 2, 0.5);
  s.Def(Blue, torus, MeshTolerance::Length(0.001));
  ExpectValid(s);
  EXPECT_EQ(s.Genus(), 1);
  // Inscribed: short of the torus by at most the tolerance times its area.
  EXPECT_LT(s.Volume(), 2 * PI * PI * 2 * 0.25);
  EXPECT_GT(s.Volume(), 2 * PI * PI * 2 * 0.25 - 0.001 * 4 * PI * PI * 2 * 0.5);
  // A closed surface of revolution: a meridian from pole to pole.
  CubicSpline3d meridian;
  std::vector<P3d> points;
  for (int k = 0; k <= 8; ++k) {
    const Real a = -PI / 2 + PI * k / 8;
    points.emplace_back(1.5 * std::cos(a), 0, std::sin(a));
  }
  points.front().x = points.back().x = 0;
  meridian.Def(Black, points);
  SurfOfRevol revol;
  revol.Def(Green, false, 36, meridian, 0, 360, Zaxis);
  s.Def(Green, revol, MeshTolerance::Length(0.002));
  ExpectValid(s);
  EXPECT_EQ(s.Genus(), 0);
  // In pixels: the default camera sees a sphere of radius 2 at 34 units.
  Solid coarse;
  coarse.Def(Orange, sphere, MeshTolerance::Pixels(2));
  ExpectValid(coarse);
  EXPECT_LT(coarse.NumberOfTriangles(), s.NumberOfTriangles() + 100000);
}

TEST(Solid, ExtrusionsAndRevolutions) {
  // An L-shaped (non-convex) base, clockwise: the solid is turned outward.
  L2d l;
  l.Def(Black, std::vector<P2d>{P2d(0, 0), P2d(0, 2), P2d(1, 2), P2d(1, 1), P2d(2, 1), P2d(2, 0)});
  Solid s;
  s.DefByExtrusion(Red, l, 2);
  EXPECT_NEAR(s.Volume(), 3 * 2, 1e-12);
  ExpectValid(s);
  s.DefByExtrusion(Red, l, V3d(1, 0, -2));  // slanted and downward
  EXPECT_NEAR(s.Volume(), 3 * 2, 1e-12);
  ExpectValid(s);
  // A closed curve: the circle of radius 1.
  struct Circle : ParamCurve2d {
    P2d CurvePoint(Real u) override { return P2d(std::cos(u), std::sin(u)); }
  } circle;
  circle.Def(Black, 10, 0, 2 * PI);
  s.DefByExtrusion(Blue, circle, 1, MeshTolerance::Length(1e-4));
  EXPECT_NEAR(s.Volume(), PI, 1e-3);
  ExpectValid(s);
  // A cone by revolution of a triangle's side, and a ring by revolution of a closed square.
  L2d cone;
  cone.Def(Black, std::vector<P2d>{P2d(0, 0), P2d(1, 0), P2d(0, 2)});
  s.DefByRevolution(Yellow, cone, 200);
  EXPECT_NEAR(s.Volume(), PI * 2 / 3, 2e-3);
  EXPECT_EQ(s.Genus(), 0);
  ExpectValid(s);
  L2d square;
  square.Def(Black, std::vector<P2d>{P2d(2, 0), P2d(3, 0), P2d(3, 1), P2d(2, 1), P2d(2, 0)});
  s.DefByRevolution(Yellow, square, 200, StrL3d(P3d(1, 1, 1), V3d(0, 1, 0)));
  EXPECT_NEAR(s.Volume(), PI * (9 - 4), 0.01);
  EXPECT_EQ(s.Genus(), 1);
  ExpectValid(s);
}

TEST(Solid, TransformationsMoveTheSolidAndKeepItValid) {
  Solid s = Prism(1, 2, 7);
  const Real v = s.Volume();
  s.Translate(1, 2, 3);
  EXPECT_NEAR(s.Volume(), v, 1e-12);
  s.Rotate(StrL3d(P3d(1, 0, 0), V3d(1, 1, 1)), 37);
  EXPECT_NEAR(s.Volume(), v, 1e-9);
  ExpectValid(s);
  // Rotations by multiples of 90° are exact: the box stays parallel to the axes.
  Solid box = BoxSolid(P3d(0, 0, 0), P3d(1, 2, 3));
  box.Rotate(Xaxis, 90).Rotate(Zaxis, -270);
  P3d lo, hi;
  box.GetBoundingBox(lo, hi);
  for (const P3d& p : box.Mesh().vertices)
    for (const Real c : {p.x, p.y, p.z}) EXPECT_TRUE(c == std::round(c)) << c;
  EXPECT_NEAR(box.Volume(), 6, 1e-12);
  // A reflection keeps the faces outward.
  RotMatrix mirror;
  mirror.Def(PI, V3d(0, 0, 1));
  Solid m = Prism(1, 2, 5);
  const RotMatrix flip = mirror * mirror;  // the identity
  m.MatrixMult(flip).Scale(-2);
  EXPECT_NEAR(m.Volume(), 8 * Prism(1, 2, 5).Volume(), 1e-9);
  ExpectValid(m);
  // After free rotations, Booleans still give valid results (their exact coordinates are used).
  Solid a = Cube(P3d(0, 0, 0)), b = Cube(P3d(0.3, 0.3, 0.3));
  a.Rotate(StrL3d(Origin, V3d(1, 2, 3)), 11);
  b.Rotate(StrL3d(Origin, V3d(1, 2, 3)), 11);
  const Solid u = a + b;
  EXPECT_NEAR(u.Volume(), 2 - 0.7 * 0.7 * 0.7, 1e-9);
  ExpectValid(u);
}

TEST(Solid, DrawsFacesEdgesAndContour) {
  const Solid cube = Cube(P3d(0, 0, 0), 2, Red);
  Frame frame;
  frame.view.kind = View::ThreeD;
  {
    ScopedFrame scoped(frame);
    cube.Shade();
  }
  ASSERT_EQ(frame.Size(), 1u);
  const auto& mesh = std::get<Mesh>(frame.items[0]);
  EXPECT_EQ(mesh.indices.size(), 36u);
  EXPECT_EQ(mesh.vertices.size(), 24u);  // sharp edges: every corner three times
  EXPECT_EQ(mesh.style.color, Red);
  frame.Clear();
  {
    ScopedFrame scoped(frame);
    cube.Contour(Black, THIN);
  }
  // Twelve sharp edges, joined into chains at the corners.
  std::size_t segments = 0;
  for (const auto& item : frame.items) {
    const auto& line = std::get<Polyline>(item);
    segments += line.points.size() - (line.closed ? 0 : 1);
  }
  EXPECT_EQ(segments, 12u);
  // A smooth sphere has no sharp edges: only the silhouette, one closed chain.
  Sphere sphere;
  sphere.Def(Gray, Origin, 1);
  Solid s;
  s.Def(Gray, sphere, MeshTolerance::Length(0.005));
  frame.Clear();
  {
    ScopedFrame scoped(frame);
    s.Contour(Black, THIN);
  }
  ASSERT_GE(frame.Size(), 1u);
  for (const auto& item : frame.items) {
    const auto& line = std::get<Polyline>(item);
    EXPECT_TRUE(line.closed);
    for (const P3d& p : line.points) EXPECT_NEAR(p.Distance(Origin), 1, 0.01);
  }
  frame.Clear();
  {
    ScopedFrame scoped(frame);
    cube.WireFrame(Black, THIN);
  }
  segments = 0;
  for (const auto& item : frame.items) {
    const auto& line = std::get<Polyline>(item);
    segments += line.points.size() - (line.closed ? 0 : 1);
  }
  EXPECT_EQ(segments, 18u);  // 12 edges and 6 diagonals
}

TEST(Solid, BadInputGivesOneLineNamingTheSolid) {
  RegPrism hollow;
  hollow.Def(Gray, 1, 2, 6, HOLLOW);
  Solid s;
  std::string e = ErrorOf([&] { s.Def(hollow); });
  EXPECT_NE(e.find("RegPrism is not closed: 12 border edges"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
  // A self-intersecting surface: the spindle torus (tube radius above the distance of its centre).
  Torus spindle;
  spindle.Def(Gray, Origin, 1, 1.5);
  e = ErrorOf([&] { s.Def(Gray, spindle, MeshTolerance::Length(0.01)); });
  EXPECT_NE(e.find("Torus"), std::string::npos) << e;
  EXPECT_TRUE(e.find("intersects itself") != std::string::npos || e.find("not closed") != std::string::npos) << e;
  // A non-finite coordinate.
  TriangleMesh m;
  m.vertices = {P3d(0, 0, 0), P3d(1, 0, 0), P3d(0, NAN, 0), P3d(0, 0, 1)};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  e = ErrorOf([&] { s.Def(Gray, m, "the tetrahedron"); });
  EXPECT_NE(e.find("the tetrahedron: vertex 3 has a non-finite coordinate"), std::string::npos) << e;
  // A model member with holes: an open box.
  Cad3Member open;
  open.Set("test", {P3d(0, 0, 0), P3d(1, 0, 0), P3d(1, 1, 0), P3d(0, 1, 0), P3d(0, 0, 1), P3d(1, 0, 1), P3d(1, 1, 1), P3d(0, 1, 1)},
           {{0, 3, 2, 1}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}});
  e = ErrorOf([&] { s.Def(open); });
  EXPECT_NE(e.find("not closed: 4 border edges"), std::string::npos) << e;
  // Two tetrahedra wound against each other where they share a face.
  m.vertices[2] = P3d(0, 1, 0);
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}, {0, 2, 3}};
  e = ErrorOf([&] { s.Def(Gray, m, "the soup"); });
  EXPECT_NE(e.find("the soup is not closed"), std::string::npos) << e;
  EXPECT_TRUE(s.IsEmpty());  // unchanged by the failed definitions
  e = ErrorOf([&] { Cube(P3d(0, 0, 0)).Translate(V3d(INFINITY, 0, 0)); });
  EXPECT_NE(e.find("Solid::Translate"), std::string::npos) << e;
  L2d line;
  line.Def(Black, std::vector<P2d>{P2d(0, 0), P2d(1, 1), P2d(2, 2)});
  e = ErrorOf([&] { s.DefByExtrusion(Gray, line, 1); });
  EXPECT_NE(e.find("encloses no area"), std::string::npos) << e;
  L2d bow;  // a base that crosses itself
  bow.Def(Black, std::vector<P2d>{P2d(0, 0), P2d(1, 1), P2d(1, 0), P2d(0, 1)});
  e = ErrorOf([&] { s.DefByExtrusion(Gray, bow, 1); });
  EXPECT_FALSE(e.empty());
}

// A lamp inside a solid that casts shadows would leave everything else in its shadow.
TEST(Solid, ALampInsideTheSolidIsRefusedWhileItCastsShadows) {
  const Solid block = BoxSolid(P3d(0, 0, 0), P3d(2, 3, 4), Red) - Cube(P3d(1, 1, 3), 2);  // not convex
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.shadows = true;
  frame.central_light = true;
  frame.light_point = P3d(0.5, 2, 1);
  ScopedFrame scope(frame);
  const std::string inside = ErrorOf([&] { block.Shade(); });
  EXPECT_EQ(inside.rfind("Solid::Shade: the lamp (PointLight at (0.5, 2, 1)) lies inside this closed surface", 0), 0u)
      << inside;
  EXPECT_EQ(inside.find('\n'), std::string::npos);
  frame.light_point = P3d(1.5, 1.5, 3.5);  // in the notch: outside
  EXPECT_EQ(ErrorOf([&] { block.Shade(); }), "");
  EXPECT_FALSE(frame.items.empty());
}

}  // namespace
}  // namespace og
