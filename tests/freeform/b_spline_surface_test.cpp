// B-spline surfaces: the basis is a partition of unity, de Boor equals the basis sum, clamped
// surfaces meet their corners, knot insertion changes nothing, exact derivatives, the batch
// grid on every instruction set and thread count, closed definitions, the exact torus and
// sphere, revolution and extrusion of curves, interpolation and lofting.
#include <gtest/gtest.h>

#include "../curves/test_helpers.h"
#include "og/core/error.h"
#include "og/freeform/b_spline_surface.h"
#include "surface_test_helpers.h"

namespace og {
namespace {

struct RandomSurface {
  std::vector<Real> tu, tv;
  freeform::Net net;
  freeform::NetWeights w;
};

RandomSurface MakeRandom(std::mt19937_64& rng, int trial) {
  std::uniform_real_distribution<Real> unit(0, 1);
  RandomSurface r;
  const int pu = 1 + trial % 4, pv = 1 + (trial / 4) % 4;
  const int rows = pu + 1 + static_cast<int>(unit(rng) * 6), cols = pv + 1 + static_cast<int>(unit(rng) * 6);
  r.tu = test::RandomKnots(rng, rows + pu + 1, pu, trial % 3 != 0);
  r.tv = test::RandomKnots(rng, cols + pv + 1, pv, trial % 5 != 0);
  r.net = test::RandomNet(rng, rows, cols);
  r.w = test::RandomWeights(rng, rows, cols);
  return r;
}

TEST(NUBS_Surf, TheBasisIsAPartitionOfUnityAndDeBoorIsTheBasisSum) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<Real> unit(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const auto r = MakeRandom(rng, trial);
    NUBS_Surf s;
    s.Def(Yellow, 10, 10, r.tu, r.tv, r.net);
    for (int k = 0; k < 8; ++k) {
      const Real u = s.u1 + (s.u2 - s.u1) * (k == 0 ? 1 : unit(rng)), v = s.v1 + (s.v2 - s.v1) * (k == 1 ? 0 : unit(rng));
      Real sum_u = 0, sum_v = 0;
      V3d point(0, 0, 0);
      for (int i = 0; i < s.GetPointNumU(); ++i) {
        const Real ni = s.BaseFunctionU(i, u);
        EXPECT_GE(ni, -1e-13);  // rounding of the recursion
        sum_u += ni;
        for (int j = 0; j < s.GetPointNumV(); ++j) point += ni * s.BaseFunctionV(j, v) * r.net[i][j].ToVector();
      }
      for (int j = 0; j < s.GetPointNumV(); ++j) sum_v += s.BaseFunctionV(j, v);
      EXPECT_NEAR(sum_u, 1, 1e-13) << "trial " << trial << " u " << u;
      EXPECT_NEAR(sum_v, 1, 1e-13) << "trial " << trial << " v " << v;
      EXPECT_LE(s.SurfacePoint(u, v).Distance(P3d(point)), 1e-12 * test::NetScale(r.net)) << "trial " << trial;
    }
  }
}

TEST(NURBS_Surf, ClampedSurfacesMeetTheirCornerPoints) {
  std::mt19937_64 rng(22);
  for (int trial = 0; trial < 50; ++trial) {
    const int rows = 3 + trial % 4, cols = 2 + trial % 5;
    const auto net = test::RandomNet(rng, rows, cols);
    const auto w = test::RandomWeights(rng, rows, cols);
    NURBS_Surf s;
    s.Def(Yellow, 10, 10, net, w, trial % 3, trial % 2);
    const Real e = 1e-13 * test::NetScale(net);
    EXPECT_LE(s.SurfacePoint(s.u1, s.v1).Distance(net[0][0]), e) << trial;
    EXPECT_LE(s.SurfacePoint(s.u2, s.v1).Distance(net[rows - 1][0]), e) << trial;
    EXPECT_LE(s.SurfacePoint(s.u1, s.v2).Distance(net[0][cols - 1]), e) << trial;
    EXPECT_LE(s.SurfacePoint(s.u2, s.v2).Distance(net[rows - 1][cols - 1]), e) << trial;
  }
}

TEST(NURBS_Surf, KnotInsertionInUAndVLeavesTheSurfaceUnchanged) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<Real> unit(0, 1);
  for (int trial = 0; trial < 100; ++trial) {
    const auto r = MakeRandom(rng, trial);
    NURBS_Surf s, t;
    s.Def(Yellow, 10, 10, r.tu, r.tv, r.net, r.w);
    t.Def(Yellow, 10, 10, r.tu, r.tv, r.net, r.w);
    const Real a = s.u1 + (s.u2 - s.u1) * unit(rng), b = s.v1 + (s.v2 - s.v1) * unit(rng);
    t.InsertKnotU(a);
    t.InsertKnotV(b);
    t.InsertKnotV(b);
    EXPECT_EQ(t.GetPointNumU(), s.GetPointNumU() + 1);
    EXPECT_EQ(t.GetKnotNumV(), s.GetKnotNumV() + 2);
    for (int k = 0; k < 10; ++k) {
      const Real u = s.u1 + (s.u2 - s.u1) * unit(rng), v = s.v1 + (s.v2 - s.v1) * unit(rng);
      EXPECT_LE(t.SurfacePoint(u, v).Distance(s.SurfacePoint(u, v)), 1e-12 * test::NetScale(r.net)) << trial;
    }
  }
}

TEST(NURBS_Surf, ExactDerivativesAgreeWithExtrapolatedDifferences) {
  std::mt19937_64 rng(24);
  std::uniform_real_distribution<Real> unit(0.05, 0.95);
  for (int trial = 0; trial < 60; ++trial) {
    const auto r = MakeRandom(rng, trial);
    NURBS_Surf s;
    s.Def(Yellow, 10, 10, r.tu, r.tv, r.net, r.w);
    const Real u = s.u1 + (s.u2 - s.u1) * unit(rng), v = s.v1 + (s.v2 - s.v1) * unit(rng);
    // Away from knots, where the derivatives are one-sided.
    const auto near_knot = [](const std::vector<Real>& t, Real x) {
      for (Real k : t)
        if (std::fabs(k - x) < 1e-3) return true;
      return false;
    };
    if (near_knot(r.tu, u) || near_knot(r.tv, v)) continue;
    V3d su, sv, nu, nv, suu, suv, svv, muu, muv, mvv;
    s.FirstDerivatives(u, v, su, sv);
    test::NumericalFirst(s, u, v, nu, nv, 1e-4);
    const Real scale = test::NetScale(r.net) * 100;
    EXPECT_LE((su - nu).Length(), 1e-7 * scale) << "trial " << trial;
    EXPECT_LE((sv - nv).Length(), 1e-7 * scale) << "trial " << trial;
    s.SecondDerivatives(u, v, suu, suv, svv);
    test::NumericalSecond(s, u, v, muu, muv, mvv, 1e-4);
    EXPECT_LE((suu - muu).Length(), 1e-6 * scale * 10) << "trial " << trial;
    EXPECT_LE((suv - muv).Length(), 1e-6 * scale * 10) << "trial " << trial;
    EXPECT_LE((svv - mvv).Length(), 1e-6 * scale * 10) << "trial " << trial;
  }
}

TEST(NURBS_Surf, TheBatchGridAgreesWithSinglePointsOnEveryKernelAndThreadCount) {
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<Real> unit(0, 1);
  for (const char* isa : {"portable", "avx2", "avx512"})
    for (int threads : {1, 2}) {
      curves::ForceSplineKernelIsa(isa);
      freeform::SetGridThreads(threads);
      for (int trial = 0; trial < 12; ++trial) {
        const auto r = MakeRandom(rng, trial);
        NURBS_Surf a;
        NUBS_Surf b;
        const bool rational = trial % 2 == 0;
        if (rational) a.Def(Yellow, 10, 10, r.tu, r.tv, r.net, r.w);
        else b.Def(Yellow, 10, 10, r.tu, r.tv, r.net);
        ParamSurface& s = rational ? static_cast<ParamSurface&>(a) : b;
        std::vector<Real> us, vs;
        // Large enough for the threaded path (65,536 points) on every other trial.
        const int nu = trial % 2 ? 300 : 17, nv = trial % 2 ? 300 : 23;
        for (int i = 0; i < nu; ++i) us.push_back(s.u1 + (s.u2 - s.u1) * unit(rng));
        for (int j = 0; j < nv; ++j) vs.push_back(s.v1 + (s.v2 - s.v1) * j / (nv - 1));
        if (trial % 4 == 1) std::shuffle(vs.begin(), vs.end(), rng);
        std::vector<P3d> points(us.size() * vs.size());
        std::vector<V3d> normals(points.size());
        s.GridPoints(us, vs, points.data(), normals.data());
        for (int k = 0; k < 200; ++k) {
          const std::size_t i = rng() % us.size(), j = rng() % vs.size(), at = i * vs.size() + j;
          EXPECT_LE(points[at].Distance(s.SurfacePoint(us[i], vs[j])), 1e-12 * test::NetScale(r.net))
              << isa << " threads " << threads << " trial " << trial;
          const V3d n = s.NormalVector(us[i], vs[j]);
          // Where the normal is ill-conditioned (nearly parallel derivatives) both are rounding noise.
          V3d su, sv;
          s.FirstDerivatives(us[i], vs[j], su, sv);
          if ((su ^ sv).Length() > 1e-3 * su.Length() * sv.Length()) {
            EXPECT_LE((normals[at] - n).Length(), 1e-8) << isa << " trial " << trial;
          }
        }
      }
    }
  curves::ForceSplineKernelIsa("best");
  freeform::SetGridThreads(0);
}

TEST(NUBS_Surf, AClosedDefinitionIsPeriodicAndKeepsItsRepeatedPointsTogether) {
  std::mt19937_64 rng(26);
  const auto net = test::RandomNet(rng, 5, 4);
  NUBS_Surf s;
  s.Def(Yellow, 20, 20, net, 2, 1, true, false);
  EXPECT_TRUE(s.IsClosedInU());
  EXPECT_FALSE(s.IsClosedInV());
  EXPECT_EQ(s.GetOrderU(), 4);
  EXPECT_EQ(s.GetPointNumU(), 5 + 3);
  const Real period = s.u2 - s.u1;
  for (Real v : {0.0, 0.3, 1.0}) {
    const Real w = s.v1 + (s.v2 - s.v1) * v;
    EXPECT_LE(s.SurfacePoint(s.u1, w).Distance(s.SurfacePoint(s.u2, w)), 1e-12 * test::NetScale(net));
    EXPECT_LE(s.SurfacePoint(s.u1 + 0.3, w).Distance(s.SurfacePoint(s.u1 + 0.3 + 2 * period, w)), 1e-12 * test::NetScale(net));
  }
  // Moving a point moves its periodic copies: still closed, C² across the seam.
  s.SetControlPoint(1, 2, P3d(20, 0, 0));
  EXPECT_EQ(s.GetControlPoint(6, 2), P3d(20, 0, 0));
  V3d a, b, c, d;
  s.FirstDerivatives(s.u1, s.v1 + 0.4, a, b);
  s.FirstDerivatives(s.u2, s.v1 + 0.4, c, d);
  EXPECT_LE((a - c).Length(), 1e-10 * a.Length());
  // A grid over the whole domain closes bit for bit.
  std::vector<Real> us, vs;
  for (int i = 0; i < 20; ++i) us.push_back(s.u1 + (s.u2 - s.u1) * i / 19);
  for (int j = 0; j < 7; ++j) vs.push_back(s.v1 + (s.v2 - s.v1) * j / 6);
  std::vector<P3d> p(us.size() * vs.size());
  std::vector<V3d> n(p.size());
  s.GridPoints(us, vs, p.data(), n.data());
  for (std::size_t j = 0; j < vs.size(); ++j) {
    EXPECT_EQ(p[j], p[19 * vs.size() + j]);
    EXPECT_EQ(n[j], n[19 * vs.size() + j]);
  }
}

TEST(NURBS_Surf, TheTorusLiesOnTheExactTorusWithOutwardNormalsAndAClosedGrid) {
  const P3d c(1, -2, 0.5);
  const Real R = 4, r = 1.5;
  NURBS_Surf t;
  t.DefTorus(Yellow, 61, 31, c, R, r);
  EXPECT_TRUE(t.IsClosedInU());
  EXPECT_TRUE(t.IsClosedInV());
  std::vector<Real> us, vs;
  for (int i = 0; i < 61; ++i) us.push_back(t.u1 + (t.u2 - t.u1) * i / 60);
  for (int j = 0; j < 31; ++j) vs.push_back(t.v1 + (t.v2 - t.v1) * j / 30);
  std::vector<P3d> p(us.size() * vs.size());
  std::vector<V3d> n(p.size());
  t.GridPoints(us, vs, p.data(), n.data());
  std::mt19937_64 rng(27);
  std::uniform_real_distribution<Real> unit(0, 1);
  auto check = [&](const P3d& q, const V3d& normal, const char* what) {
    const V3d d = q - c;
    const Real rho = std::hypot(d.x, d.y);
    EXPECT_NEAR(std::hypot(rho - R, d.z), r, 1e-12 * (R + r)) << what;
    const P3d center = c + (R / rho) * V3d(d.x, d.y, 0);
    EXPECT_NEAR(normal * (q - center).Normalized(), 1, 1e-12) << what;
  };
  for (std::size_t k = 0; k < p.size(); ++k) check(p[k], n[k], "grid");
  for (int k = 0; k < 500; ++k) {
    const Real u = unit(rng), v = unit(rng);
    check(t.SurfacePoint(u, v), t.NormalVector(u, v), "single point");
  }
  for (std::size_t j = 0; j < vs.size(); ++j) EXPECT_EQ(p[j], p[60 * vs.size() + j]);
  for (std::size_t i = 0; i < us.size(); ++i) EXPECT_EQ(p[i * vs.size()], p[i * vs.size() + 30]);
}

TEST(NURBS_Surf, TheSphereLiesOnTheExactSphereWithRadialNormalsAtThePolesToo) {
  const P3d c(-1, 0.5, 2);
  const Real radius = 2.5;
  NURBS_Surf s;
  s.DefSphere(Yellow, 40, 21, c, radius);
  std::vector<Real> us, vs;
  for (int i = 0; i < 40; ++i) us.push_back(i / 39.0);
  for (int j = 0; j < 21; ++j) vs.push_back(j / 20.0);
  std::vector<P3d> p(us.size() * vs.size());
  std::vector<V3d> n(p.size());
  s.GridPoints(us, vs, p.data(), n.data());
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_NEAR(p[k].Distance(c), radius, 1e-12 * radius) << k;
    EXPECT_NEAR(n[k] * (p[k] - c).Normalized(), 1, 1e-9) << k;
  }
  EXPECT_NEAR(s.NormalVector(0.3, 0) * V3d(0, 0, -1), 1, 1e-9);  // the south pole
  EXPECT_NEAR(s.NormalVector(0.7, 1) * V3d(0, 0, 1), 1, 1e-9);   // the north pole
}

TEST(NURBS_Surf, RevolutionTurnsEveryMeridianPointAboutTheAxis) {
  std::mt19937_64 rng(28);
  std::uniform_real_distribution<Real> unit(0, 1);
  const auto q = test::RandomPoints3d(rng, 6, 5);
  const Real w[6] = {1, 0.7, 1.4, 1, 0.9, 1.2};
  NURBS3d meridian;
  meridian.Def(Black, 50, 6, q.data(), w, 2);
  const StrL3d axis(P3d(1, 2, 0), V3d(0.3, -0.2, 1));
  for (Real angle : {60.0, 135.0, 250.0, 360.0}) {
    NURBS_Surf s;
    s.DefRevolution(Yellow, 20, 20, meridian, axis, angle);
    for (int k = 0; k < 50; ++k) {
      const Real u = unit(rng), v = meridian.u1 + (meridian.u2 - meridian.u1) * unit(rng);
      const P3d p = s.SurfacePoint(u, v), m = meridian.CurvePoint(v);
      EXPECT_NEAR(axis.Distance(p), axis.Distance(m), 1e-11) << angle;
      EXPECT_NEAR(axis.GetParameter(p), axis.GetParameter(m), 1e-11) << angle;
    }
    EXPECT_LE(s.SurfacePoint(0, 0.4).Distance(meridian.CurvePoint(0.4)), 1e-12);
    P3d end = meridian.CurvePoint(0.4);
    end.Rotate(axis, angle);
    EXPECT_LE(s.SurfacePoint(1, 0.4).Distance(end), 1e-11) << angle;
    EXPECT_EQ(s.IsClosedInU(), angle == 360);
  }
}

TEST(NUBS_Surf, ExtrusionMovesTheProfileAlongTheDirection) {
  std::mt19937_64 rng(29);
  const auto q = test::RandomPoints3d(rng, 7, 5);
  NUBS3d profile;
  profile.Def(Black, 50, 7, q.data(), 2, true);
  NUBS_Surf s;
  const V3d d(1, 2, 6);
  s.DefExtrusion(Yellow, 10, 30, profile, d);
  EXPECT_TRUE(s.IsClosedInV());
  for (Real u : {0.0, 0.25, 1.0})
    for (Real v : {profile.u1, 0.5 * (profile.u1 + profile.u2), profile.u2})
      EXPECT_LE(s.SurfacePoint(u, v).Distance(profile.CurvePoint(v) + u * d), 1e-12 * 20);
}

TEST(NUBS_Surf, InterpolationPassesThroughEveryDataPoint) {
  for (ParameterChoice choice : {CHORD_LENGTH, CENTRIPETAL}) {
    std::mt19937_64 rng(30);
    std::uniform_real_distribution<Real> noise(-0.3, 0.3);
    freeform::Net data(7);
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 9; ++j)
        data[i].emplace_back(i + noise(rng), 1.3 * j + noise(rng), std::sin(i) * std::cos(0.7 * j) + noise(rng));
    for (int cu : {0, 1, 2}) {
      NUBS_Surf s;
      s.DefInterpolating(Yellow, 20, 20, data, cu, 2, choice);
      EXPECT_EQ(s.GetOrderU(), cu + 2);
      for (int i = 0; i < 7; ++i)
        for (int j = 0; j < 9; ++j) {
          const P3d p = s.SurfacePoint(s.GetInterpolationParameterU(i), s.GetInterpolationParameterV(j));
          EXPECT_LE(p.Distance(data[i][j]), 1e-11) << "choice " << choice << " C^" << cu << " at " << i << ", " << j;
        }
    }
  }
}

TEST(NURBS_Surf, ALoftPassesThroughItsSectionsOfDifferentKnots) {
  // A vase: circles of several radii at several heights, one of them a NURBS circle refined by
  // knot insertion and one a closed-looking open NURBS with other knots — all of order 3.
  std::vector<NURBS3d> sections(4);
  const Real radii[4] = {2, 1.2, 1.6, 0.8}, heights[4] = {0, 2, 4, 6};
  for (int k = 0; k < 4; ++k) {
    NURBS2d circle;
    test::DefNurbsCircle(circle, radii[k], 50);
    std::vector<P3d> p;
    std::vector<Real> w;
    for (int i = 0; i < circle.GetPointNum(); ++i) {
      p.emplace_back(circle.GetControlPoint(i).x, circle.GetControlPoint(i).y, heights[k]);
      w.push_back(circle.GetWeight(i));
    }
    std::vector<Real> t;
    for (int i = 0; i < circle.GetKnotNum(); ++i) t.push_back(circle.GetKnot(i) * (k + 1));  // other domains too
    sections[k].Def(Black, 50, 3, t, p, w);
  }
  sections[1].InsertKnot(0.3 * 2);
  sections[2].InsertKnot(0.9 * 3);
  sections[2].InsertKnot(0.1 * 3);
  NURBS_Surf vase;
  vase.DefLoft(Yellow, 20, 40, sections, 2);
  EXPECT_EQ(vase.GetOrderU(), 4);
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<Real> unit(0, 1);
  for (int k = 0; k < 4; ++k) {
    const Real u = vase.GetInterpolationParameterU(k);
    for (int s = 0; s < 30; ++s) {
      const Real t = unit(rng);
      NURBS3d& c = sections[k];
      EXPECT_LE(vase.SurfacePoint(u, t).Distance(c.CurvePoint(c.u1 + (c.u2 - c.u1) * t)), 1e-11) << "section " << k;
    }
  }
}

std::vector<Real> KnotsU(const NUBS_Surf& s) {
  std::vector<Real> t;
  for (int i = 0; i < s.GetKnotNumU(); ++i) t.push_back(s.GetKnotU(i));
  return t;
}
std::vector<Real> KnotsV(const NUBS_Surf& s) {
  std::vector<Real> t;
  for (int j = 0; j < s.GetKnotNumV(); ++j) t.push_back(s.GetKnotV(j));
  return t;
}

// The patches of a NUBS_Surf of degrees ≤ 3 (POV-Ray's bicubic_patch): one for each pair of knot
// spans of the shaded range, u-span by u-span, each evaluating to the surface over its spans.
void ExpectPatchesAreTheSurface(NUBS_Surf& s, Real scale, std::mt19937_64& rng, const std::string& what) {
  std::uniform_real_distribution<Real> unit(0, 1);
  const std::optional<Shape> shape = s.NativeShape();
  ASSERT_TRUE(shape) << what;
  const auto& patches = std::get<BezierPatchShape>(shape->form).patches;
  const auto eu = test::SpanEnds(KnotsU(s), s.u1, s.u2), ev = test::SpanEnds(KnotsV(s), s.v1, s.v2);
  ASSERT_EQ(patches.size(), (eu.size() - 1) * (ev.size() - 1)) << what;
  for (std::size_t k = 0; k < patches.size(); ++k) {
    const std::size_t a = k / (ev.size() - 1), b = k % (ev.size() - 1);
    for (int n = 0; n < 6; ++n) {
      const Real x = n == 0 ? 0 : unit(rng), y = n == 0 ? 1 : unit(rng);
      const P3d expected = s.SurfacePoint(eu[a] + x * (eu[a + 1] - eu[a]), ev[b] + y * (ev[b + 1] - ev[b]));
      EXPECT_LE(test::BicubicPoint(patches[k], x, y).Distance(expected), 1e-12 * scale)
          << what << ", patch " << k << " at (" << x << ", " << y << ")";
    }
  }
}

TEST(NUBS_Surf, SplitsExactlyIntoBicubicPatchesAtItsKnots) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<Real> unit(0, 1);
  int checked = 0;
  for (int trial = 0; trial < 64; ++trial) {
    const auto r = MakeRandom(rng, trial);
    NUBS_Surf s;
    s.Def(Yellow, 10, 10, r.tu, r.tv, r.net);
    if (trial % 3 == 2) {  // a part of the domain shaded: the patches end where it does
      const Real du = s.u2 - s.u1, dv = s.v2 - s.v1;
      s.u1 += 0.3 * unit(rng) * du;
      s.v2 -= 0.3 * unit(rng) * dv;
    }
    if (s.GetOrderU() > 4 || s.GetOrderV() > 4) {
      EXPECT_FALSE(s.NativeShape()) << "trial " << trial;  // degree 4: triangles
      continue;
    }
    ExpectPatchesAreTheSurface(s, test::NetScale(r.net), rng, "trial " + std::to_string(trial));
    ++checked;
  }
  EXPECT_GE(checked, 30);
  // Closed definitions (periodic knots, the ends of the domain single knots) split the same way.
  for (int trial = 0; trial < 6; ++trial) {
    const auto net = test::RandomNet(rng, 6 + trial, 5 + trial);
    NUBS_Surf s;
    s.Def(Yellow, 10, 10, net, trial % 3, 1 + trial % 2, trial % 2 == 0, true);
    ExpectPatchesAreTheSurface(s, test::NetScale(net), rng, "closed trial " + std::to_string(trial));
  }
  // Rational surfaces have no bicubic_patch.
  const auto r = MakeRandom(rng, 0);
  NURBS_Surf rational;
  rational.Def(Yellow, 10, 10, r.tu, r.tv, r.net, r.w);
  EXPECT_FALSE(rational.NativeShape());
}

}  // namespace
}  // namespace og
