// Differential test against OpenCASCADE: thousands of seeded random Bézier and B-spline curves,
// integral and rational, in the plane and in space. Points and first and second derivatives of
// our de Casteljau / de Boor, and the points of the batch kernel, agree with Geom_BezierCurve,
// Geom_BSplineCurve and Geom2d_BSplineCurve to 1e-12 relative.
#include <gtest/gtest.h>

#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_BezierCurve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BezierCurve.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array1OfPnt2d.hxx>
#include <algorithm>

#include "og/curves/b_spline_curve.h"
#include "og/curves/bezier_curve.h"
#include "random_knots.h"
#include "test_helpers.h"

namespace og {
namespace {

constexpr Real kRelative = 1e-12;

// A random knot vector for OpenCASCADE's rules: interior knots at most `degree` times, the end
// knots at most degree + 1 times (clamped or not).
std::vector<Real> Knots(std::mt19937_64& rng, int count, int degree) {
  std::uniform_real_distribution<Real> unit(0, 1);
  const bool clamped = unit(rng) < 0.5;
  return test::RandomKnots(rng, count, degree, clamped);
}

// Distinct knots and their multiplicities (1-based arrays, as OpenCASCADE wants them).
void Split(const std::vector<Real>& t, TColStd_Array1OfReal*& knots, TColStd_Array1OfInteger*& mults) {
  std::vector<Real> k;
  std::vector<int> m;
  for (Real x : t) {
    if (!k.empty() && k.back() == x) ++m.back();
    else {
      k.push_back(x);
      m.push_back(1);
    }
  }
  knots = new TColStd_Array1OfReal(1, static_cast<int>(k.size()));
  mults = new TColStd_Array1OfInteger(1, static_cast<int>(k.size()));
  for (std::size_t i = 0; i < k.size(); ++i) {
    knots->SetValue(static_cast<int>(i) + 1, k[i]);
    mults->SetValue(static_cast<int>(i) + 1, m[i]);
  }
}

Real Scale(const std::vector<P3d>& p) {
  Real s = 1;
  for (const P3d& q : p) s = std::max(s, q.ToVector().Length());
  return s;
}

// |a − b| within 1e-12 of |b| plus a scale: the size of the control polygon for points, and its
// natural bound for derivatives where the test says so.
#define EXPECT_CLOSE(a, b, scale, what) EXPECT_LE(((a) - (b)).Length(), kRelative * ((b).Length() + (scale))) << what

TEST(OpenCascade, BSplineCurvesInSpaceAgree) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<Real> unit(0, 1);
  int curves = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const bool rational = trial % 2 == 1;
    const int degree = 1 + trial % 7, pnum = degree + 1 + static_cast<int>(unit(rng) * 12);
    const auto p = test::RandomPoints3d(rng, pnum);
    std::vector<Real> w(static_cast<std::size_t>(pnum), 1);
    if (rational)
      for (Real& x : w) x = 0.5 + 1.5 * unit(rng);
    const auto t = Knots(rng, pnum + degree + 1, degree);

    TColgp_Array1OfPnt poles(1, pnum);
    TColStd_Array1OfReal weights(1, pnum);
    for (int i = 0; i < pnum; ++i) {
      poles.SetValue(i + 1, gp_Pnt(p[i].x, p[i].y, p[i].z));
      weights.SetValue(i + 1, w[i]);
    }
    TColStd_Array1OfReal* knots;
    TColStd_Array1OfInteger* mults;
    Split(t, knots, mults);
    Handle(Geom_BSplineCurve) occ = rational ? new Geom_BSplineCurve(poles, weights, *knots, *mults, degree)
                                             : new Geom_BSplineCurve(poles, *knots, *mults, degree);
    delete knots;
    delete mults;

    NURBS3d ours;
    ours.Def(Black, 50, degree + 1, t, p, w);
    ASSERT_NEAR(ours.u1, occ->FirstParameter(), 0);
    ASSERT_NEAR(ours.u2, occ->LastParameter(), 0);
    const Real scale = Scale(p);
    std::vector<Real> u;
    for (int s = 0; s < 40; ++s) u.push_back(ours.u1 + (ours.u2 - ours.u1) * unit(rng));
    u.push_back(ours.u1);
    u.push_back(ours.u2);
    std::sort(u.begin(), u.end());
    const auto batch = ours.CurvePoints(u);
    const auto batch_d1 = ours.FirstDerivatives(u);
    for (std::size_t i = 0; i < u.size(); ++i) {
      gp_Pnt q;
      gp_Vec d1, d2;
      occ->D2(u[i], q, d1, d2);
      const P3d point(q.X(), q.Y(), q.Z());
      const V3d v1(d1.X(), d1.Y(), d1.Z()), v2(d2.X(), d2.Y(), d2.Z());
      // Derivatives at a knot are one-sided; OpenCASCADE and we both take the span to the right.
      EXPECT_CLOSE(ours.CurvePoint(u[i]).ToVector(), point.ToVector(), scale, "de Boor, trial " << trial << " u " << u[i]);
      EXPECT_CLOSE(batch[i].ToVector(), point.ToVector(), scale, "batch, trial " << trial << " u " << u[i]);
      EXPECT_CLOSE(ours.FirstDerivative(u[i]), v1, scale, "D1, trial " << trial << " u " << u[i]);
      EXPECT_CLOSE(batch_d1[i], v1, scale, "batch D1, trial " << trial << " u " << u[i]);
      if (degree >= 2) {
        EXPECT_CLOSE(ours.SecondDerivative(u[i]), v2, scale, "D2, trial " << trial << " u " << u[i]);
      }
    }
    ++curves;
  }
  EXPECT_EQ(curves, 2000);
}

TEST(OpenCascade, BSplineCurvesInThePlaneAgree) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<Real> unit(0, 1);
  for (int trial = 0; trial < 1000; ++trial) {
    const bool rational = trial % 2 == 0;
    const int degree = 1 + trial % 6, pnum = degree + 1 + static_cast<int>(unit(rng) * 10);
    const auto p = test::RandomPoints2d(rng, pnum);
    std::vector<Real> w(static_cast<std::size_t>(pnum), 1);
    if (rational)
      for (Real& x : w) x = 0.5 + 1.5 * unit(rng);
    const auto t = Knots(rng, pnum + degree + 1, degree);
    TColgp_Array1OfPnt2d poles(1, pnum);
    TColStd_Array1OfReal weights(1, pnum);
    for (int i = 0; i < pnum; ++i) {
      poles.SetValue(i + 1, gp_Pnt2d(p[i].x, p[i].y));
      weights.SetValue(i + 1, w[i]);
    }
    TColStd_Array1OfReal* knots;
    TColStd_Array1OfInteger* mults;
    Split(t, knots, mults);
    Handle(Geom2d_BSplineCurve) occ = rational ? new Geom2d_BSplineCurve(poles, weights, *knots, *mults, degree)
                                               : new Geom2d_BSplineCurve(poles, *knots, *mults, degree);
    delete knots;
    delete mults;
    NURBS2d ours;
    ours.Def(Black, 50, degree + 1, t, p, w);
    NUBS2d integral;
    if (!rational) integral.Def(Black, 50, degree + 1, t, p);
    Real scale = 1;
    for (const P2d& q : p) scale = std::max(scale, q.ToVector().Length());
    const auto grid = ours.CurvePoints(ours.u1, ours.u2, 33);
    for (int s = 0; s < 33; ++s) {
      const Real u = ours.u1 + (ours.u2 - ours.u1) * s / 32;
      gp_Pnt2d q;
      gp_Vec2d d1;
      occ->D1(u, q, d1);
      const V2d point(q.X(), q.Y()), v1(d1.X(), d1.Y());
      EXPECT_CLOSE(ours.CurvePoint(u).ToVector(), point, scale, "trial " << trial << " u " << u);
      EXPECT_CLOSE(grid[s].ToVector(), point, scale, "grid, trial " << trial << " u " << u);
      EXPECT_CLOSE(ours.FirstDerivative(u), v1, scale, "D1, trial " << trial << " u " << u);
      if (!rational) {
        EXPECT_CLOSE(integral.CurvePoint(u).ToVector(), point, scale, "NUBS, trial " << trial);
      }
    }
  }
}

TEST(OpenCascade, BezierCurvesAgree) {
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<Real> unit(0, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    const bool rational = trial % 2 == 1;
    const int degree = 1 + trial % 10;
    const auto p = test::RandomPoints3d(rng, degree + 1);
    std::vector<Real> w(static_cast<std::size_t>(degree + 1), 1);
    if (rational)
      for (Real& x : w) x = 0.5 + 1.5 * unit(rng);
    TColgp_Array1OfPnt poles(1, degree + 1);
    TColStd_Array1OfReal weights(1, degree + 1);
    for (int i = 0; i <= degree; ++i) {
      poles.SetValue(i + 1, gp_Pnt(p[i].x, p[i].y, p[i].z));
      weights.SetValue(i + 1, w[i]);
    }
    Handle(Geom_BezierCurve) occ = rational ? new Geom_BezierCurve(poles, weights) : new Geom_BezierCurve(poles);
    RatBezierCurve3d ours;
    ours.Def(Black, 50, p, w);
    const Real scale = Scale(p);
    // A derivative of order j is bounded by about (n · wmax / wmin)^j times the polygon's size.
    const Real ratio = *std::max_element(w.begin(), w.end()) / *std::min_element(w.begin(), w.end());
    const Real d1_scale = scale * degree * ratio, d2_scale = d1_scale * degree * ratio;
    std::vector<Real> u;
    for (int s = 0; s <= 30; ++s) u.push_back(s / 30.0);
    const auto batch = ours.CurvePoints(u);
    for (std::size_t i = 0; i < u.size(); ++i) {
      gp_Pnt q;
      gp_Vec d1, d2;
      occ->D2(u[i], q, d1, d2);
      const V3d point(q.X(), q.Y(), q.Z()), v1(d1.X(), d1.Y(), d1.Z()), v2(d2.X(), d2.Y(), d2.Z());
      EXPECT_CLOSE(ours.CurvePoint(u[i]).ToVector(), point, scale, "trial " << trial << " u " << u[i]);
      EXPECT_CLOSE(batch[i].ToVector(), point, scale, "batch, trial " << trial << " u " << u[i]);
      EXPECT_CLOSE(ours.FirstDerivative(u[i]), v1, d1_scale, "D1, trial " << trial << " u " << u[i]);
      EXPECT_CLOSE(ours.SecondDerivative(u[i]), v2, d2_scale, "D2, trial " << trial << " u " << u[i]);
    }
  }
}

}  // namespace
}  // namespace og
