// SvgSink: writes SVG 1.1 directly, in pixel units, with true arcs and text as <text>.
#pragma once
#include <string>
#include <unordered_map>

#include "../frontend/file_writer.h"
#include "output_buffer.h"
#include "vector_sink.h"

namespace og::vector {

// The linear gradient closest to a shaded piece's colours: the affine function of the page that
// fits the corners' colours best (least squares; exact for a triangle), reduced to its direction
// of steepest change (the largest singular vector), and the colours along it fitted to the
// corners'. `from` and `to` are the piece's extreme points along that direction.
struct SvgGradient {
  explicit SvgGradient(const ShadedPiece& piece);
  Real x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  Color from, to;
  bool flat = true;  // no change of colour across the piece
};

// One <path> a painted batch (d with M, L, A and Z; a circle is four quarter arcs), stroke and fill
// as presentation attributes; round caps and joins, the font and whitespace handling are set
// once on the enclosing group. Text stays text (searchable, and rendered by the viewer's own
// DejaVu Sans).
class SvgSink final : public VectorSink {
 public:
  // Creates the file. Throws og::Error(reason).
  explicit SvgSink(const std::string& file) : file_(file), out_(&file_) {}

  void Begin(int width, int height, const Color& background) override;
  void MoveTo(Real x, Real y) override;
  void LineTo(Real x, Real y) override;
  void Arc(Real cx, Real cy, Real r, Real a1, Real a2, bool connect) override;
  void Circle(Real cx, Real cy, Real r) override;
  void ClosePath() override;
  void Paint(const PathPaint& paint) override;
  void Text(const TextRun& text) override;
  // <image> with the pixels as a PNG data URI (RGB when opaque), pixelated when magnified.
  void Image(const ImageRun& image) override;
  // SVG has no Gouraud shading: each piece is filled (and its seam stroked) with a linear
  // gradient along the direction its colour changes most (see SvgGradient), exact where the
  // colour changes along one line of RGB (a light on a colour without highlight); equal gradients
  // are written once.
  void Shaded(std::span<const ShadedPiece> pieces) override;
  void End() override;

 private:
  void Point(char command, Real x, Real y);  // "M12.5 3"
  void ArcTo(Real r, Real x, Real y);         // a clockwise arc of at most a quarter turn
  void Colour(const char* attribute, const Color& c);  // ` fill="#rrggbb"` (+ opacity)
  void Escaped(std::string_view utf8);

  frontend::FileWriter file_;
  OutputBuffer out_;
  bool path_open_ = false;  // `<path d="` is written and awaits its paint
  std::unordered_map<std::string, int> gradients_;  // the text of each gradient written → its id
};

}  // namespace og::vector
