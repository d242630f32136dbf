#include "og/draw/point_buffers.h"

#include <algorithm>

namespace og {

void PointBuffers::Keep(std::vector<P3d>&& points) {
  if (points.capacity() < kMinimumKept) return;
  points.clear();
  if (spares_.size() == kMaximumSpares) {
    // Replace the smallest spare if this one is larger; otherwise let it go.
    auto smallest = std::min_element(spares_.begin(), spares_.end(),
                                     [](const auto& a, const auto& b) { return a.capacity() < b.capacity(); });
    if (smallest->capacity() < points.capacity()) *smallest = std::move(points);
    return;
  }
  spares_.push_back(std::move(points));
}

std::vector<P3d> PointBuffers::Take(std::size_t capacity) {
  std::vector<P3d> taken;
  if (capacity >= kMinimumKept) {
    // The smallest spare that fits, so a large one stays for a large request.
    auto best = spares_.end();
    for (auto it = spares_.begin(); it != spares_.end(); ++it)
      if (it->capacity() >= capacity && (best == spares_.end() || it->capacity() < best->capacity())) best = it;
    if (best != spares_.end()) {
      taken = std::move(*best);
      spares_.erase(best);
      return taken;
    }
  }
  taken.reserve(capacity);
  return taken;
}

}  // namespace og
