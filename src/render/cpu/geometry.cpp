#include "geometry.h"

#include <algorithm>
#include <cmath>

namespace og::cpu {

namespace {

constexpr int kBandBytes = 512 * 1024;  // colour and depth of one band's samples
constexpr int kBytesPerSample = 8;

}  // namespace

BandLayout BandLayout::For(int width, int height, int samples) {
  BandLayout layout;
  layout.width = width;
  layout.height = height;
  layout.rows = std::clamp(kBandBytes / std::max(1, width * samples * kBytesPerSample), 4, std::max(4, height));
  return layout;
}

Geometry::Geometry(const BandLayout& layout, int stride)
    : layout_(layout), stride_(stride), bins_(static_cast<std::size_t>(layout.Count())) {}

void Geometry::Reserve(std::size_t n) {
  triangles_.reserve(n);
  attributes_.reserve(n * 3 * static_cast<std::size_t>(stride_));
}

void Geometry::Add(const ClipPolygon& polygon, std::uint32_t flat) {
  if (polygon.count < 3) return;
  ScreenCorner s[10];
  for (int i = 0; i < polygon.count; ++i) {
    const ClipVertex& v = polygon.corners[i];
    const double inv_w = 1.0 / v.c[3];
    const double x = (v.c[0] * inv_w * 0.5 + 0.5) * layout_.width, y = (v.c[1] * inv_w * 0.5 + 0.5) * layout_.height;
    // The guard band keeps x and y within a few view sizes; anything else is garbage.
    if (!(std::fabs(x) < 1e6) || !(std::fabs(y) < 1e6) || !std::isfinite(inv_w)) return;
    s[i].x = static_cast<std::int32_t>(std::lround(x * 256));
    s[i].y = static_cast<std::int32_t>(std::lround(y * 256));
    s[i].depth = static_cast<float>(v.c[2] * inv_w * 0.5 + 0.5);
    s[i].inv_w = static_cast<float>(inv_w);
  }
  for (int i = 1; i + 1 < polygon.count; ++i) {
    const int corner[3] = {0, i, i + 1};
    ScreenTriangle t;
    t.attributes = static_cast<std::uint32_t>(attributes_.size());
    t.flat = flat;
    std::int32_t y_low = s[0].y, y_high = s[0].y;
    for (int k = 0; k < 3; ++k) {
      t.v[k] = s[corner[k]];
      y_low = std::min(y_low, t.v[k].y);
      y_high = std::max(y_high, t.v[k].y);
      const float* a = polygon.corners[corner[k]].attr;
      attributes_.insert(attributes_.end(), a, a + stride_);
    }
    // Rows whose samples the triangle may cover.
    const int first = std::max(0, (y_low >> 8) / layout_.rows);
    const int last = std::min(layout_.Count() - 1, (y_high >> 8) / layout_.rows);
    if (y_high < 0 || first > last) continue;
    const auto index = static_cast<std::uint32_t>(triangles_.size());
    triangles_.push_back(t);
    for (int b = first; b <= last; ++b) bins_[static_cast<std::size_t>(b)].push_back(index);
  }
}

}  // namespace og::cpu
