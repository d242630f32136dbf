// Differential test against OpenCASCADE: thousands of seeded random Bézier and B-spline surfaces,
// integral and rational, clamped and not. Points and first partial derivatives of our
// de Casteljau / de Boor, and the points and normals of the batch grid, agree with
// Geom_BezierSurface and Geom_BSplineSurface to 1e-12 relative.
#include <gtest/gtest.h>

#include <Geom_BSplineSurface.hxx>
#include <Geom_BezierSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>

#include "og/freeform/b_spline_surface.h"
#include "og/freeform/bezier_surface.h"
#include "surface_test_helpers.h"

namespace og {
namespace {

constexpr Real kRelative = 1e-12;

// |a − b| within 1e-12 of |b| plus a scale (the net's size, or a derivative's natural bound).
#define EXPECT_CLOSE(a, b, scale, what) EXPECT_LE(((a) - (b)).Length(), kRelative * ((b).Length() + (scale))) << what

V3d Vec(const gp_Pnt& p) { return V3d(p.X(), p.Y(), p.Z()); }
V3d Vec(const gp_Vec& v) { return V3d(v.X(), v.Y(), v.Z()); }

void Poles(const freeform::Net& net, const freeform::NetWeights& w, TColgp_Array2OfPnt& poles,
           TColStd_Array2OfReal& weights) {
  for (std::size_t i = 0; i < net.size(); ++i)
    for (std::size_t j = 0; j < net[i].size(); ++j) {
      const P3d& p = net[i][j];
      poles.SetValue(static_cast<int>(i) + 1, static_cast<int>(j) + 1, gp_Pnt(p.x, p.y, p.z));
      weights.SetValue(static_cast<int>(i) + 1, static_cast<int>(j) + 1, w[i][j]);
    }
}

// Distinct knots and their multiplicities, as OpenCASCADE takes them.
void Split(const std::vector<Real>& t, std::vector<Real>& knots, std::vector<int>& mults) {
  knots.clear();
  mults.clear();
  for (Real x : t) {
    if (!knots.empty() && knots.back() == x) ++mults.back();
    else {
      knots.push_back(x);
      mults.push_back(1);
    }
  }
}

TColStd_Array1OfReal Reals(const std::vector<Real>& x) {
  TColStd_Array1OfReal a(1, static_cast<int>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) a.SetValue(static_cast<int>(i) + 1, x[i]);
  return a;
}

TColStd_Array1OfInteger Ints(const std::vector<int>& x) {
  TColStd_Array1OfInteger a(1, static_cast<int>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) a.SetValue(static_cast<int>(i) + 1, x[i]);
  return a;
}

// Our single points and derivatives, and the batch grid, against the peer's D0 and D1.
template <class Ours, class Theirs>
void Compare(Ours& ours, const Theirs& occ, std::mt19937_64& rng, Real scale, Real d_scale, int trial) {
  std::uniform_real_distribution<Real> unit(0, 1);
  std::vector<Real> us = {ours.u1, ours.u2}, vs = {ours.v1, ours.v2};
  for (int k = 0; k < 5; ++k) us.push_back(ours.u1 + (ours.u2 - ours.u1) * unit(rng));
  for (int k = 0; k < 6; ++k) vs.push_back(ours.v1 + (ours.v2 - ours.v1) * unit(rng));
  std::sort(us.begin(), us.end());
  std::sort(vs.begin(), vs.end());
  std::vector<P3d> grid(us.size() * vs.size());
  std::vector<V3d> normals(grid.size());
  ours.GridPoints(us, vs, grid.data(), normals.data());
  for (std::size_t i = 0; i < us.size(); ++i)
    for (std::size_t j = 0; j < vs.size(); ++j) {
      const Real u = us[i], v = vs[j];
      gp_Pnt p;
      gp_Vec du, dv;
      occ->D1(u, v, p, du, dv);
      const V3d point = Vec(p), su_occ = Vec(du), sv_occ = Vec(dv);
      V3d su, sv;
      ours.FirstDerivatives(u, v, su, sv);
      EXPECT_CLOSE(ours.SurfacePoint(u, v).ToVector(), point, scale, "point, trial " << trial << " u " << u << " v " << v);
      EXPECT_CLOSE(grid[i * vs.size() + j].ToVector(), point, scale, "grid, trial " << trial << " u " << u << " v " << v);
      EXPECT_CLOSE(su, su_occ, d_scale, "S_u, trial " << trial << " u " << u << " v " << v);
      EXPECT_CLOSE(sv, sv_occ, d_scale, "S_v, trial " << trial << " u " << u << " v " << v);
      // The normal's error grows as the derivatives turn parallel: compare where it is well defined.
      const V3d cross = su_occ ^ sv_occ;
      const Real sine = cross.Length() / (su_occ.Length() * sv_occ.Length());
      if (sine > 1e-2) {
        // A relative error δ in each derivative turns the normal by up to (δ_u + δ_v) / sine.
        const Real du_rel = (su_occ.Length() + d_scale) / su_occ.Length(), dv_rel = (sv_occ.Length() + d_scale) / sv_occ.Length();
        EXPECT_LE((normals[i * vs.size() + j] - cross.Normalized()).Length(), kRelative * (du_rel + dv_rel) / sine)
            << "normal, trial " << trial << " u " << u << " v " << v;
      }
    }
}

TEST(OpenCascade, BezierSurfacesAgree) {
  std::mt19937_64 rng(51);
  int surfaces = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const bool rational = trial % 2 == 1;
    const int m = 1 + trial % 7, n = 1 + (trial / 7) % 6;
    const auto net = test::RandomNet(rng, m + 1, n + 1);
    const auto w = rational ? test::RandomWeights(rng, m + 1, n + 1)
                            : freeform::NetWeights(m + 1, std::vector<Real>(n + 1, 1));
    TColgp_Array2OfPnt poles(1, m + 1, 1, n + 1);
    TColStd_Array2OfReal weights(1, m + 1, 1, n + 1);
    Poles(net, w, poles, weights);
    Handle(Geom_BezierSurface) occ = rational ? new Geom_BezierSurface(poles, weights) : new Geom_BezierSurface(poles);
    const Real scale = test::NetScale(net);
    // A derivative is bounded by about degree · (w_max / w_min) times the net's size.
    Real ratio = 1;
    if (rational) {
      Real lo = 1e300, hi = 0;
      for (const auto& row : w)
        for (Real x : row) lo = std::min(lo, x), hi = std::max(hi, x);
      ratio = hi / lo;
    }
    const Real d_scale = scale * std::max(m, n) * ratio;
    if (rational) {
      RatBezierSurface ours;
      ours.Def(Yellow, 10, 10, net, w);
      Compare(ours, occ, rng, scale, d_scale, trial);
    } else {
      BezierSurface ours;
      ours.Def(Yellow, 10, 10, net);
      Compare(ours, occ, rng, scale, d_scale, trial);
    }
    ++surfaces;
  }
  EXPECT_EQ(surfaces, 1500);
}

TEST(OpenCascade, BSplineSurfacesAgree) {
  std::mt19937_64 rng(52);
  std::uniform_real_distribution<Real> unit(0, 1);
  int surfaces = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const bool rational = trial % 2 == 1;
    const int pu = 1 + trial % 5, pv = 1 + (trial / 5) % 5;
    const int rows = pu + 1 + static_cast<int>(unit(rng) * 8), cols = pv + 1 + static_cast<int>(unit(rng) * 8);
    const auto tu = test::RandomKnots(rng, rows + pu + 1, pu, unit(rng) < 0.5);
    const auto tv = test::RandomKnots(rng, cols + pv + 1, pv, unit(rng) < 0.5);
    const auto net = test::RandomNet(rng, rows, cols);
    const auto w = rational ? test::RandomWeights(rng, rows, cols)
                            : freeform::NetWeights(rows, std::vector<Real>(cols, 1));
    TColgp_Array2OfPnt poles(1, rows, 1, cols);
    TColStd_Array2OfReal weights(1, rows, 1, cols);
    Poles(net, w, poles, weights);
    std::vector<Real> ku, kv;
    std::vector<int> mu, mv;
    Split(tu, ku, mu);
    Split(tv, kv, mv);
    Handle(Geom_BSplineSurface) occ =
        rational ? new Geom_BSplineSurface(poles, weights, Reals(ku), Reals(kv), Ints(mu), Ints(mv), pu, pv)
                 : new Geom_BSplineSurface(poles, Reals(ku), Reals(kv), Ints(mu), Ints(mv), pu, pv);
    const Real scale = test::NetScale(net);
    Real d_scale = scale * std::max(pu, pv) * (rational ? 4 : 1);
    if (rational) {
      NURBS_Surf ours;
      ours.Def(Yellow, 10, 10, tu, tv, net, w);
      Standard_Real a, b, c, d;
      occ->Bounds(a, b, c, d);
      ASSERT_EQ(ours.u1, a) << trial;
      ASSERT_EQ(ours.u2, b) << trial;
      ASSERT_EQ(ours.v1, c) << trial;
      ASSERT_EQ(ours.v2, d) << trial;
      Compare(ours, occ, rng, scale, d_scale, trial);
    } else {
      NUBS_Surf ours;
      ours.Def(Yellow, 10, 10, tu, tv, net);
      Compare(ours, occ, rng, scale, d_scale, trial);
    }
    ++surfaces;
  }
  EXPECT_EQ(surfaces, 3000);
}

}  // namespace
}  // namespace og
