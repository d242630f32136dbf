// Splines side by side with OpenCASCADE in one binary: the same cubic space curve with 100
// poles (integral and rational) at 1,000,000 sorted parameters — OpenCASCADE's
// Geom_BSplineCurve::D0/D1 and GeomAdaptor_Curve::D0/D1 (with its span cache) against our
// de Boor, exact derivative, and the batch kernel (points at a sorted array and on a uniform
// grid, first derivatives at the sorted array; each instruction set);
// and de Casteljau for degree 5 against Geom_BezierCurve. Results: bench/README.md.
#include <benchmark/benchmark.h>

#include <GeomAdaptor_Curve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BezierCurve.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <algorithm>
#include <random>
#include <vector>

#include "og/curves/b_spline_curve.h"
#include "og/curves/bezier_curve.h"

namespace og {
namespace {

constexpr int kPoles = 100, kDegree = 3, kParameters = 1000000;

// The benchmark curve, once in each library: a wavy space curve, uniform clamped knots.
struct Fixture {
  std::vector<P3d> poles;
  std::vector<Real> weights, knots, params;
  Handle(Geom_BSplineCurve) occ_integral, occ_rational;
  NUBS3d integral;
  NURBS3d rational;

  Fixture() {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<Real> unit(0, 1);
    for (int i = 0; i < kPoles; ++i) {
      poles.emplace_back(10 * std::cos(0.3 * i) + unit(rng), 10 * std::sin(0.3 * i) + unit(rng), 0.2 * i);
      weights.push_back(0.5 + 1.5 * unit(rng));
    }
    const int spans = kPoles - kDegree;
    for (int i = 0; i <= kDegree; ++i) knots.push_back(0);
    for (int i = 1; i < spans; ++i) knots.push_back(i);
    for (int i = 0; i <= kDegree; ++i) knots.push_back(spans);
    TColgp_Array1OfPnt p(1, kPoles);
    TColStd_Array1OfReal w(1, kPoles), k(1, spans + 1);
    TColStd_Array1OfInteger m(1, spans + 1);
    for (int i = 0; i < kPoles; ++i) {
      p.SetValue(i + 1, gp_Pnt(poles[i].x, poles[i].y, poles[i].z));
      w.SetValue(i + 1, weights[i]);
    }
    for (int i = 0; i <= spans; ++i) {
      k.SetValue(i + 1, i);
      m.SetValue(i + 1, i == 0 || i == spans ? kDegree + 1 : 1);
    }
    occ_integral = new Geom_BSplineCurve(p, k, m, kDegree);
    occ_rational = new Geom_BSplineCurve(p, w, k, m, kDegree);
    integral.Def(Black, 50, kDegree + 1, knots, poles);
    rational.Def(Black, 50, kDegree + 1, knots, poles, weights);
    for (int i = 0; i < kParameters; ++i) params.push_back(spans * unit(rng));
    std::sort(params.begin(), params.end());
  }
};

Fixture& TheFixture() {
  static Fixture f;
  return f;
}

const Handle(Geom_BSplineCurve) & OccCurve(bool rational) {
  return rational ? TheFixture().occ_rational : TheFixture().occ_integral;
}

void PerPoint(benchmark::State& state) {
  state.SetItemsProcessed(state.iterations() * kParameters);
  state.counters["ns/point"] = benchmark::Counter(static_cast<double>(state.iterations()) * kParameters,
                                                  benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// OpenCASCADE

void BM_Occ_BSpline_D0(benchmark::State& state) {
  const auto& c = OccCurve(state.range(0));
  const auto& u = TheFixture().params;
  gp_Pnt p;
  for (auto _ : state)
    for (Real x : u) {
      c->D0(x, p);
      benchmark::DoNotOptimize(p);
    }
  PerPoint(state);
}
BENCHMARK(BM_Occ_BSpline_D0)->ArgName("rational")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Occ_BSpline_D1(benchmark::State& state) {
  const auto& c = OccCurve(state.range(0));
  const auto& u = TheFixture().params;
  gp_Pnt p;
  gp_Vec v;
  for (auto _ : state)
    for (Real x : u) {
      c->D1(x, p, v);
      benchmark::DoNotOptimize(p);
      benchmark::DoNotOptimize(v);
    }
  PerPoint(state);
}
BENCHMARK(BM_Occ_BSpline_D1)->ArgName("rational")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// GeomAdaptor_Curve keeps the polynomial of the last span (BSplCLib cache): OpenCASCADE's fastest path.
void BM_Occ_Adaptor_D0(benchmark::State& state) {
  GeomAdaptor_Curve c(OccCurve(state.range(0)));
  const auto& u = TheFixture().params;
  gp_Pnt p;
  for (auto _ : state)
    for (Real x : u) {
      c.D0(x, p);
      benchmark::DoNotOptimize(p);
    }
  PerPoint(state);
}
BENCHMARK(BM_Occ_Adaptor_D0)->ArgName("rational")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Occ_Adaptor_D1(benchmark::State& state) {
  GeomAdaptor_Curve c(OccCurve(state.range(0)));
  const auto& u = TheFixture().params;
  gp_Pnt p;
  gp_Vec v;
  for (auto _ : state)
    for (Real x : u) {
      c.D1(x, p, v);
      benchmark::DoNotOptimize(p);
      benchmark::DoNotOptimize(v);
    }
  PerPoint(state);
}
BENCHMARK(BM_Occ_Adaptor_D1)->ArgName("rational")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// opengeom, one point at a time

template <class Curve>
void SinglePoints(benchmark::State& state, Curve& c) {
  const auto& u = TheFixture().params;
  for (auto _ : state)
    for (Real x : u) benchmark::DoNotOptimize(c.CurvePoint(x));
  PerPoint(state);
}

void BM_Og_DeBoor(benchmark::State& state) {
  if (state.range(0)) SinglePoints(state, TheFixture().rational);
  else SinglePoints(state, TheFixture().integral);
}
BENCHMARK(BM_Og_DeBoor)->ArgName("rational")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

template <class Curve>
void SingleDerivatives(benchmark::State& state, Curve& c) {
  const auto& u = TheFixture().params;
  for (auto _ : state)
    for (Real x : u) benchmark::DoNotOptimize(c.FirstDerivative(x));
  PerPoint(state);
}

void BM_Og_FirstDerivative(benchmark::State& state) {
  if (state.range(0)) SingleDerivatives(state, TheFixture().rational);
  else SingleDerivatives(state, TheFixture().integral);
}
BENCHMARK(BM_Og_FirstDerivative)->ArgName("rational")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// opengeom, batch: range(0) rational, range(1) the instruction set (0 portable, 1 AVX2, 2 AVX-512)

const char* Isa(long i) { return i == 0 ? "portable" : i == 1 ? "avx2" : "avx512"; }

template <class Curve>
void Batch(benchmark::State& state, Curve& c, bool grid) {
  curves::ForceSplineKernelIsa(Isa(state.range(1)));
  state.SetLabel(curves::SplineKernelIsa());
  const auto& u = TheFixture().params;
  std::vector<P3d> out(u.size());
  for (auto _ : state) {
    if (grid) c.CurvePoints(c.u1, c.u2, kParameters, out.data());
    else c.CurvePoints(u, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  curves::ForceSplineKernelIsa("best");
  PerPoint(state);
}

void BM_Og_Batch(benchmark::State& state) {
  if (state.range(0)) Batch(state, TheFixture().rational, false);
  else Batch(state, TheFixture().integral, false);
}
BENCHMARK(BM_Og_Batch)->ArgNames({"rational", "isa"})->ArgsProduct({{0, 1}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

template <class Curve>
void BatchD1(benchmark::State& state, Curve& c) {
  curves::ForceSplineKernelIsa(Isa(state.range(1)));
  state.SetLabel(curves::SplineKernelIsa());
  const auto& u = TheFixture().params;
  std::vector<V3d> out(u.size());
  for (auto _ : state) {
    c.FirstDerivatives(u, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  curves::ForceSplineKernelIsa("best");
  PerPoint(state);
}

void BM_Og_BatchD1(benchmark::State& state) {
  if (state.range(0)) BatchD1(state, TheFixture().rational);
  else BatchD1(state, TheFixture().integral);
}
BENCHMARK(BM_Og_BatchD1)->ArgNames({"rational", "isa"})->ArgsProduct({{0, 1}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

void BM_Og_BatchGrid(benchmark::State& state) {
  if (state.range(0)) Batch(state, TheFixture().rational, true);
  else Batch(state, TheFixture().integral, true);
}
BENCHMARK(BM_Og_BatchGrid)->ArgNames({"rational", "isa"})->ArgsProduct({{0, 1}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

// de Casteljau, degree 5

struct BezierFixture {
  Handle(Geom_BezierCurve) occ;
  BezierCurve3d ours;
  std::vector<Real> params;
  BezierFixture() {
    std::vector<P3d> p = {{0, 0, 0}, {1, 3, 1}, {3, 4, -1}, {5, 1, 2}, {7, 3, 0}, {9, 0, 1}};
    TColgp_Array1OfPnt poles(1, 6);
    for (int i = 0; i < 6; ++i) poles.SetValue(i + 1, gp_Pnt(p[i].x, p[i].y, p[i].z));
    occ = new Geom_BezierCurve(poles);
    ours.Def(Black, 50, p);
    for (int i = 0; i < kParameters; ++i) params.push_back(static_cast<Real>(i) / (kParameters - 1));
  }
};

BezierFixture& TheBezier() {
  static BezierFixture f;
  return f;
}

void BM_Occ_Bezier5_D0(benchmark::State& state) {
  auto& f = TheBezier();
  gp_Pnt p;
  for (auto _ : state)
    for (Real x : f.params) {
      f.occ->D0(x, p);
      benchmark::DoNotOptimize(p);
    }
  PerPoint(state);
}
BENCHMARK(BM_Occ_Bezier5_D0)->Unit(benchmark::kMillisecond);

void BM_Og_DeCasteljau5(benchmark::State& state) {
  auto& f = TheBezier();
  for (auto _ : state)
    for (Real x : f.params) benchmark::DoNotOptimize(f.ours.CurvePoint(x));
  PerPoint(state);
}
BENCHMARK(BM_Og_DeCasteljau5)->Unit(benchmark::kMillisecond);

void BM_Og_Bezier5_Batch(benchmark::State& state) {
  auto& f = TheBezier();
  std::vector<P3d> out(f.params.size());
  for (auto _ : state) {
    f.ours.CurvePoints(f.params, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  PerPoint(state);
}
BENCHMARK(BM_Og_Bezier5_Batch)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace og
