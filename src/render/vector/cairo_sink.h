// CairoSink: a VectorSink that draws on a Cairo context (Cairo's SVG, PDF, EPS and PNG).
#pragma once
#include <cairo.h>

#include "vector_sink.h"

namespace og::vector {

class CairoSink final : public VectorSink {
 public:
  struct Options {
    // Shapes a path may hold. Measured with Cairo 1.16: for SVG and PDF, paths of about a
    // thousand subpaths are several times faster than one path a shape, and also faster than one
    // giant path (whose stroke outline Cairo builds in memory at once); the image rasteriser is
    // fastest with small paths, whose bounding boxes stay small.
    int max_shapes = 1000;
    // Vector surfaces stroke every path once more, only to find its extents (for fallback images
    // and the EPS bounding box); a coarser tolerance while stroking makes that several times
    // faster and does not change what is written. Must be off where Cairo might rasterise (PNG,
    // or translucency in PostScript), since there it would coarsen the picture.
    bool coarse_stroke_extents = false;
    // Images shrunk by this many pixels on each side (kPdfImageInset for PDF).
    Real image_inset = 0;
    // Smooth surfaces shaded across with mesh patterns (Gouraud triangles) instead of flat. Cairo
    // rasterises them (its SVG surface writes them as images), so this is for PNG.
    bool mesh_patterns = false;
  };

  CairoSink(cairo_t* cr, const Options& options) : cr_(cr), options_(options) {}

  int MaxBatchShapes() const override { return options_.max_shapes; }
  // A mesh pattern's run is one fill: the longer, the fewer the seams between runs.
  int MaxShadedPieces() const override { return options_.mesh_patterns ? 1000 : options_.max_shapes; }
  void Begin(int width, int height, const Color& background) override;
  void MoveTo(Real x, Real y) override { cairo_move_to(cr_, x, y); }
  void LineTo(Real x, Real y) override { cairo_line_to(cr_, x, y); }
  void Arc(Real cx, Real cy, Real r, Real a1, Real a2, bool connect) override;
  void Circle(Real cx, Real cy, Real r) override;
  void ClosePath() override { cairo_close_path(cr_); }
  void Paint(const PathPaint& paint) override;
  void Text(const TextRun& text) override;
  // An image surface (premultiplied ARGB32, or RGB24 when opaque) as the source, painted through
  // the image's rectangle; nearest filtering when magnified.
  void Image(const ImageRun& image) override;
  // With mesh_patterns: the pieces' flat underlay (PaintUnderlay, with seams), then one fill of all their
  // outlines with a mesh pattern of their triangles (a Coons patch each, one corner repeated,
  // the corners' colours): one fill, so no seams between the pieces. Otherwise flat.
  void Shaded(std::span<const ShadedPiece> pieces) override;
  bool UnderlaysShadings() const override { return options_.mesh_patterns; }
  // Nothing to do: the caller finishes the surface and checks the context's status (a failing
  // Cairo operation makes later ones no-ops, so one check at the end catches every error).
  void End() override {}

 private:
  void Stroke(Real width);

  cairo_t* cr_;
  Options options_;
  bool font_set_ = false;
};

}  // namespace og::vector
