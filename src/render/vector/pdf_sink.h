// PdfSink: writes a one-page PDF 1.4 directly.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "deflate.h"
#include "output_buffer.h"
#include "pdf_file.h"
#include "pdf_glyph_fonts.h"
#include "vector_sink.h"

namespace og::vector {

// The page's content stream starts with a flip (1 0 0 -1 0 H cm), so that every coordinate is a
// pixel coordinate. PDF has no arc operator, so arcs become cubic Béziers (a quarter turn each,
// radial error below 3e-4 of the radius). A full circle is instead the unit circle, drawn once
// in a form XObject (/C stroked, /D filled) and placed with `cm` ("q r 0 0 r x y cm w /C Do Q"):
// a quarter of the bytes and numbers of four Béziers. Opacity uses ExtGState (CA/ca), so
// translucency is exact. Images are XObjects compressed as in PNG files (libpng makes them, so
// they are compressed even without zlib in this build). Smooth surfaces are Gouraud shadings
// (type 4, their vertex data binary and compressed like the content). Text is drawn in Type 3 fonts made of the glyph outlines (see
// PdfGlyphFonts): nothing is embedded, and the text can still be searched and copied.
// The content stream goes to the file as it is produced; it is compressed in builds with zlib.
class PdfSink final : public VectorSink {
 public:
  // Creates the file. Throws og::Error(reason).
  explicit PdfSink(const std::string& file);
  ~PdfSink() override;

  void Begin(int width, int height, const Color& background) override;
  void MoveTo(Real x, Real y) override;
  void LineTo(Real x, Real y) override;
  void Arc(Real cx, Real cy, Real r, Real a1, Real a2, bool connect) override;
  void Circle(Real cx, Real cy, Real r) override;
  void ClosePath() override { content_ << "h\n"; }
  void Paint(const PathPaint& paint) override;
  void Text(const TextRun& text) override;
  // An image XObject (RGB, with an SMask of its alpha unless it is opaque) placed with `cm`.
  void Image(const ImageRun& image) override;
  // Opaque pieces: one free-form Gouraud shading (type 4, /S<n> sh), over their outlines filled
  // flat (PaintUnderlay: anti-aliased edges). Translucent ones: see TranslucentShaded.
  void Shaded(std::span<const ShadedPiece> pieces) override;
  bool UnderlaysShadings() const override { return true; }
  bool BlendsShadedRuns() const override { return true; }
  void End() override;

 private:
  // An image XObject to write at the end (the content stream is being written until then).
  struct PendingImage {
    int object, mask;  // object numbers; mask 0 for none
    int width, height;
    std::string data, mask_data;  // PNG-predicted zlib streams
    bool interpolate;
  };
  void WriteImage(const PendingImage& image);
  // A stream to write at the end (a shading, or a group's form).
  struct PendingShading {
    int object;
    std::string dictionary, data;
  };
  // A shading pattern to write at the end: its object and its shading's.
  struct PendingPattern {
    int object, shading;
  };

  struct PlacedCircle {
    Real x, y, r;
  };

  // The pieces' mesh as a shading stream to write at the end; returns its object.
  int AddShading(std::span<const ShadedPiece> pieces, Real grow = 0);
  // Viewers ignore the fill's opacity for `sh` (poppler and Cairo paint the shading opaque, as
  // they do a fill with a shading pattern), but all of them blend a transparency group with it.
  // So a run of translucent pieces (which do not overlap) is a group, a form XObject /G<n>
  // painted under the opacity with Do, that fills the outline of their union with their shading
  // as a pattern: one object, each pixel blended once, anti-aliased along the outline only. The
  // shading's triangles are grown by half a pixel (MeshShading's `grow`): poppler leaves gaps
  // of a pixel here and there between them, which the group would show as holes.
  void TranslucentShaded(std::span<const ShadedPiece> pieces);
  void Curve(Real x1, Real y1, Real x2, Real y2, Real x3, Real y3);
  void BezierCircle(Real cx, Real cy, Real r);
  // The circles of the path just painted, as placed forms; a stroke's width is divided by the
  // radius, since the form's user space is scaled by it.
  void PlaceCircles(const PathPaint& paint);
  void SetAlpha(float alpha);                  // `/a<n> gs` unless current
  void SetStroke(const Color& c, Real width);  // RG and w unless current
  void SetFill(const Color& c);                // rg unless current
  void Colour(const Color& c, const char* op);
  void WritePage(int width, int height);
  void WriteResources(const std::vector<int>& states, const std::vector<int>& fonts);
  void WriteCircleForm(int number, bool filled);

  PdfFile file_;
  int catalog_, pages_, page_, contents_, length_, resources_;  // object numbers
  int stroked_circle_ = 0, filled_circle_ = 0;                   // forms, once used
  std::unique_ptr<Deflater> deflater_;
  OutputBuffer content_;
  bool path_empty_ = true;             // no path operator since the last paint
  std::vector<PlacedCircle> circles_;  // of the path being built (kept to reuse the memory)
  Real circle_margin_ = 1;             // the stroked form's box: unit circle plus half a stroke
  PdfGlyphFonts fonts_;
  std::vector<PendingImage> images_;  // /I0, /I1, …
  std::vector<PendingShading> shadings_;  // /S0, /S1, …
  std::vector<PendingShading> groups_;    // /G0, /G1, …
  std::vector<PendingPattern> patterns_;
  std::map<float, int> alphas_;  // opacity → number of its ExtGState /a<n>
  float alpha_ = 1;
  Color stroke_ = Color::NoneColor(), fill_ = Color::NoneColor();  // current colours (none: unset)
  Real line_width_ = 1;  // PDF's initial line width
};

}  // namespace og::vector
