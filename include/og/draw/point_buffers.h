/// PointBuffers: point storage kept from a frame's polylines when the frame is cleared, handed out
/// again for the next frame's large polylines. A scene that draws millions of points every frame
/// (a Koch curve of level 12) then writes into memory it already owns instead of having fresh pages
/// mapped — which costs more than the copying itself.
#pragma once
#include <cstddef>
#include <vector>

#include "og/core/p3d.h"

namespace og {

class PointBuffers {
 public:
  PointBuffers() = default;
  // A copy of a frame starts without spare storage: the spares belong to the frame being reused.
  PointBuffers(const PointBuffers&) {}
  PointBuffers& operator=(const PointBuffers&) { return *this; }
  PointBuffers(PointBuffers&&) = default;
  PointBuffers& operator=(PointBuffers&&) = default;

  // Keeps the storage of `points` if it is large enough to be worth keeping.
  void Keep(std::vector<P3d>&& points);
  // An empty vector with room for at least `capacity` points, from the spares when one fits.
  std::vector<P3d> Take(std::size_t capacity);
  std::size_t SpareCount() const { return spares_.size(); }

  static constexpr std::size_t kMinimumKept = 4096;  // points; smaller chains are cheap to allocate
  static constexpr std::size_t kMaximumSpares = 16;

 private:
  std::vector<std::vector<P3d>> spares_;
};

}  // namespace og
