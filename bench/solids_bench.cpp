// Boolean operations of solids: a sphere minus a copy moved by (0.5, 0.5, 0.5) at 2 × 131,072 and
// 2 × 524,288 triangles, the Menger sponge of depth 3 (Manifold's sample construction), and one
// frame of moving_boolean — opengeom's Solid beside CGAL's corefinement used plainly on the same
// meshes (solids_cgal_peer.cpp). bench/compare_manifold adds Manifold (npm manifold-3d) to the
// same run. Counters give where the time of the last step went.
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <map>
#include <string>
#include <vector>

#include "../src/solids/mesh_kernel.h"
#include "og/geo3d/box.h"
#include "og/geo3d/surf_of_revol.h"
#include "og/solids/solid.h"
#include "solids_peer.h"

namespace og {
namespace {

// The thread's processor time (the stage counters' clock).
double ThreadSeconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void Report(benchmark::State& state, const Solid& result) {
  const auto& t = solids_detail::LastBooleanTimes();
  state.counters["triangles"] = result.NumberOfTriangles();
  state.counters["to_kernel_s"] = t.to_kernel;
  state.counters["fast_s"] = t.fast;
  state.counters["check_s"] = t.check;
  state.counters["exact_s"] = t.exact;
  state.counters["from_kernel_s"] = t.from_kernel;
  state.counters["step_s"] = t.step;
  state.counters["kept_exact"] = t.kept_exact;
  state.counters["rounded_points"] = static_cast<double>(t.rounded_points);
}

// The octahedron with every face cut into n × n triangles, pushed out onto the unit sphere: 8n²
// triangles (Manifold's Sphere( 1, 4n ) has as many).
TriangleMesh GeodesicSphere(int n) {
  TriangleMesh m;
  std::map<std::array<long, 3>, std::uint32_t> index;
  const int corner[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  auto vertex = [&](int f, int i, int j) {
    std::array<long, 3> q{};
    for (int k = 0; k < 3; ++k)
      q[static_cast<std::size_t>(k)] = corner[faces[f][0]][k] * (n - i - j) + corner[faces[f][1]][k] * i + corner[faces[f][2]][k] * j;
    const auto [it, fresh] = index.try_emplace(q, static_cast<std::uint32_t>(m.vertices.size()));
    if (fresh) {
      const V3d p(static_cast<Real>(q[0]) / n, static_cast<Real>(q[1]) / n, static_cast<Real>(q[2]) / n);
      m.vertices.push_back(P3d(p / p.Length()));
    }
    return it->second;
  };
  for (int f = 0; f < 8; ++f)
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        m.triangles.push_back({vertex(f, i, j), vertex(f, i + 1, j), vertex(f, i, j + 1)});
        if (i + j + 1 < n) m.triangles.push_back({vertex(f, i + 1, j), vertex(f, i + 1, j + 1), vertex(f, i, j + 1)});
      }
  return m;
}

void BM_SolidsSphereMinusMovedCopy(benchmark::State& state) {
  Solid a;
  a.Def(Gray, GeodesicSphere(static_cast<int>(state.range(0))), "the sphere");
  Solid b = a;
  b.Translate(0.5, 0.5, 0.5);
  Solid d;
  for (auto _ : state) {
    d = a - b;
    benchmark::DoNotOptimize(d.NumberOfTriangles());
  }
  Report(state, d);
  state.counters["operand_triangles"] = a.NumberOfTriangles();
}
BENCHMARK(BM_SolidsSphereMinusMovedCopy)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond)->MinTime(2)->UseRealTime();

void BM_SolidsCgalPlainSphereMinusMovedCopy(benchmark::State& state) {
  const TriangleMesh a = GeodesicSphere(static_cast<int>(state.range(0)));
  TriangleMesh b = a;
  for (P3d& p : b.vertices) p.Translate(V3d(0.5, 0.5, 0.5));
  const bench::PlainCgal peer(a, b, false);
  std::size_t triangles = 0;
  for (auto _ : state) {
    triangles = peer.Difference(state);
    benchmark::DoNotOptimize(triangles);
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_SolidsCgalPlainSphereMinusMovedCopy)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond)->MinTime(2);

// Manifold's Menger sample: the holes of a carpet of depth 3, as boxes (w, w, 1).
void CarpetHoles(std::vector<std::array<Real, 3>>& holes, Real w, Real x, Real y, int depth, int max_depth) {
  w /= 3;
  holes.push_back({x, y, w});
  if (depth == max_depth) return;
  const Real offsets[8][2] = {{-w, -w}, {-w, 0}, {-w, w}, {0, w}, {w, w}, {w, 0}, {w, -w}, {0, -w}};
  for (const auto& o : offsets) CarpetHoles(holes, w, x + o[0], y + o[1], depth + 1, max_depth);
}

Solid BoxSolid(const P3d& a, const P3d& b) {
  Box box;
  box.Def(Gray, a, b);
  Solid s;
  s.Def(Gray, box);
  return s;
}

void BM_SolidsMengerSponge(benchmark::State& state) {
  std::vector<std::array<Real, 3>> centres;
  CarpetHoles(centres, 1, 0, 0, 1, static_cast<int>(state.range(0)));
  Solid holes;
  for (const auto& [x, y, w] : centres) holes += BoxSolid(P3d(x - w / 2, y - w / 2, -0.5), P3d(x + w / 2, y + w / 2, 0.5));
  const Solid cube = BoxSolid(P3d(-0.5, -0.5, -0.5), P3d(0.5, 0.5, 0.5));
  Solid holes_x = holes, holes_y = holes;
  holes_x.Rotate(Yaxis, 90);
  holes_y.Rotate(Xaxis, 90);
  Solid sponge;
  // Each of the three differences apart (processor seconds, as the stage counters, the mean of the
  // iterations), and what the second one's attempt on doubles cost before it went to exact
  // constructions.
  const Solid* bars[3] = {&holes, &holes_x, &holes_y};
  double step[3] = {0, 0, 0}, attempt = 0;
  for (auto _ : state) {
    sponge = cube;
    for (int i = 0; i < 3; ++i) {
      const double start = ThreadSeconds();
      sponge = sponge - *bars[i];
      step[i] += ThreadSeconds() - start;
      if (i == 1) attempt += solids_detail::LastBooleanTimes().fast;
    }
    benchmark::DoNotOptimize(sponge.NumberOfTriangles());
  }
  Report(state, sponge);
  const auto n = static_cast<double>(state.iterations());
  for (int i = 0; i < 3; ++i) state.counters["step" + std::to_string(i + 1) + "_s"] = step[i] / n;
  state.counters["step2_fast_s"] = attempt / n;
  state.counters["genus"] = sponge.Genus();
}
BENCHMARK(BM_SolidsMengerSponge)->Arg(3)->Unit(benchmark::kMillisecond)->MinTime(2)->UseRealTime();

void BM_SolidsCgalPlainMengerSponge(benchmark::State& state) {
  std::vector<std::array<Real, 3>> centres;
  CarpetHoles(centres, 1, 0, 0, 1, static_cast<int>(state.range(0)));
  std::vector<std::array<P3d, 2>> boxes;
  for (const auto& [x, y, w] : centres) boxes.push_back({P3d(x - w / 2, y - w / 2, -0.5), P3d(x + w / 2, y + w / 2, 0.5)});
  std::size_t triangles = 0;
  for (auto _ : state) {
    triangles = bench::PlainCgalMenger(boxes, state.range(1) != 0);
    benchmark::DoNotOptimize(triangles);
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}
// Exact constructions only: the fast kernel's result is not valid, and at depth 3 CGAL on it
// runs for minutes (or crashes).
BENCHMARK(BM_SolidsCgalPlainMengerSponge)->Args({3, 1})->Unit(benchmark::kMillisecond)->Iterations(2);

// One frame of moving_boolean: a box of 10,092 triangles minus a sphere of about 10,000.
void BM_SolidsMovingBooleanFrame(benchmark::State& state) {
  const int n = 29;
  TriangleMesh box;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = -1; side <= 1; side += 2) {
      const V3d normal(axis == 0 ? side : 0, axis == 1 ? side : 0, axis == 2 ? side : 0);
      const V3d u(axis == 1 ? 1 : 0, axis == 2 ? 1 : 0, axis == 0 ? 1 : 0), v = normal ^ u;
      const auto first = static_cast<std::uint32_t>(box.vertices.size());
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          const V3d p = normal + (2.0 * i / n - 1) * u + (2.0 * j / n - 1) * v;
          box.vertices.push_back(P3d(3 * p.x, 2 * p.y, 1.5 * p.z));
        }
      auto at = [&](int i, int j) { return first + static_cast<std::uint32_t>(i * (n + 1) + j); };
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          box.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
          box.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
  Solid block, ball;
  block.Def(LightGray, box, "the tiled box");
  Sphere sphere;
  sphere.Def(Orange, Origin, 1.6);
  ball.Def(Orange, sphere, MeshTolerance::Length(0.0012));
  Real t = -2.5;
  Solid rest;
  for (auto _ : state) {
    Solid moved = ball;
    moved.Translate(t, 0.4 * t, 0.6);
    rest = block - moved;
    benchmark::DoNotOptimize(rest.NumberOfTriangles());
    t += 0.013;
    if (t > 2.5) t = -2.5;
  }
  Report(state, rest);
  state.counters["sphere_triangles"] = ball.NumberOfTriangles();
  state.counters["box_triangles"] = block.NumberOfTriangles();
}
BENCHMARK(BM_SolidsMovingBooleanFrame)->Unit(benchmark::kMillisecond)->MinTime(2)->UseRealTime();

}  // namespace
}  // namespace og
