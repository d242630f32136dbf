// Bad input to the spline classes: one og::Error each, naming the curve and the rule broken.
#include <gtest/gtest.h>

#include "og/core/error.h"
#include "og/curves/b_spline_curve.h"
#include "og/curves/bezier_curve.h"
#include "expect_error.h"

namespace og {
namespace {

using test::ExpectError;

const P2d P[4] = {{0, 0}, {1, 2}, {3, 2}, {4, 0}};

TEST(SplineBadInput, FewerPointsThanTheOrderNeeds) {
  NUBS2d c;
  const Real t[9] = {0, 0, 0, 0, 0, 1, 1, 1, 1};  // order 5 from 9 knots and 4 points
  ExpectError([&] { c.Def(Black, 50, 9, t, 4, P); }, {"NUBS2d::Def", "order 5", "at least 5 control points"});
  NURBS3d d;
  const P3d q[1] = {{0, 0, 0}};
  ExpectError([&] { d.Def(Black, 50, 1, q, 2); }, {"NURBS3d::Def", "at least 2 control points"});
}

TEST(SplineBadInput, KnotsThatDecrease) {
  NUBS2d c;
  const Real t[8] = {0, 0, 0, 2, 1, 3, 3, 3};
  ExpectError([&] { c.Def(Black, 50, 8, t, 4, P); }, {"NUBS2d::Def", "must not decrease", "knot 4"});
}

TEST(SplineBadInput, KnotCountThatDoesNotFitThePointCount) {
  NUBS3d c;
  const P3d q[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1}};
  const Real t[4] = {0, 1, 2, 3};
  ExpectError([&] { c.Def(Black, 50, 4, t, 4, q); }, {"NUBS3d::Def", "more knots than points"});
  ExpectError([&] { c.Def(Black, 50, 3, {0, 0, 0, 1, 1, 1}, std::vector<P3d>(q, q + 4)); },
              {"NUBS3d::Def", "4 control points of order 3 need 7 knots, got 6"});
}

TEST(SplineBadInput, KnotsOfTooHighMultiplicityOrAnEmptyDomain) {
  NUBS2d c;
  ExpectError([&] { c.Def(Black, 50, 2, {0, 0, 1, 1, 1, 2}, std::vector<P2d>(P, P + 4)); }, {"occurs more than 2 times"});
  ExpectError([&] { c.Def(Black, 50, 2, {0, 1, 1, 1, 1, 2}, std::vector<P2d>(P, P + 4)); }, {"NUBS2d::Def"});
  ExpectError([&] { c.Def(Black, 50, 4, {0, 0, 0, 0, 0, 0, 0, 0}, std::vector<P2d>(P, P + 4)); }, {"domain", "empty"});
}

TEST(SplineBadInput, NegativeWeights) {
  NURBS2d c;
  const Real w[4] = {1, 2, -1, 1};
  ExpectError([&] { c.Def(Black, 50, 4, P, w, 2); }, {"NURBS2d::Def", "non-negative", "weight 2"});
  const Real ok[4] = {1, 2, 1, 1};
  c.Def(Black, 50, 4, P, ok, 2);
  ExpectError([&] { c.SetWeight(1, -3); }, {"NURBS2d::SetWeight", "non-negative"});
  NUBS2d integral;
  ExpectError([&] { integral.Def(Black, 50, 2, {0, 0, 1, 2, 3, 3}, std::vector<P2d>(P, P + 4), {1, 2, 1, 1}); },
              {"NUBS2d::Def", "no weights"});
  RatBezierCurve3d b;
  ExpectError([&] { b.Def(Black, 50, {P3d(0, 0, 0), P3d(1, 1, 1)}, {1, -1}); }, {"RatBezierCurve3d::Def", "non-negative"});
}

TEST(SplineBadInput, ParametersOutsideTheDomain) {
  NUBS2d c;
  c.Def(Black, 50, 4, P, 2);  // domain [0, 1]
  ExpectError([&] { c.CurvePoint(1.5); }, {"NUBS2d", "parameter 1.5", "outside the domain [0, 1]"});
  ExpectError([&] { c.FirstDerivative(-0.2); }, {"NUBS2d", "outside the domain"});
  const std::vector<Real> u = {0, 0.5, 1.2};
  ExpectError([&] { c.CurvePoints(u); }, {"NUBS2d", "outside the domain"});
  const std::vector<Real> unsorted = {0, 0.5, 0.2};
  ExpectError([&] { c.CurvePoints(unsorted); }, {"NUBS2d", "sorted", "u[2]"});
  ExpectError([&] { c.InsertKnot(2); }, {"NUBS2d", "InsertKnot", "outside the domain"});
  // A hundredth of the domain beyond the ends still evaluates (difference quotients at the ends).
  EXPECT_TRUE(std::isfinite(c.CurvePoint(1.005).x));
}

TEST(SplineBadInput, IndicesAndOtherArguments) {
  NUBS2d c;
  ExpectError([&] { c.CurvePoint(0); }, {"NUBS2d::CurvePoint", "not defined"});
  c.Def(Black, 50, 4, P, 2);
  ExpectError([&] { c.GetControlPoint(4); }, {"NUBS2d::GetControlPoint", "index 4", "0 … 3"});
  ExpectError([&] { c.GetKnot(-1); }, {"NUBS2d::GetKnot", "index -1"});
  ExpectError([&] { c.Def(Black, 50, 4, P, -1); }, {"NUBS2d::Def", "continuity class must be ≥ 0"});
  const Real t[7] = {0, 0, 0, 0.5, 1, 1, 1};
  c.Def(Black, 50, 7, t, 4, P);
  c.InsertKnot(0.5);
  c.InsertKnot(0.5);
  ExpectError([&] { c.InsertKnot(0.5); }, {"InsertKnot", "already occurs 3 times"});
  const P2d nan[2] = {{0, 0}, {std::nan(""), 1}};
  ExpectError([&] { c.Def(Black, 50, 2, nan, 1); }, {"NUBS2d::Def", "not finite"});
}

}  // namespace
}  // namespace og
