// FramePainter: paints a Frame onto a VectorSink in pixel coordinates.
#pragma once
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "batched_path.h"
#include "depth_list.h"
#include "fragment_merge.h"
#include "guard_rect.h"
#include "og/draw/frame.h"
#include "pixel_mapper.h"
#include "vector_sink.h"

namespace og::vector {

// Paints the background and then the items: a 2D frame in drawing order (the painter's algorithm
// of 2D), a 3D frame depth-sorted (see DepthList), with lines that ignore the z-buffer and texts
// on top. 2D circles become true arcs. Everything a backend must not see (NaN, infinity, points
// behind the eye, coordinates far outside the image) is removed here, so that the sinks only
// translate drawing operations into their format.
class FramePainter {
 public:
  FramePainter(VectorSink& sink, const Frame& frame, int width, int height);

  // Begin, every item, End.
  void Paint();

 private:
  void Paint2d();
  void Paint3d();
  void PaintPolyline(const Polyline& line);
  BatchedPath::Box BoxOf(const std::vector<P3d>& points, Real margin) const;
  void PaintPolygon(const FilledPolygon& polygon);
  void PaintArc(const CircleArc& arc);
  void PaintArcAsPolyline(const CircleArc& arc);
  void PaintText(const Text& text);
  void PaintMesh(const Mesh& mesh);
  void PaintImage(const PixelImage& image);
  // The columns [u0, u1) and rows [v0, v1) of the image, at (e, f) on the page, as one run.
  void PaintImagePart(const PixelImage& image, int u0, int u1, int v0, int v1, Real a, Real b, Real c, Real d,
                      Real e, Real f);
  void PaintShapes(const DepthList& list);
  // Opaque fills inside the guard rectangle gather into merge_ while their 8-bit paint stays the
  // same, and are painted as the outline of their union (FragmentMerge). Pieces under
  // kSliverArea join the gathered ones whatever their paint (or the next), so that none is
  // painted on its own; translucent or clipped ones are dropped. True when the shape is taken.
  bool MergeOrDrop(const DepthList& list, const DepthShape& shape);
  void FlushMerge();
  // Whether the shape is a convex piece of a smooth surface whose colour changes across it by more
  // than one 8-bit level; then its corners and colours are appended to the run of shaded pieces
  // (which is painted first when the piece overlaps one of it: see PaintUnderlay), or, if it is
  // translucent and the sink blends runs, to the pending run of its opacity.
  // `under`: the open layers that lie under the shape (see below).
  bool AddShaded(const DepthList& list, const DepthShape& shape, std::size_t under);
  void PaintShaded();
  // A shape as it comes (shaded, merged or batched).
  void PaintShape(const DepthList& list, const DepthShape& shape);
  // Where the sink blends runs of translucent pieces (BlendsShadedRuns), a translucent piece is
  // not painted at once but joins an open layer: the order lets a shape move past those it does
  // not overlap, so that a translucent surface interleaved with another, with lines in front of
  // parts of it or with its own far side is a few runs, not a run a piece (the borders between
  // runs would show). Open layers are runs of translucent pieces of one opacity that do not
  // overlap, or shapes of any other kind, in painting order. A translucent piece joins the first
  // run of its opacity after the last layer it overlaps (or starts one at the end); any other
  // shape that overlaps an open layer joins the first layer of other shapes after the last one
  // it overlaps (or starts one), and a shape that overlaps none is painted at once.
  struct Extent {
    Real x0, y0, x1, y1;
    std::span<const PixelPoint> convex;  // a convex fill's loop, or empty (its box is used)
  };
  static Extent ExtentOf(const DepthList& list, const DepthShape& shape);
  std::size_t LayersUnder(const Extent& extent) const;  // 1 + the last layer it overlaps, or 0
  std::size_t NewLayer(const DepthList& list, bool run);
  void Defer(const DepthList& list, const DepthShape& shape, const Extent& extent, std::size_t under);
  void PaintLayers(const DepthList& list, std::size_t count);  // the first `count` open layers
  // Calls f(key) for the grid cells (`size` pixels square) the box meets.
  template <class F>
  static void ForCells(Real size, Real x0, Real y0, Real x1, Real y1, F f);

  VectorSink& sink_;
  const Frame& frame_;
  int width_, height_;
  PixelMapper mapper_;
  GuardRect guard_;
  BatchedPath batch_;
  FragmentMerge merge_;
  PathPaint merge_paint_;
  bool merge_whole_ = false;  // merge_ holds a piece that is not a sliver
  Real merge_area_ = 0;
  std::vector<PixelPoint> merged_points_;
  std::vector<PointRange> merged_loops_;
  std::vector<Real> loop_areas_;  // FlushMerge's, kept to allocate once
  std::vector<PixelPoint> loop_;  // reused for every polygon loop, to allocate once
  std::vector<std::uint8_t> crop_;  // the visible part of an image
  // A run of shaded pieces being gathered: their corners, colours and flat paints, and the
  // pieces by the cells of a coarse grid their boxes meet (for Overlaps).
  struct ShadedRun {
    // The side of the grid's cells (pixels) that Overlaps looks pieces up in: a few pieces across.
    // A layer's shapes (lines, labels) are larger than a run's pieces of a smooth surface, whose
    // cells are smaller (kPieceCell): with 32-pixel cells the pieces of a fine mesh were hundreds
    // to a cell, and the boxes tested made a tenth of the SVG's time.
    explicit ShadedRun(Real cell_size = 32) : cell(cell_size) {}
    Real cell;
    struct Range {
      std::size_t first, count;
      PathPaint flat;
      Real x0, y0, x1, y1;  // the piece's box
    };
    std::vector<PixelPoint> points;
    std::vector<Color> colors;
    std::vector<Range> ranges;
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
    bool Empty() const { return ranges.empty(); }
    // `cells`: whether to index the piece for Overlaps.
    void Add(std::span<const PixelPoint> piece, std::span<const Color> piece_colors, const PathPaint& flat, bool index,
             const Extent* extent = nullptr);
    // Whether the box meets a piece's box; with `piece` (convex), whether the piece overlaps one.
    bool Overlaps(std::span<const PixelPoint> piece, Real x0, Real y0, Real x1, Real y1) const;
    void Clear();
  };
  static constexpr Real kPieceCell = 8;
  ShadedRun run_ = ShadedRun(kPieceCell);
  struct Layer {
    bool run = false;                        // pieces in `area`; otherwise `shapes`, their extents in `area`
    ShadedRun area;
    std::vector<const DepthShape*> shapes;
  };
  std::vector<Layer> layers_;
  bool replaying_ = false;  // PaintLayers is painting a layer's shapes
  std::vector<ShadedPiece> shaded_pieces_;
  std::vector<Color> colors_;  // of one piece
};

}  // namespace og::vector
