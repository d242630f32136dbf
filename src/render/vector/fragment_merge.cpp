#include "fragment_merge.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace og::vector {

namespace {

std::uint64_t Key(std::uint32_t a, std::uint32_t b) { return static_cast<std::uint64_t>(a) << 32 | b; }

std::uint64_t CellKey(std::int64_t i, std::int64_t j) {
  return static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32 | static_cast<std::uint32_t>(j);
}

// Whether the outline goes straight on at b (from a to c), within kWeld of the line.
bool Straight(const PixelPoint& a, const PixelPoint& b, const PixelPoint& c) {
  const Real ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
  const Real cross = ux * vy - uy * vx, dot = ux * vx + uy * vy;
  // sqrt, not hypot: pixel coordinates neither overflow nor underflow, and hypot was a tenth of
  // the merges' time.
  const Real wx = c.x - a.x, wy = c.y - a.y;
  return dot > 0 && std::abs(cross) <= FragmentMerge::kWeld * std::sqrt(wx * wx + wy * wy);
}

}  // namespace

Real LoopArea(std::span<const PixelPoint> loop) {
  Real twice = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const PixelPoint &a = loop[i], &b = loop[(i + 1) % loop.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return std::abs(twice) / 2;
}

std::uint32_t FragmentMerge::Vertex(const PixelPoint& p) {
  // Cells of twice the weld distance: a point within kWeld of p lies in p's cell or in one of the
  // three beside it toward the nearer sides (four look-ups, not nine).
  constexpr Real kCell = 2 * kWeld;
  const Real u = p.x / kCell, v = p.y / kCell;
  const Real fi = std::floor(u), fj = std::floor(v);
  const auto i = static_cast<std::int64_t>(fi), j = static_cast<std::int64_t>(fj);
  // Its own cell first: most points are computed alike on either side of an edge, to the bit.
  if (const auto own = cells_.find(CellKey(i, j)); own != cells_.end()) return own->second;
  const std::int64_t si = u - fi < 0.5 ? -1 : 1, sj = v - fj < 0.5 ? -1 : 1;
  for (const auto& [di, dj] : {std::pair<std::int64_t, std::int64_t>{si, 0}, {0, sj}, {si, sj}}) {
    const auto cell = cells_.find(CellKey(i + di, j + dj));
    if (cell == cells_.end()) continue;
    const PixelPoint& q = vertices_[cell->second];
    if (std::abs(q.x - p.x) <= kWeld && std::abs(q.y - p.y) <= kWeld) return cell->second;
  }
  const auto index = static_cast<std::uint32_t>(vertices_.size());
  vertices_.push_back(p);
  cells_.emplace(CellKey(i, j), index);
  return index;
}

void FragmentMerge::Add(std::span<const PixelPoint> loop) {
  ++pieces_;
  loop_.clear();
  for (const PixelPoint& p : loop) {
    const std::uint32_t v = Vertex(p);
    if (loop_.empty() || loop_.back() != v) loop_.push_back(v);
  }
  while (loop_.size() > 1 && loop_.back() == loop_.front()) loop_.pop_back();
  if (loop_.size() < 2) return;
  for (std::size_t k = 0; k < loop_.size(); ++k) {
    const std::uint32_t a = loop_[k], b = loop_[(k + 1) % loop_.size()];
    const auto back = edges_.find(Key(b, a));
    if (back != edges_.end()) {
      if (--back->second == 0) edges_.erase(back);
      continue;
    }
    ++edges_[Key(a, b)];
  }
}

namespace {

// The distance of p from the line through a and b (from a, where they coincide).
Real DistanceFromLine(const PixelPoint& p, const PixelPoint& a, const PixelPoint& b) {
  const Real dx = b.x - a.x, dy = b.y - a.y, length = std::sqrt(dx * dx + dy * dy);  // see Straight
  if (!(length > 0)) return std::sqrt((p.x - a.x) * (p.x - a.x) + (p.y - a.y) * (p.y - a.y));
  return std::abs((p.x - a.x) * dy - (p.y - a.y) * dx) / length;
}

// Leaves out the corners of a closed loop (from its first corner on) while every corner left out
// since the last one kept is within `tolerance` of the chord that replaces them; a chord spans at
// most kMaxSpan corners, which bounds the time.
void Simplify(const std::vector<PixelPoint>& vertices, std::vector<std::uint32_t>& loop, Real tolerance) {
  constexpr std::size_t kMaxSpan = 16;
  if (loop.size() <= 3) return;
  std::vector<std::uint32_t> kept{loop[0]};
  const std::size_t n = loop.size();
  std::size_t from = 0;
  while (from < n) {
    // The farthest corner `to` (n: back to the first) that the chord from `from` can reach.
    std::size_t to = from + 1;
    for (std::size_t next = from + 2; next <= n && next - from <= kMaxSpan; ++next) {
      const PixelPoint &a = vertices[loop[from]], &b = vertices[loop[next % n]];
      bool within = true;
      for (std::size_t k = from + 1; k < next && within; ++k) within = DistanceFromLine(vertices[loop[k]], a, b) <= tolerance;
      if (!within) break;
      to = next;
    }
    if (to < n) kept.push_back(loop[to]);
    from = to;
  }
  if (kept.size() >= 3) loop.swap(kept);
}

}  // namespace

void FragmentMerge::Outline(std::vector<PixelPoint>& points, std::vector<PointRange>& loops, Real tolerance) {
  points.clear();
  loops.clear();
  // The edges left, sorted by their start (and end, so that the result does not depend on the
  // hash table's order), then walked: every vertex has as many edges in as out, so a walk from a
  // vertex along unused edges can only get stuck where it started.
  std::vector<std::uint64_t> edges;
  edges.reserve(edges_.size());
  for (const auto& [key, count] : edges_)
    for (int k = 0; k < count; ++k) edges.push_back(key);
  std::sort(edges.begin(), edges.end());
  std::vector<bool> used(edges.size(), false);
  const auto first_from = [&](std::uint32_t v) {
    return static_cast<std::size_t>(std::lower_bound(edges.begin(), edges.end(), Key(v, 0)) - edges.begin());
  };
  std::vector<std::uint32_t> walk;
  for (std::size_t start = 0; start < edges.size(); ++start) {
    if (used[start]) continue;
    walk.clear();
    std::size_t e = start;
    const auto origin = static_cast<std::uint32_t>(edges[start] >> 32);
    while (true) {
      used[e] = true;
      walk.push_back(static_cast<std::uint32_t>(edges[e] >> 32));
      const auto to = static_cast<std::uint32_t>(edges[e]);
      // Closed (if the origin has more edges out, they are walked as loops of their own).
      if (to == origin) break;
      std::size_t next = first_from(to);
      while (next < edges.size() && used[next] && (edges[next] >> 32) == to) ++next;
      if (next == edges.size() || (edges[next] >> 32) != to) break;  // cannot happen: balanced
      e = next;
    }
    // Straight corners and spurs (a → b → a) removed, going round once more for the seam.
    const auto first = static_cast<std::uint32_t>(points.size());
    std::vector<std::uint32_t> kept;
    kept.reserve(walk.size());
    for (const std::uint32_t v : walk) {
      kept.push_back(v);
      while (kept.size() >= 3) {
        const std::size_t n = kept.size();
        if (kept[n - 3] == kept[n - 1]) {
          kept.resize(n - 2);
          continue;
        }
        if (Straight(vertices_[kept[n - 3]], vertices_[kept[n - 2]], vertices_[kept[n - 1]])) {
          kept.erase(kept.end() - 2);
          continue;
        }
        break;
      }
    }
    // The corners where the loop closes.
    bool changed = true;
    while (changed && kept.size() >= 3) {
      changed = false;
      const std::size_t n = kept.size();
      if (kept[n - 2] == kept[0]) {
        kept.pop_back();
        kept.pop_back();
        changed = true;
      } else if (kept[n - 1] == kept[1]) {
        kept.erase(kept.begin());
        kept.erase(kept.begin());
        changed = true;
      } else if (Straight(vertices_[kept[n - 2]], vertices_[kept[n - 1]], vertices_[kept[0]])) {
        kept.pop_back();
        changed = true;
      } else if (Straight(vertices_[kept[n - 1]], vertices_[kept[0]], vertices_[kept[1]])) {
        kept.erase(kept.begin());
        changed = true;
      }
    }
    if (tolerance > kWeld) Simplify(vertices_, kept, tolerance);
    if (kept.size() < 3) continue;
    for (const std::uint32_t v : kept) points.push_back(vertices_[v]);
    loops.push_back({first, static_cast<std::uint32_t>(kept.size())});
  }
}

void FragmentMerge::Clear() {
  vertices_.clear();
  cells_.clear();
  edges_.clear();
  pieces_ = 0;
}

}  // namespace og::vector
