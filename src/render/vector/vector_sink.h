// VectorSink: the drawing operations the frame painter emits, in pixel coordinates (y down); one
// implementation a backend (Cairo, and the direct SVG, EPS and PDF writers).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <string_view>

#include "og/draw/frame.h"
#include "path_paint.h"
#include "pixel_mapper.h"

namespace og::vector {

// A label ready to draw: visible, anchored inside the guard rectangle, valid UTF-8.
struct TextRun {
  Real x = 0, y = 0;  // the anchor on the baseline, in pixels
  Real size = 16;     // pixels
  std::string_view utf8;
  TextAlign align = TextAlign::Left;
  Color color;
};

// A pixel image ready to draw: width × height RGBA8 pixels (straight alpha, rows of 4·width bytes,
// row 0 first), placed by the affine map from image space (u to the right, v down, a pixel a
// unit) to the page: x = a·u + c·v + e, y = b·u + d·v + f.
struct ImageRun {
  int width = 0, height = 0;
  const std::uint8_t* rgba = nullptr;
  Real a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  float opacity = 1;    // of the whole image
  bool opaque = false;  // every pixel has alpha 255
  // Whether a pixel shows bigger than a page pixel (then it is drawn as a sharp square).
  bool Magnified() const { return std::hypot(a, b) > 1 + 1e-9 || std::hypot(c, d) > 1 + 1e-9; }
  // Whether a pixel shows smaller than a page pixel (then viewers may smooth it).
  bool Reduced() const { return std::hypot(a, b) < 1 - 1e-9 || std::hypot(c, d) < 1 - 1e-9; }
  // Whether the pixels lie on the page's axes without mirroring (b = c = 0, a, d > 0).
  bool Upright() const { return b == 0 && c == 0 && a > 0 && d > 0; }
  // The run shrunk by `pixels` of the page on every side, about its centre.
  ImageRun Inset(Real pixels) const {
    ImageRun r = *this;
    const Real du = pixels / std::hypot(a, b), dv = pixels / std::hypot(c, d);
    if (!(2 * du < width) || !(2 * dv < height)) return r;
    const Real su = 1 - 2 * du / width, sv = 1 - 2 * dv / height;
    r.a = a * su;
    r.b = b * su;
    r.c = c * sv;
    r.d = d * sv;
    r.e = e + a * du + c * dv;
    r.f = f + b * du + d * dv;
    return r;
  }
};

// A convex piece of a smooth surface whose colour changes across it: its corners (three or more,
// in order) and the colour at each, to be interpolated linearly in between (Gouraud shading).
// `flat` paints it in one colour (the mean of the corners', with the seam of opaque fills).
struct ShadedPiece {
  std::span<const PixelPoint> corners;
  std::span<const Color> colors;
  PathPaint flat;
};

// Poppler paints an image on every device pixel its edges touch, so an image whose edges lie on
// pixel edges comes out one pixel wider and taller, resampled. PDF images are shrunk by this much
// on each side (far too little to see anywhere else), so that 1:1 pixels stay exact there too.
inline constexpr Real kPdfImageInset = 0.001;

// The painter builds a path with MoveTo/LineTo/Arc/Circle/ClosePath and then paints it with
// Paint, which also clears it; Text is drawn at once. Every coordinate is finite and inside the
// guard rectangle (the painter clips), so sinks only have to write them.
class VectorSink {
 public:
  virtual ~VectorSink() = default;

  // Shapes that the painter may merge into one path (see BatchedPath).
  virtual int MaxBatchShapes() const { return 1000; }
  // Pieces one Shaded call may hold.
  virtual int MaxShadedPieces() const { return MaxBatchShapes(); }

  // Starts the picture; the background is none or invisible for a transparent picture.
  virtual void Begin(int width, int height, const Color& background) = 0;
  virtual void MoveTo(Real x, Real y) = 0;
  virtual void LineTo(Real x, Real y) = 0;
  // An arc about (cx, cy) from angle a1 to a2 > a1 (radians; with y down, increasing angles turn
  // clockwise on screen, as in Cairo). `connect`: a line joins the current point to the arc's
  // start (a sector); otherwise the arc starts a new subpath.
  virtual void Arc(Real cx, Real cy, Real r, Real a1, Real a2, bool connect) = 0;
  // A full circle as a closed subpath of its own, running the same way as Arc.
  virtual void Circle(Real cx, Real cy, Real r) = 0;
  virtual void ClosePath() = 0;
  // Paints the current path and starts a new, empty one.
  virtual void Paint(const PathPaint& paint) = 0;
  virtual void Text(const TextRun& text) = 0;
  // Draws an image at once (the painter has painted what came before). Its corners lie within
  // the guard rectangle's margin of the page.
  virtual void Image(const ImageRun& image) = 0;
  // Paints consecutive pieces of smooth surfaces in this order, at once (the painter has painted
  // what came before). Their corners are inside the guard rectangle; the pieces of one call are
  // opaque, or there is one, or (where BlendsShadedRuns) they share one opacity and do not
  // overlap. Formats without colour gradients paint each piece flat.
  virtual void Shaded(std::span<const ShadedPiece> pieces);
  // Whether Shaded paints the pieces' outlines beneath them first (PaintUnderlay): then a run
  // ends before a piece that overlaps one of it.
  virtual bool UnderlaysShadings() const { return false; }
  // Whether Shaded may paint the opaque pieces of one call in another order than they come (by
  // colour): then, too, a run ends before a piece that overlaps one of it.
  virtual bool ReordersShadedRuns() const { return false; }
  // Whether Shaded blends translucent pieces of one call as one object, so that the painter may
  // hand it consecutive ones of one opacity that do not overlap (each pixel of their union is
  // blended once, as in the raster renderers, with no seams along their shared edges).
  virtual bool BlendsShadedRuns() const { return false; }
  // Completes the picture (the direct writers write their file here). Throws og::Error.
  virtual void End() = 0;
};

// Paints each piece as a filled path in its flat paint: the sinks' fallback.
inline void PaintFlat(VectorSink& sink, const ShadedPiece& piece) {
  sink.MoveTo(piece.corners[0].x, piece.corners[0].y);
  for (std::size_t i = 1; i < piece.corners.size(); ++i) sink.LineTo(piece.corners[i].x, piece.corners[i].y);
  sink.ClosePath();
  sink.Paint(piece.flat);
}

// Beneath Gouraud shadings, which viewers paint without anti-aliasing (a pixel is the shading's
// where its centre is): the opaque pieces' outlines filled flat, anti-aliased, so that the pixels
// along an edge over what lies behind blend as in the other fills. Consecutive pieces whose
// colours differ by at most two 8-bit levels share one fill in the first one's colour (only a
// fraction of a pixel along the edges shows it), the outline of their union (FragmentMerge).
// Translucent pieces get none (they would be blended twice). `seam`: the fills' PathPaint::seam.
void PaintUnderlay(VectorSink& sink, std::span<const ShadedPiece> pieces, Real seam = 0);

inline void VectorSink::Shaded(std::span<const ShadedPiece> pieces) {
  for (const ShadedPiece& piece : pieces) PaintFlat(*this, piece);
}

}  // namespace og::vector
