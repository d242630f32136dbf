// Rasteriser: fills triangles into a SampleBuffer the way GL does — vertices snapped to 1/256
// pixel, integer edge functions with the top-left rule (shared edges are filled exactly once),
// coverage and depth per sample, and one fragment a pixel, evaluated at the pixel centre.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "geometry.h"
#include "sample_buffer.h"

namespace og::cpu {

// The rows of the picture being filled: band `index` of the BandLayout.
struct Band {
  int index;
  int y0, y1;  // [y0, y1), window rows
};

// Perspective-correct barycentric weights of a triangle at any point of the window, and its
// interpolated attributes.
class TriangleWeights {
 public:
  TriangleWeights(const ScreenCorner* const (&v)[3], const float* const (&attr)[3], double area2)
      : v_(v), attr_(attr), area2_(area2) {}
  void At(double x, double y, float (&b)[3]) const {
    double w[3], sum = 0;
    for (int i = 0; i < 3; ++i) {
      const ScreenCorner& p = *v_[(i + 1) % 3];
      const ScreenCorner& q = *v_[(i + 2) % 3];
      const double px = p.x / 256.0, py = p.y / 256.0, qx = q.x / 256.0, qy = q.y / 256.0;
      w[i] = ((qx - px) * (y - py) - (qy - py) * (x - px)) / area2_ * v_[i]->inv_w;
      sum += w[i];
    }
    for (int i = 0; i < 3; ++i) b[i] = static_cast<float>(sum != 0 ? w[i] / sum : 1.0 / 3);
  }
  float Attr(const float (&b)[3], int k) const { return b[0] * attr_[0][k] + b[1] * attr_[1][k] + b[2] * attr_[2][k]; }
  // Attribute k of corner i (0, 1, 2).
  float Corner(int i, int k) const { return attr_[i][k]; }

 private:
  const ScreenCorner* const (&v_)[3];
  const float* const (&attr_)[3];
  double area2_;
};

// Fills a triangle into the band. `shade(x, y, weights, b, rgba, mask, flat)` is the fragment
// shader of pixel (x, y) with the weights b at its centre: it sets the colour (and may narrow
// the sample mask, as gl_SampleMask does) and returns false to discard the fragment.
template <class Shade>
void RasteriseTriangle(const ScreenTriangle& t, const float* attributes, int stride, const Band& band,
                       SampleBuffer& target, const MergeState& state, const Shade& shade) {
  const ScreenCorner* v[3] = {&t.v[0], &t.v[1], &t.v[2]};
  const float* attr[3] = {attributes, attributes + stride, attributes + 2 * stride};
  std::int64_t X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    X[i] = v[i]->x;
    Y[i] = v[i]->y;
  }
  std::int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
  if (area2 == 0) return;
  if (area2 < 0) {  // make it counter-clockwise: no face is culled
    std::swap(v[1], v[2]);
    std::swap(attr[1], attr[2]);
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
    area2 = -area2;
  }
  // Edge i runs from corner i + 1 to corner i + 2: E_i = A x + B y + C, positive inside; samples
  // on an edge belong to the triangle only on its top and left edges.
  std::int64_t A[3], B[3], C[3];
  for (int i = 0; i < 3; ++i) {
    const int p = (i + 1) % 3, q = (i + 2) % 3;
    A[i] = -(Y[q] - Y[p]);
    B[i] = X[q] - X[p];
    const bool top_left = (Y[q] - Y[p]) < 0 || ((Y[q] - Y[p]) == 0 && (X[q] - X[p]) < 0);
    C[i] = -(A[i] * X[p] + B[i] * Y[p]) - (top_left ? 0 : 1);
  }
  const int x0 = static_cast<int>(std::max<std::int64_t>(0, std::min({X[0], X[1], X[2]}) >> 8));
  const int x1 = static_cast<int>(std::min<std::int64_t>(target.Width() - 1, std::max({X[0], X[1], X[2]}) >> 8));
  const int y0 = static_cast<int>(std::max<std::int64_t>(band.y0, std::min({Y[0], Y[1], Y[2]}) >> 8));
  const int y1 = static_cast<int>(std::min<std::int64_t>(band.y1 - 1, std::max({Y[0], Y[1], Y[2]}) >> 8));
  if (x0 > x1 || y0 > y1) return;

  // Everything below is stepped from pixel to pixel: the edge functions exactly in integers,
  // depth and the barycentric weights (both linear in the window) in doubles.
  const SamplePattern& pattern = target.Pattern();
  const int n = pattern.count;
  const double inv_area = 1.0 / static_cast<double>(area2);
  std::int64_t sample_offset[3][4];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < n; ++k) sample_offset[i][k] = A[i] * pattern.x[k] + B[i] * pattern.y[k];
  // λ_i(X, Y) = (A_i X + B_i Y + C_i) / area2 without the fill-rule bias; depth = Σ λ_i z_i.
  double l_dx[3], l_dy[3], l_0[3];
  for (int i = 0; i < 3; ++i) {
    const int p = (i + 1) % 3;
    l_dx[i] = static_cast<double>(A[i]) * inv_area;
    l_dy[i] = static_cast<double>(B[i]) * inv_area;
    l_0[i] = -static_cast<double>(A[i] * X[p] + B[i] * Y[p]) * inv_area;
  }
  const double z_dx = l_dx[0] * v[0]->depth + l_dx[1] * v[1]->depth + l_dx[2] * v[2]->depth;
  const double z_dy = l_dy[0] * v[0]->depth + l_dy[1] * v[1]->depth + l_dy[2] * v[2]->depth;
  double z_0 = l_0[0] * v[0]->depth + l_0[1] * v[1]->depth + l_0[2] * v[2]->depth;
  // glPolygonOffset( factor, 0 ): the largest depth change a pixel (steps are in 1/256 pixel)
  // times the factor, and the result clamped to the depth range as GL does.
  const bool offset = state.polygon_offset > 0;
  if (offset) z_0 += state.polygon_offset * 256.0 * std::max(std::fabs(z_dx), std::fabs(z_dy));
  double z_offset[4];
  for (int k = 0; k < n; ++k) z_offset[k] = z_dx * pattern.x[k] + z_dy * pattern.y[k];
  const double z_centre = (z_dx + z_dy) * 128;
  std::int64_t centre_offset[3];
  for (int i = 0; i < 3; ++i) centre_offset[i] = (A[i] + B[i]) * 128;
  // With equal w at the corners (2D, parallel views, screen quads) weights need no division.
  const bool affine = v[0]->inv_w == v[1]->inv_w && v[1]->inv_w == v[2]->inv_w;

  const TriangleWeights weights(v, attr, static_cast<double>(area2) / (256.0 * 256.0));
  float depth[4] = {};
  float rgba[4];
  for (int py = y0; py <= y1; ++py) {
    // The pixels of this row the triangle may touch: a long thin triangle (a diagonal line) must
    // not cost its whole bounding box.
    int row_x0 = x0, row_x1 = x1;
    for (int i = 0; i < 3; ++i) {
      if (A[i] == 0) continue;
      // E_i ≥ 0 ⇔ x ≥ (or ≤) −(B y + C) / A, at the row's lower and upper edge.
      const double at_low = -(static_cast<double>(B[i]) * (py * 256.0) + C[i]) / A[i];
      const double at_high = -(static_cast<double>(B[i]) * (py * 256.0 + 256) + C[i]) / A[i];
      if (A[i] > 0) row_x0 = std::max(row_x0, static_cast<int>(std::floor(std::min(at_low, at_high) / 256)) - 1);
      else row_x1 = std::min(row_x1, static_cast<int>(std::floor(std::max(at_low, at_high) / 256)) + 1);
    }
    if (row_x0 > row_x1) continue;
    const std::int64_t row_x = static_cast<std::int64_t>(row_x0) << 8, row_y = static_cast<std::int64_t>(py) << 8;
    std::int64_t e[3];
    for (int i = 0; i < 3; ++i) e[i] = A[i] * row_x + B[i] * row_y + C[i];
    double z = z_0 + z_dx * static_cast<double>(row_x) + z_dy * static_cast<double>(row_y);
    for (int px = row_x0; px <= row_x1; ++px, z += z_dx * 256) {
      if (state.blend == Blend::NearestTranslucent) {  // one sample, at the centre
        if (((e[0] + centre_offset[0]) | (e[1] + centre_offset[1]) | (e[2] + centre_offset[2])) >= 0)
          target.NoteTranslucentDepth(px, py, static_cast<float>(offset ? std::clamp(z + z_centre, 0.0, 1.0) : z + z_centre));
        for (int i = 0; i < 3; ++i) e[i] += A[i] << 8;
        continue;
      }
      unsigned mask = 0;
      for (int k = 0; k < n; ++k) {
        if (((e[0] + sample_offset[0][k]) | (e[1] + sample_offset[1][k]) | (e[2] + sample_offset[2][k])) < 0) continue;
        mask |= 1u << k;
        depth[k] = static_cast<float>(offset ? std::clamp(z + z_offset[k], 0.0, 1.0) : z + z_offset[k]);
      }
      for (int i = 0; i < 3; ++i) e[i] += A[i] << 8;
      if (mask != 0) mask = target.DepthPasses(px, py, mask, depth, state.depth_func);
      if (mask == 0) continue;
      if (!target.InSplit(px, py, static_cast<float>(z + z_centre), state.translucent_split)) continue;
      const double cx = (static_cast<double>(px) + 0.5) * 256, cy = (static_cast<double>(py) + 0.5) * 256;
      float b[3];
      double sum = 0, w[3];
      for (int i = 0; i < 3; ++i) {
        w[i] = l_0[i] + l_dx[i] * cx + l_dy[i] * cy;
        if (!affine) w[i] *= v[i]->inv_w;
        sum += w[i];
      }
      for (int i = 0; i < 3; ++i) b[i] = static_cast<float>(affine ? w[i] : w[i] / sum);
      if (!shade(px, py, weights, b, rgba, mask, t.flat)) continue;
      target.Merge(px, py, mask, depth, rgba, state);
    }
  }
}

// One draw call: prepared geometry, the fragment shader and the GL state to fill it with.
class DrawCommand {
 public:
  virtual ~DrawCommand() = default;
  virtual void Draw(const Band& band, SampleBuffer& target) const = 0;
};

template <class Shade>
class ShadedCommand final : public DrawCommand {
 public:
  ShadedCommand(std::shared_ptr<const Geometry> geometry, Shade shade, const MergeState& state)
      : geometry_(std::move(geometry)), shade_(std::move(shade)), state_(state) {}

  void Draw(const Band& band, SampleBuffer& target) const override {
    const Geometry& g = *geometry_;
    for (const std::uint32_t i : g.Bin(band.index)) {
      const ScreenTriangle& t = g.Triangles()[i];
      RasteriseTriangle(t, g.Attributes(t), g.Stride(), band, target, state_, shade_);
    }
  }

 private:
  std::shared_ptr<const Geometry> geometry_;
  Shade shade_;
  MergeState state_;
};

template <class Shade>
std::unique_ptr<DrawCommand> MakeCommand(std::shared_ptr<const Geometry> geometry, Shade shade, const MergeState& state) {
  return std::make_unique<ShadedCommand<Shade>>(std::move(geometry), std::move(shade), state);
}

}  // namespace og::cpu
