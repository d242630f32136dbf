// Bad input to the spline surfaces and sweeps: one og::Error each, naming the surface and the rule.
#include <gtest/gtest.h>

#include "og/core/error.h"
#include "og/freeform/b_spline_surface.h"
#include "og/freeform/bezier_surface.h"
#include "og/freeform/path_surface.h"
#include "og/freeform/tube_surface.h"
#include "../curves/expect_error.h"

namespace og {
namespace {

using test::ExpectError;

freeform::Net Grid(int rows, int cols) {
  freeform::Net net(static_cast<std::size_t>(rows));
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) net[i].emplace_back(i, j, (i * j) % 3);
  return net;
}

class Line : public ParamCurve3d {
 public:
  Line() { Def(Black, 10, 0, 1); }
  P3d CurvePoint(Real t) override { return P3d(t, 2 * t, 0); }
};

// (t³, t², 0): its tangent vanishes at t = 0.
class Cusp : public ParamCurve3d {
 public:
  Cusp() { Def(Black, 10, -1, 1); }
  P3d CurvePoint(Real t) override { return P3d(t * t * t, t * t, 0); }
  V3d FirstDerivative(Real t) override { return V3d(3 * t * t, 2 * t, 0); }
  V3d SecondDerivative(Real t) override { return V3d(6 * t, 2, 0); }
};

TEST(SurfaceBadInput, RaggedNets) {
  auto net = Grid(3, 4);
  net[1].pop_back();
  BezierSurface b;
  ExpectError([&] { b.Def(Yellow, 10, 10, net); }, {"BezierSurface::Def", "ragged", "row 1 has 3 points"});
  NURBS_Surf s;
  ExpectError([&] { s.Def(Yellow, 10, 10, net, 2, 2); }, {"NURBS_Surf::Def", "ragged"});
  ExpectError([&] { s.Def(Yellow, 10, 10, Grid(3, 4), freeform::NetWeights(3, std::vector<Real>(3, 1)), 1, 1); },
              {"NURBS_Surf::Def", "weights", "shape"});
  NUBS_Surf i;
  ExpectError([&] { i.DefInterpolating(Yellow, 10, 10, net, 2, 2); }, {"NUBS_Surf::DefInterpolating", "ragged"});
  ExpectError([&] { b.Def(Yellow, 10, 10, freeform::Net{}); }, {"BezierSurface::Def", "empty"});
}

TEST(SurfaceBadInput, FewerPointsThanTheOrderNeeds) {
  BezierSurface b;
  ExpectError([&] { b.Def(Yellow, 10, 10, Grid(1, 4)); }, {"BezierSurface::Def", "at least 2 × 2"});
  NUBS_Surf s;
  // Order 4 in u from 7 knots and 3 rows.
  ExpectError([&] { s.Def(Yellow, 10, 10, {0, 0, 0, 0, 1, 1, 1}, {0, 0, 1, 1}, Grid(3, 2)); },
              {"NUBS_Surf::Def (in u)", "order 4", "at least 4 control points"});
  ExpectError([&] { s.Def(Yellow, 10, 10, Grid(1, 5), 2, 2); }, {"NUBS_Surf::Def", "at least 2 × 2"});
}

TEST(SurfaceBadInput, KnotsThatDecreaseOrDoNotFitTheNet) {
  NURBS_Surf s;
  ExpectError([&] { s.Def(Yellow, 10, 10, {0, 0, 0, 2, 1, 3, 3, 3}, {0, 0, 1, 1}, Grid(5, 2)); },
              {"NURBS_Surf::Def (in u)", "must not decrease", "knot 4"});
  ExpectError([&] { s.Def(Yellow, 10, 10, {0, 0, 1, 1}, {0, 1, 2}, Grid(2, 3)); },
              {"NURBS_Surf::Def", "3 control points in v need more knots than points"});
  ExpectError([&] { s.Def(Yellow, 10, 10, {0, 0, 1, 1}, {0, 0, 0, 0, 0, 0}, Grid(2, 3)); },
              {"NURBS_Surf::Def (in v)", "domain", "empty"});
}

TEST(SurfaceBadInput, NegativeOrNonFiniteWeightsAndPoints) {
  RatBezierSurface b;
  ExpectError([&] { b.Def(Yellow, 10, 10, Grid(2, 2), {{1, 1}, {-1, 1}}); },
              {"RatBezierSurface::Def", "non-negative", "weight (1, 0)"});
  NURBS_Surf s;
  ExpectError([&] { s.Def(Yellow, 10, 10, Grid(3, 3), {{1, 1, 1}, {1, NAN, 1}, {1, 1, 1}}, 1, 1); },
              {"NURBS_Surf::Def", "weight (1, 1)"});
  s.Def(Yellow, 10, 10, Grid(3, 3), 1, 1);
  ExpectError([&] { s.SetWeight(0, 0, -2); }, {"NURBS_Surf::SetWeight", "non-negative"});
  ExpectError([&] { s.SetControlPoint(0, 0, P3d(INFINITY, 0, 0)); }, {"NURBS_Surf::SetControlPoint", "not finite"});
  ExpectError([&] { s.GetControlPoint(3, 0); }, {"NURBS_Surf::GetControlPoint", "index (3, 0)"});
  BezierSurface integral;
  ExpectError([&] { integral.Def(Yellow, 10, 10, Grid(2, 2), {{1, 1}, {2, 1}}); }, {"BezierSurface::Def", "no weights"});
}

TEST(SurfaceBadInput, ParametersOutsideTheDomainAndKnotsThatCannotBeInserted) {
  NUBS_Surf s;
  s.Def(Yellow, 10, 10, Grid(4, 4), 2, 2);
  ExpectError([&] { s.SurfacePoint(5, 0.5); }, {"NUBS_Surf", "u = 5", "outside the domain"});
  ExpectError([&] { s.InsertKnotV(-1); }, {"NUBS_Surf::InsertKnotV", "outside the domain"});
  ExpectError([&] { s.InsertKnotU(0); }, {"NUBS_Surf::InsertKnotU", "already occurs 4 times"});
  NURBS_Surf t;
  ExpectError([&] { t.DefTorus(Yellow, 10, 10, Origin, 1, 2); }, {"NURBS_Surf::DefTorus", "0 < r < R"});
  ExpectError([&] { t.DefSphere(Yellow, 10, 10, Origin, 0); }, {"NURBS_Surf::DefSphere", "positive"});
  NUBS3d meridian;
  const P3d p[3] = {{1, 0, 0}, {2, 0, 1}, {1, 0, 2}};
  meridian.Def(Black, 10, 3, p, 1);
  ExpectError([&] { t.DefRevolution(Yellow, 10, 10, meridian, Zaxis, 400); }, {"NURBS_Surf::DefRevolution", "angle"});
  ExpectError([&] { t.DefExtrusion(Yellow, 10, 10, meridian, V3d(0, 0, 0)); }, {"NURBS_Surf::DefExtrusion", "direction"});
  ExpectError([&] { s.DefLoft(Yellow, 10, 10, {meridian}, 2); }, {"NUBS_Surf::DefLoft", "at least 2 section"});
  NUBS3d quadratic;
  const P3d q[4] = {{1, 0, 0}, {2, 0, 1}, {1, 0, 2}, {0, 0, 3}};
  quadratic.Def(Black, 10, 4, q, 2);
  ExpectError([&] { s.DefLoft(Yellow, 10, 10, {meridian, quadratic}, 2); }, {"NUBS_Surf::DefLoft", "one order"});
  ExpectError([&] { s.DefInterpolating(Yellow, 10, 10, {{{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, {1, 0, 0}}}, 1, 1); },
              {"NUBS_Surf::DefInterpolating", "all rows coincide"});
  ExpectError(
      [&] {
        s.DefInterpolating(Yellow, 10, 10, {{{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, {1, 0, 0}}, {{0, 1, 0}, {1, 1, 0}}}, 1, 1);
      },
      {"NUBS_Surf::DefInterpolating", "rows 0 and 1 coincide"});
}

TEST(SweepBadInput, APathWithAZeroTangentOrAStraightPathWithTheFrenetFrame) {
  Cusp cusp;
  Line line;
  L3d square;
  square.Def(Black, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  PathSurface s;
  // 21 frames over [−1, 1] meet t = 0.
  ExpectError([&] { s.Def(Yellow, 10, 10, cusp, square, ROTATION_MINIMIZING_FRAME, 0, 1, 21); },
              {"PathSurface::Def", "tangent vanishes", "u = 0"});
  ExpectError([&] { s.Def(Yellow, 10, 10, line, square, FRENET_FRAME); },
              {"PathSurface::Def", "Frenet frame is undefined", "ROTATION_MINIMIZING_FRAME"});
  ExpectError([&] { s.Def(Yellow, 10, 10, line, square, ROTATION_MINIMIZING_FRAME, 0, -1); },
              {"PathSurface::Def", "end scale"});
  ExpectError([&] { s.Def(Yellow, 10, 10, line, square, ROTATION_MINIMIZING_FRAME, 0, 1, 1); },
              {"PathSurface::Def", "at least 2 frames"});
  L3d one;
  one.Def(Black, {{0, 0, 0}});
  ExpectError([&] { s.Def(Yellow, 10, 10, line, one); }, {"PathSurface::Def", "at least 2 points"});
  ExpectError([&] { s.SurfacePoint(0, 0); }, {"PathSurface::SurfacePoint", "not defined"});
  TubeSurface tube;
  ExpectError([&] { tube.Def(Yellow, 10, 10, line, 0); }, {"TubeSurface::Def", "radius must be positive"});
  ExpectError([&] { tube.Def(Yellow, 10, 10, cusp, 0.1, ROTATION_MINIMIZING_FRAME, 21); },
              {"TubeSurface::Def", "tangent vanishes"});
  ExpectError([&] { s.DefExtrusion(Yellow, 10, 10, line, V3d(0, 0, 0)); }, {"PathSurface::DefExtrusion", "direction"});
  ExpectError([&] { s.DefRevolution(Yellow, 10, 10, line, Zaxis, 0); }, {"PathSurface::DefRevolution", "angle"});
}

}  // namespace
}  // namespace og
