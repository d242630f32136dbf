// OcclusionCull: removes the shapes of a DepthList that opaque areas nearer to the eye hide wholly.
#pragma once
#include <span>
#include <vector>

#include "depth_list.h"

namespace og::vector {

// The painter's algorithm writes every shape, hidden or not: the back half of a closed surface
// and whatever lies behind the front of a scene end up in the file, painted over, and the exact
// order spends most of its time on them. This pass finds them first with a depth buffer of one
// sample a pixel: the opaque, convex filled shapes (triangles, discs, convex polygons) are
// rasterised into it, nearest depth kept; a shape is hidden when at every sample within a margin
// of its box (the antialiased edge, its seam or its stroke's half width, and a pixel more) some
// opaque shape lies in front of it by a clear margin of depth.
//
// Only the far-behind is removed: the depth margin (a hundredth of the frame's depth range) keeps
// everything near the visible surface, so touching, crossing and interlocking shapes all go to the
// exact order as before, and removing a shape can change no pixel beyond what a sub-pixel gap in
// the front surface would show between two samples. Translucent shapes hide nothing (they can be
// hidden). Images of more than 16 M pixels are not culled (the buffer would take over 64 MB).
class OcclusionCull {
 public:
  // `line_reach` (pixels): strokes are tested against the occluders moved back by that many
  // pixels' worth of their depth slope, as BspOrder::SetLineReach places them.
  OcclusionCull(std::span<const PointRange> loops, std::span<const PixelPoint> points, std::span<const PathPaint> paints,
                int width, int height, Real line_reach = 0);

  // The shapes that may show, in their order.
  std::vector<DepthShape> Visible(const std::vector<DepthShape>& shapes);

 private:
  bool IsOccluder(const DepthShape& s) const;
  void Rasterise(const PixelPoint& a, const PixelPoint& b, const PixelPoint& c);
  bool Hidden(const DepthShape& s) const;

  std::span<const PointRange> loops_;
  std::span<const PixelPoint> points_;
  std::span<const PathPaint> paints_;
  int width_, height_;
  Real line_reach_;
  std::vector<float> depth_;  // nearest opaque depth at each pixel centre, row by row
  std::vector<float> line_depth_;  // the same with the occluders moved back, for strokes (may be empty)
  float margin_ = 0;          // how far in front an occluder must be
};

}  // namespace og::vector
