// Frame::SetZbuffer: the handbook's Zbuffer( false ) … Zbuffer( true ) blocks.
#include <algorithm>
#include <numeric>
#include <vector>

#include "og/draw/frame.h"

namespace og {

namespace {

// Reorders the triangles of a mesh from the farthest to the nearest, as a painter would draw
// them: without the depth test the later triangle covers the earlier one.
void SortBackToFront(Mesh& mesh, const View& view) {
  const std::size_t count = mesh.indices.size() / 3;
  if (count < 2) return;
  const Mat4 to_clip = view.WorldToClip(1, 1);
  std::vector<Real> depth(count);
  for (std::size_t t = 0; t < count; ++t) {
    V3d sum;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = mesh.indices[3 * t + static_cast<std::size_t>(k)];
      if (i < mesh.vertices.size()) sum += mesh.vertices[i].ToVector();
    }
    const Vec4 c = to_clip.Apply(P3d(sum / 3));
    depth[t] = c.w != 0 ? c.z / c.w : 0;
  }
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth[a] > depth[b]; });
  std::vector<std::uint32_t> sorted;
  sorted.reserve(count * 3);
  for (const std::size_t t : order) sorted.insert(sorted.end(), mesh.indices.begin() + static_cast<std::ptrdiff_t>(3 * t),
                                                  mesh.indices.begin() + static_cast<std::ptrdiff_t>(3 * t + 3));
  mesh.indices = std::move(sorted);
}

}  // namespace

void Frame::SetZbuffer(bool on) {
  if (!on) {
    if (zbuffer_off_from_ == kZbufferOn) zbuffer_off_from_ = items.size();
    return;
  }
  if (zbuffer_off_from_ == kZbufferOn) return;
  const bool sort = !view.Is2d();
  for (std::size_t i = std::min(zbuffer_off_from_, items.size()); i < items.size(); ++i) {
    std::visit([](auto& item) { item.style.zbuffer = false; }, items[i]);
    if (Mesh* mesh = std::get_if<Mesh>(&items[i]); mesh && sort) {
      try {
        SortBackToFront(*mesh, view);
      } catch (...) {
        // a camera with the eye at the target: the renderer shows nothing of it anyway
      }
    }
  }
  zbuffer_off_from_ = kZbufferOn;
}

}  // namespace og
