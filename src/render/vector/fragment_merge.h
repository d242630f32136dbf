// FragmentMerge: the outline of a union of pieces painted alike, written as one path.
#pragma once
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "depth_list.h"
#include "pixel_mapper.h"

namespace og::vector {

// Pieces smaller than this (in square pixels) cover at most a hundredth of a pixel: no viewer
// shows them, so the painter absorbs them into a neighbour's outline or drops them.
inline constexpr Real kSliverArea = 0.01;

// The absolute area of a loop in pixel space.
Real LoopArea(std::span<const PixelPoint> loop);

// A mesh's triangles come out of the visibility order as pieces that share whole edges with
// their neighbours (where the order split a triangle, the pieces on either side of the cut share
// its points). Filling all of them at once with the non-zero rule paints their union, and the
// winding number everywhere is the sum of the pieces'; an edge a→b of one piece and b→a of
// another add nothing to it, so both can be left out. What is left is the union's outline (plus
// the edges that a T-junction keeps from matching), in fewer, longer loops: one path instead of
// a path a triangle, and none of the anti-aliasing seams along the inner edges. Corners where the
// outline goes straight on are dropped as well.
//
// Points are welded within kWeld pixels (far under what any format writes), so that a point
// computed twice along a shared cut matches itself; points in one welding cell (2 kWeld square)
// are welded too, at most 3 kWeld apart.
class FragmentMerge {
 public:
  static constexpr Real kWeld = 1.0 / 4096;

  // Adds a closed loop; all loops of one merge must wind the same way (holes the other way).
  void Add(std::span<const PixelPoint> loop);
  bool Empty() const { return pieces_ == 0; }
  std::size_t Pieces() const { return pieces_; }
  // The outline as loops of `points` (cleared first), one PointRange each. `tolerance` > kWeld:
  // corners are also left out while every corner left out since the last one kept lies within
  // that many pixels of the line that replaces them (a loop moves by at most that much).
  void Outline(std::vector<PixelPoint>& points, std::vector<PointRange>& loops, Real tolerance = kWeld);
  // Forgets every loop (keeps the memory).
  void Clear();

 private:
  std::uint32_t Vertex(const PixelPoint& p);

  std::vector<PixelPoint> vertices_;
  std::unordered_map<std::uint64_t, std::uint32_t> cells_;  // welding grid cell → vertex
  // Directed edges (from << 32 | to) → how many more times they run this way than back.
  std::unordered_map<std::uint64_t, int> edges_;
  std::size_t pieces_ = 0;
  std::vector<std::uint32_t> loop_;  // reused
};

}  // namespace og::vector
