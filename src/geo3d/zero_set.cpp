#include "zero_set.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace og::detail {

namespace {

struct Sample {
  Real u, v, f;
};

std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

}  // namespace

std::vector<std::vector<P2d>> ZeroSetChains(const std::function<Real(Real, Real)>& f, Real u1, Real u2, Real v1, Real v2,
                                            int m1, int m2) {
  std::vector<Sample> grid(static_cast<std::size_t>(m1) * static_cast<std::size_t>(m2));
  for (int i = 0; i < m1; ++i)
    for (int j = 0; j < m2; ++j) {
      const Real u = u1 + (u2 - u1) * i / (m1 - 1), v = v1 + (v2 - v1) * j / (m2 - 1);
      const Real value = f(u, v);
      grid[static_cast<std::size_t>(i * m2 + j)] = {u, v, std::isfinite(value) ? value : 0};
    }
  // The zero of f on the edge a–b of the parameter grid, by the Illinois variant of regula falsi
  // on the surface itself (not on the interpolated grid).
  auto refine = [&](const Sample& a, const Sample& b) {
    Real s0 = 0, s1 = 1, f0 = a.f, f1 = b.f;
    int side = 0;
    for (int k = 0; k < 40 && std::fabs(s1 - s0) > 1e-13; ++k) {
      const Real s = (f1 - f0) != 0 ? s0 - f0 * (s1 - s0) / (f1 - f0) : 0.5 * (s0 + s1);
      const Real u = a.u + s * (b.u - a.u), v = a.v + s * (b.v - a.v);
      const Real value = f(u, v);
      if (!std::isfinite(value) || value == 0) {
        s0 = s1 = s;
        break;
      }
      if ((value > 0) == (f1 > 0)) {
        s1 = s;
        f1 = value;
        if (side == 1) f0 /= 2;
        side = 1;
      } else {
        s0 = s;
        f0 = value;
        if (side == -1) f1 /= 2;
        side = -1;
      }
    }
    const Real s = std::fabs(f0) < std::fabs(f1) ? s0 : s1;
    return P2d(a.u + s * (b.u - a.u), a.v + s * (b.v - a.v));
  };
  // Marching triangles: every triangle whose corners change sign holds one piece of the curve,
  // from one crossed edge to the other. Crossed edges are keyed so that pieces join into chains.
  std::unordered_map<std::uint64_t, std::size_t> point_of_edge;
  std::vector<P2d> points;
  std::vector<std::array<std::size_t, 2>> pieces;
  auto crossing = [&](std::uint32_t a, std::uint32_t b) {
    auto [it, fresh] = point_of_edge.try_emplace(EdgeKey(a, b), points.size());
    if (fresh) points.push_back(refine(grid[a], grid[b]));
    return it->second;
  };
  auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const bool pa = grid[a].f > 0, pb = grid[b].f > 0, pc = grid[c].f > 0;
    if (pa == pb && pb == pc) return;
    // The corner alone on its side and the two edges from it.
    const std::uint32_t lone = pa == pb ? c : pa == pc ? b : a;
    const std::uint32_t o1 = lone == a ? b : a, o2 = lone == c ? b : c;
    pieces.push_back({crossing(lone, o1), crossing(lone, o2)});
  };
  for (int i = 0; i + 1 < m1; ++i)
    for (int j = 0; j + 1 < m2; ++j) {
      const auto a = static_cast<std::uint32_t>(i * m2 + j), b = a + static_cast<std::uint32_t>(m2);
      triangle(a, b, a + 1);
      triangle(a + 1, b, b + 1);
    }
  // Join the pieces: each curve point belongs to at most two of them.
  std::vector<std::array<std::size_t, 2>> touching(points.size(), {SIZE_MAX, SIZE_MAX});
  for (std::size_t k = 0; k < pieces.size(); ++k)
    for (const std::size_t p : pieces[k]) (touching[p][0] == SIZE_MAX ? touching[p][0] : touching[p][1]) = k;
  std::vector<bool> used(pieces.size(), false);
  std::vector<std::vector<P2d>> chains;
  auto walk = [&](std::size_t piece, std::size_t from, std::vector<std::size_t>& out) {
    std::size_t at = from;
    while (piece != SIZE_MAX && !used[piece]) {
      used[piece] = true;
      at = pieces[piece][0] == at ? pieces[piece][1] : pieces[piece][0];
      out.push_back(at);
      piece = touching[at][0] == piece ? touching[at][1] : touching[at][0];
    }
  };
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (used[k]) continue;
    std::vector<std::size_t> forward{pieces[k][0]}, backward;
    walk(k, pieces[k][0], forward);
    // and from the start the other way, for chains that do not close
    const std::size_t start = pieces[k][0];
    const std::size_t other = touching[start][0] == k ? touching[start][1] : touching[start][0];
    walk(other, start, backward);
    std::vector<P2d> chain;
    for (auto it = backward.rbegin(); it != backward.rend(); ++it) chain.push_back(points[*it]);
    for (const std::size_t p : forward) chain.push_back(points[p]);
    chains.push_back(std::move(chain));
  }
  return chains;
}

}  // namespace og::detail
