#include "vector_sink.h"

#include <vector>

#include "fragment_merge.h"

namespace og::vector {

void PaintUnderlay(VectorSink& sink, std::span<const ShadedPiece> pieces, Real seam) {
  constexpr float kTolerance = 2.0f / 255;
  FragmentMerge merge;
  std::vector<PixelPoint> points;
  std::vector<PointRange> loops;
  PathPaint paint{PathPaint::FillNonZero, {}, 0, seam};
  const auto flush = [&] {
    if (merge.Empty()) return;
    merge.Outline(points, loops);
    merge.Clear();
    for (const PointRange& loop : loops) {
      sink.MoveTo(points[loop.first].x, points[loop.first].y);
      for (std::uint32_t k = 1; k < loop.count; ++k) sink.LineTo(points[loop.first + k].x, points[loop.first + k].y);
      sink.ClosePath();
    }
    if (!loops.empty()) sink.Paint(paint);
  };
  for (const ShadedPiece& piece : pieces) {
    if (piece.flat.color.a < 1) continue;
    const Color& c = piece.flat.color;
    if (!merge.Empty() && std::max({std::abs(c.r - paint.color.r), std::abs(c.g - paint.color.g), std::abs(c.b - paint.color.b)}) > kTolerance)
      flush();
    if (merge.Empty()) paint.color = c;
    merge.Add(piece.corners);
  }
  flush();
}

}  // namespace og::vector
