// Spline surfaces side by side with OpenCASCADE in one binary: a bicubic surface with 40 × 40
// poles (uniform clamped knots, 37 × 37 patches), integral and rational, on a 1000 × 1000 grid
// over its domain — OpenCASCADE's Geom_BSplineSurface::D0 / D1 and GeomAdaptor_Surface (with its
// patch cache) against our single points (de Boor) and our batch grid (points, or points with
// unit normals; one thread or two; each instruction set). Results: bench/README.md.
#include <benchmark/benchmark.h>

#include <GeomAdaptor_Surface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "og/freeform/b_spline_surface.h"

namespace og {
namespace {

constexpr int kPoles = 40, kDegree = 3, kGrid = 1000;
constexpr long kPoints = static_cast<long>(kGrid) * kGrid;

struct SurfaceFixture {
  Handle(Geom_BSplineSurface) occ_integral, occ_rational;
  NUBS_Surf integral;
  NURBS_Surf rational;
  std::vector<Real> us, vs;

  SurfaceFixture() {
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<Real> unit(0, 1);
    freeform::Net net(kPoles);
    freeform::NetWeights w(kPoles);
    TColgp_Array2OfPnt poles(1, kPoles, 1, kPoles);
    TColStd_Array2OfReal weights(1, kPoles, 1, kPoles);
    for (int i = 0; i < kPoles; ++i)
      for (int j = 0; j < kPoles; ++j) {
        const P3d p(i + 0.3 * unit(rng), j + 0.3 * unit(rng), 3 * std::sin(0.4 * i) * std::cos(0.3 * j) + unit(rng));
        net[i].push_back(p);
        w[i].push_back(0.5 + 1.5 * unit(rng));
        poles.SetValue(i + 1, j + 1, gp_Pnt(p.x, p.y, p.z));
        weights.SetValue(i + 1, j + 1, w[i][j]);
      }
    const int spans = kPoles - kDegree;
    std::vector<Real> t;
    for (int i = 0; i <= kDegree; ++i) t.push_back(0);
    for (int i = 1; i < spans; ++i) t.push_back(i);
    for (int i = 0; i <= kDegree; ++i) t.push_back(spans);
    TColStd_Array1OfReal k(1, spans + 1);
    TColStd_Array1OfInteger m(1, spans + 1);
    for (int i = 0; i <= spans; ++i) {
      k.SetValue(i + 1, i);
      m.SetValue(i + 1, i == 0 || i == spans ? kDegree + 1 : 1);
    }
    occ_integral = new Geom_BSplineSurface(poles, k, k, m, m, kDegree, kDegree);
    occ_rational = new Geom_BSplineSurface(poles, weights, k, k, m, m, kDegree, kDegree);
    integral.Def(Yellow, 10, 10, t, t, net);
    rational.Def(Yellow, 10, 10, t, t, net, w);
    for (int i = 0; i < kGrid; ++i) {
      us.push_back(spans * static_cast<Real>(i) / (kGrid - 1));
      vs.push_back(spans * static_cast<Real>(i) / (kGrid - 1));
    }
  }
};

SurfaceFixture& Surfaces() {
  static SurfaceFixture f;
  return f;
}

void PerPoint(benchmark::State& state) {
  state.SetItemsProcessed(state.iterations() * kPoints);
  state.counters["Mpoints/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kPoints * 1e-6, benchmark::Counter::kIsRate);
}

// Rows [first, last) of the grid on `threads` threads, each row by f(u).
template <class F>
void Rows(int threads, F f) {
  if (threads == 1) {
    for (int i = 0; i < kGrid; ++i) f(i);
    return;
  }
  std::vector<std::thread> helpers;
  for (int t = 0; t < threads; ++t)
    helpers.emplace_back([&, t] {
      for (int i = t; i < kGrid; i += threads) f(i);
    });
  for (auto& h : helpers) h.join();
}

// OpenCASCADE: range(0) rational, range(1) threads

void BM_Occ_Surface_D0(benchmark::State& state) {
  const auto& s = state.range(0) ? Surfaces().occ_rational : Surfaces().occ_integral;
  const auto& f = Surfaces();
  for (auto _ : state)
    Rows(static_cast<int>(state.range(1)), [&](int i) {
      gp_Pnt p;
      for (const Real v : f.vs) {
        s->D0(f.us[i], v, p);
        benchmark::DoNotOptimize(p);
      }
    });
  PerPoint(state);
}
BENCHMARK(BM_Occ_Surface_D0)->ArgNames({"rational", "threads"})->ArgsProduct({{0, 1}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();

// Points and unit normals from D1, as a renderer needs them.
void BM_Occ_Surface_D1Normals(benchmark::State& state) {
  const auto& s = state.range(0) ? Surfaces().occ_rational : Surfaces().occ_integral;
  const auto& f = Surfaces();
  for (auto _ : state)
    Rows(static_cast<int>(state.range(1)), [&](int i) {
      gp_Pnt p;
      gp_Vec du, dv;
      for (const Real v : f.vs) {
        s->D1(f.us[i], v, p, du, dv);
        gp_Vec n = du.Crossed(dv);
        n.Normalize();
        benchmark::DoNotOptimize(p);
        benchmark::DoNotOptimize(n);
      }
    });
  PerPoint(state);
}
BENCHMARK(BM_Occ_Surface_D1Normals)->ArgNames({"rational", "threads"})->ArgsProduct({{0, 1}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();

// GeomAdaptor_Surface keeps the polynomial of the last patch (BSplSLib cache): OpenCASCADE's fastest path.
void BM_Occ_SurfaceAdaptor_D0(benchmark::State& state) {
  const auto& f = Surfaces();
  for (auto _ : state)
    Rows(static_cast<int>(state.range(1)), [&](int i) {
      thread_local GeomAdaptor_Surface a;
      a.Load(state.range(0) ? f.occ_rational : f.occ_integral);
      gp_Pnt p;
      for (const Real v : f.vs) {
        a.D0(f.us[i], v, p);
        benchmark::DoNotOptimize(p);
      }
    });
  PerPoint(state);
}
BENCHMARK(BM_Occ_SurfaceAdaptor_D0)->ArgNames({"rational", "threads"})->ArgsProduct({{0, 1}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Occ_SurfaceAdaptor_D1Normals(benchmark::State& state) {
  const auto& f = Surfaces();
  for (auto _ : state)
    Rows(static_cast<int>(state.range(1)), [&](int i) {
      thread_local GeomAdaptor_Surface a;
      a.Load(state.range(0) ? f.occ_rational : f.occ_integral);
      gp_Pnt p;
      gp_Vec du, dv;
      for (const Real v : f.vs) {
        a.D1(f.us[i], v, p, du, dv);
        gp_Vec n = du.Crossed(dv);
        n.Normalize();
        benchmark::DoNotOptimize(p);
        benchmark::DoNotOptimize(n);
      }
    });
  PerPoint(state);
}
BENCHMARK(BM_Occ_SurfaceAdaptor_D1Normals)->ArgNames({"rational", "threads"})->ArgsProduct({{0, 1}, {1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();

// opengeom, one point a call: de Boor (SurfacePoint), and exact normals (NormalVector)

void BM_Og_SurfacePoint(benchmark::State& state) {
  auto& f = Surfaces();
  ParamSurface& s = state.range(0) ? static_cast<ParamSurface&>(f.rational) : f.integral;
  for (auto _ : state)
    for (const Real u : f.us)
      for (const Real v : f.vs) benchmark::DoNotOptimize(s.SurfacePoint(u, v));
  PerPoint(state);
}
BENCHMARK(BM_Og_SurfacePoint)->ArgName("rational")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Og_PointAndNormal(benchmark::State& state) {
  auto& f = Surfaces();
  ParamSurface& s = state.range(0) ? static_cast<ParamSurface&>(f.rational) : f.integral;
  for (auto _ : state)
    for (const Real u : f.us)
      for (const Real v : f.vs) {
        benchmark::DoNotOptimize(s.SurfacePoint(u, v));
        benchmark::DoNotOptimize(s.NormalVector(u, v));
      }
  PerPoint(state);
}
BENCHMARK(BM_Og_PointAndNormal)->ArgName("rational")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// opengeom, batch grid: range(0) rational, range(1) normals, range(2) threads, range(3) ISA

const char* Isa(long i) { return i == 0 ? "portable" : i == 1 ? "avx2" : "avx512"; }

void BM_Og_Grid(benchmark::State& state) {
  auto& f = Surfaces();
  ParamSurface& s = state.range(0) ? static_cast<ParamSurface&>(f.rational) : f.integral;
  curves::ForceSplineKernelIsa(Isa(state.range(3)));
  freeform::SetGridThreads(static_cast<int>(state.range(2)));
  state.SetLabel(curves::SplineKernelIsa());
  std::vector<P3d> points(static_cast<std::size_t>(kPoints));
  std::vector<V3d> normals(state.range(1) ? static_cast<std::size_t>(kPoints) : 0);
  for (auto _ : state) {
    s.GridPoints(f.us, f.vs, points.data(), state.range(1) ? normals.data() : nullptr);
    benchmark::DoNotOptimize(points.data());
    benchmark::DoNotOptimize(normals.data());
    benchmark::ClobberMemory();
  }
  curves::ForceSplineKernelIsa("best");
  freeform::SetGridThreads(0);
  PerPoint(state);
}
BENCHMARK(BM_Og_Grid)
    ->ArgNames({"rational", "normals", "threads", "isa"})
    ->ArgsProduct({{0, 1}, {0, 1}, {1, 2}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace og
