#include "shadow_map.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace og::cpu {

namespace {

float Dot(const float (&a)[3], const float (&b)[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

std::shared_ptr<const ShadowMap> ShadowMap::Render(const std::vector<frontend::TriangleVertex>& triangles,
                                                   const frontend::Uniforms& u) {
  const frontend::ShadowView& s = u.shadow;
  if (!s.on) return nullptr;
  auto map = std::make_shared<ShadowMap>();
  map->size_ = s.size;
  map->central_ = s.central;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) map->world_to_light_[r][c] = static_cast<float>(s.world_to_light.m[r][c]);
  const V3d* vectors[2] = {&s.origin, &s.forward};
  float* out[2] = {map->origin_, map->forward_};
  for (int k = 0; k < 2; ++k) {
    out[k][0] = static_cast<float>(vectors[k]->x);
    out[k][1] = static_cast<float>(vectors[k]->y);
    out[k][2] = static_cast<float>(vectors[k]->z);
  }
  map->depth_scale_ = static_cast<float>(s.depth_scale);
  map->depth_offset_ = static_cast<float>(s.depth_offset);
  map->texel_ = static_cast<float>(s.texel);
  map->depth_.assign(static_cast<std::size_t>(s.size) * s.size, 1.0f);
  for (std::size_t i = 0; i + 2 < triangles.size(); i += 3) {
    if (!frontend::ShadowView::Casts(triangles[i + 2])) continue;
    const frontend::TriangleVertex* corners[3] = {&triangles[i], &triangles[i + 1], &triangles[i + 2]};
    map->Fill(corners);
  }
  return map;
}

// The shadow vertex and fragment shaders with GL's rasterisation: corners snapped to 1/256 texel,
// a texel filled when its centre lies inside (top-left rule on edges), depth interpolated
// perspective-correctly, the nearest kept.
void ShadowMap::Fill(const frontend::TriangleVertex* const (&corners)[3]) {
  std::int64_t X[3], Y[3];
  double inv_w[3], depth[3];
  for (int k = 0; k < 3; ++k) {
    const float* p = corners[k]->position;
    float c[4];
    for (int r = 0; r < 4; ++r)
      c[r] = world_to_light_[r][0] * p[0] + world_to_light_[r][1] * p[1] + world_to_light_[r][2] * p[2] + world_to_light_[r][3];
    if (!(c[3] > 0) || c[2] < -c[3]) return;  // in front of the lamp's near plane (GL would clip it)
    const float d[3] = {p[0] - origin_[0], p[1] - origin_[1], p[2] - origin_[2]};
    depth[k] = Dot(forward_, d) * depth_scale_ + depth_offset_;
    inv_w[k] = 1.0 / c[3];
    X[k] = std::llround((c[0] / c[3] * 0.5 + 0.5) * size_ * 256.0);
    Y[k] = std::llround((c[1] / c[3] * 0.5 + 0.5) * size_ * 256.0);
  }
  std::int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
  if (area2 == 0) return;
  int order[3] = {0, 1, 2};
  if (area2 < 0) {
    std::swap(order[1], order[2]);
    area2 = -area2;
  }
  std::int64_t A[3], B[3], C[3];
  for (int i = 0; i < 3; ++i) {
    const int p = order[(i + 1) % 3], q = order[(i + 2) % 3];
    A[i] = -(Y[q] - Y[p]);
    B[i] = X[q] - X[p];
    const bool top_left = (Y[q] - Y[p]) < 0 || ((Y[q] - Y[p]) == 0 && (X[q] - X[p]) < 0);
    C[i] = -(A[i] * X[p] + B[i] * Y[p]) - (top_left ? 0 : 1);
  }
  const auto lo = [&](const std::int64_t (&v)[3]) {
    return static_cast<int>(std::clamp<std::int64_t>(std::min({v[0], v[1], v[2]}) >> 8, 0, size_ - 1));
  };
  const auto hi = [&](const std::int64_t (&v)[3]) {
    return static_cast<int>(std::clamp<std::int64_t>(std::max({v[0], v[1], v[2]}) >> 8, 0, size_ - 1));
  };
  const int x0 = lo(X), x1 = hi(X), y0 = lo(Y), y1 = hi(Y);
  for (int y = y0; y <= y1; ++y) {
    const std::int64_t sy = static_cast<std::int64_t>(y) * 256 + 128;
    for (int x = x0; x <= x1; ++x) {
      const std::int64_t sx = static_cast<std::int64_t>(x) * 256 + 128;
      std::int64_t e[3];
      bool inside = true;
      for (int i = 0; i < 3 && inside; ++i) {
        e[i] = A[i] * sx + B[i] * sy + C[i];
        inside = e[i] >= 0;
      }
      if (!inside) continue;
      // Edge i is opposite corner order[i]: its value is that corner's barycentric weight.
      double w[3], sum = 0, value = 0;
      for (int i = 0; i < 3; ++i) {
        w[i] = static_cast<double>(e[i]) * inv_w[order[i]];
        sum += w[i];
        value += w[i] * depth[order[i]];
      }
      const float d = static_cast<float>(sum > 0 ? value / sum : depth[0]);
      float& texel = depth_[static_cast<std::size_t>(y) * size_ + x];
      texel = std::min(texel, d);
    }
  }
}

float ShadowMap::LitFraction(const float (&p)[3], const float (&n)[3], const float (&l)[3]) const {
  float c[4];
  for (int r = 0; r < 4; ++r)
    c[r] = world_to_light_[r][0] * p[0] + world_to_light_[r][1] * p[1] + world_to_light_[r][2] * p[2] + world_to_light_[r][3];
  if (c[3] <= 0) return 1;
  const float tx = (c[0] / c[3] * 0.5f + 0.5f) * static_cast<float>(size_);
  const float ty = (c[1] / c[3] * 0.5f + 0.5f) * static_cast<float>(size_);
  if (!(std::fabs(tx) < 1e7f && std::fabs(ty) < 1e7f)) return 1;  // far outside the map (and no overflow)
  const float d[3] = {p[0] - origin_[0], p[1] - origin_[1], p[2] - origin_[2]};
  const float along = Dot(forward_, d);
  const float depth = along * depth_scale_ + depth_offset_;
  const float texel = texel_ * (central_ ? along : 1.0f);
  const float cosine = std::clamp(std::fabs(Dot(n, l)), 0.05f, 1.0f);
  const float slope = std::min(std::sqrt(1.0f - cosine * cosine) / cosine, 8.0f);
  const float reference = depth - texel * (1.0f + 2.0f * slope) * depth_scale_;
  const int ci = static_cast<int>(std::floor(tx)), cj = static_cast<int>(std::floor(ty));
  constexpr int k = frontend::ShadowView::kFilter;
  float lit = 0;
  for (int j = cj - k; j <= cj + k; ++j)
    for (int i = ci - k; i <= ci + k; ++i)
      if (i < 0 || j < 0 || i >= size_ || j >= size_ || reference <= Depth(i, j)) lit += 1;
  return lit / static_cast<float>((2 * k + 1) * (2 * k + 1));
}

}  // namespace og::cpu
