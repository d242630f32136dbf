// PixelMapper: maps world points to the pixel space of one output image (the sinks' coordinates).
#pragma once
#include <cmath>
#include <vector>

#include "og/core/mat4.h"
#include "og/draw/style.h"
#include "og/draw/view.h"

namespace og::vector {

// A point in pixel space: x right, y down, z the depth in [-1, 1] (larger is farther).
struct PixelPoint {
  Real x = 0, y = 0, z = 0;
  bool IsFinite() const { return std::isfinite(x) && std::isfinite(y); }
};

// Twice the signed area of a loop in pixel space (positive for one winding, negative for the other).
inline Real TwiceSignedArea(const std::vector<PixelPoint>& loop) {
  Real area = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const PixelPoint& a = loop[i];
    const PixelPoint& b = loop[(i + 1) % loop.size()];
    area += a.x * b.y - b.x * a.y;
  }
  return area;
}

class PixelMapper {
 public:
  PixelMapper(const View& view, int width, int height);

  // World → homogeneous clip coordinates. The matrix is computed once here because
  // View::ToPixel recomputes it for every point, which dominates the time for big frames.
  Vec4 ToClip(const P3d& world) const { return to_clip_.Apply(world); }
  // Clip → pixel; NaN coordinates for points on or behind the eye plane (w <= 0).
  PixelPoint FromClip(const Vec4& clip) const;
  PixelPoint ToPixel(const P3d& world) const { return FromClip(ToClip(world)); }

  // Reference pixels (1/720 of the image height: line weights, text sizes) → pixels.
  Real FromReference(Real reference_pixels) const { return reference_pixels * height_ / kReferenceHeight; }
  // Pixels per world unit of a 2D view.
  Real PixelsPerUnit() const { return pixels_per_unit_; }
  // Unit vector from `world` toward the viewer (constant for orthographic views).
  V3d TowardEye(const P3d& world) const;

  int Width() const { return width_; }
  int Height() const { return height_; }

 private:
  const View& view_;
  int width_, height_;
  Mat4 to_clip_;
  Real pixels_per_unit_;
};

}  // namespace og::vector
