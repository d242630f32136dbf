// Geometry: triangles after clipping and the perspective divide, with their attributes, sorted
// into the bands of rows they touch — prepared once, then filled band by band.
#pragma once
#include <cstdint>
#include <vector>

#include "clip_polygon.h"

namespace og::cpu {

// The picture is drawn in bands of rows small enough that a band's samples stay in the cache.
struct BandLayout {
  int width = 0, height = 0, rows = 1;
  int Count() const { return (height + rows - 1) / rows; }
  static BandLayout For(int width, int height, int samples);
};

// A corner in window coordinates (x right, y up) snapped to 1/256 pixel as GL snaps it, window
// depth and 1/w. Small, as a million segments make two million triangles.
struct ScreenCorner {
  std::int32_t x = 0, y = 0;  // 1/256 pixel
  float depth = 0;
  float inv_w = 1;
};

struct ScreenTriangle {
  ScreenCorner v[3];
  std::uint32_t attributes;  // index of corner 0's first attribute; corners follow, `stride` apart
  std::uint32_t flat;        // index of the primitive's own (flat) values in the shader
};

class Geometry {
 public:
  Geometry(const BandLayout& layout, int stride);

  // Room for n triangles, so that large batches grow without copying.
  void Reserve(std::size_t n);
  // Adds a clipped polygon (as a fan) whose attributes 0..stride−1 are used.
  void Add(const ClipPolygon& polygon, std::uint32_t flat);

  int Stride() const { return stride_; }
  const std::vector<ScreenTriangle>& Triangles() const { return triangles_; }
  const std::vector<std::uint32_t>& Bin(int band) const { return bins_[static_cast<std::size_t>(band)]; }
  const float* Attributes(const ScreenTriangle& t) const { return attributes_.data() + t.attributes; }

 private:
  BandLayout layout_;
  int stride_;
  std::vector<ScreenTriangle> triangles_;
  std::vector<float> attributes_;
  std::vector<std::vector<std::uint32_t>> bins_;
};

}  // namespace og::cpu
