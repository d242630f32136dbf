// BatchedPath: collects consecutive shapes of the same paint into one path of a VectorSink.
#pragma once
#include "path_paint.h"
#include "vector_sink.h"

namespace og::vector {

// Painting a million segments as one path instead of a million paths is about ten times faster in
// SVG and PDF and makes the files much smaller. Merging is exact only for opaque colours (a
// translucent overlap would be blended once instead of twice) and for fills whose subpaths all
// wind the same way (callers orient them so), hence the rules in Begin(). The sink says how many
// shapes a path may hold.
class BatchedPath {
 public:
  explicit BatchedPath(VectorSink& sink) : sink_(sink), max_shapes_(sink.MaxBatchShapes()) {}
  ~BatchedPath() = default;  // the caller flushes; painting from a destructor would hide errors
  BatchedPath(const BatchedPath&) = delete;
  BatchedPath& operator=(const BatchedPath&) = delete;

  // Where a shape may paint, in pixels (its antialiased edges included); empty: nowhere known.
  struct Box {
    Real x0 = 1, y0 = 1, x1 = 0, y1 = 0;
  };
  // Prepares for a shape of this paint: continues the open batch when that cannot change the
  // picture, otherwise paints the open batch first. The caller then appends subpaths. A shape
  // with a box does not join a batch whose boxed shapes it overlaps: where two items lie on each
  // other each blends its antialiased edges, as separate paths (and the raster renderers) do,
  // while one path blends them once.
  void Begin(const PathPaint& paint, const Box& box);
  void Begin(const PathPaint& paint) { Begin(paint, Box()); }
  // Paints the open batch, if any.
  void Flush();

 private:
  bool CanJoin(const PathPaint& paint, const Box& box) const;

  VectorSink& sink_;
  int max_shapes_;
  PathPaint paint_;
  bool open_ = false;
  int shapes_ = 0;  // in the open batch
  Box box_;         // of its boxed shapes
};

}  // namespace og::vector
