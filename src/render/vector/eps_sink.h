// EpsSink: writes Encapsulated PostScript (EPSF-3.0, level 2) directly.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "../frontend/file_writer.h"
#include "output_buffer.h"
#include "vector_sink.h"

namespace og::vector {

// The page is flipped once (0 H translate 1 -1 scale), so every coordinate is a pixel coordinate;
// one-letter procedures from the prolog keep the file small ("x y r c" is a circle, with
// PostScript's own arc operator). Text is drawn as glyph outlines, each glyph a procedure of the
// prolog, so any character of the font (γ, α, …) works without embedding a font.
// PostScript has no transparency: a translucent colour is blended with the background instead
// (the file says so), which is exact over the background and approximate over other shapes.
class EpsSink final : public VectorSink {
 public:
  // Creates the file. The frame's labels tell which glyphs the prolog defines. Throws
  // og::Error(reason).
  EpsSink(const std::string& file, const Frame& frame);

  void Begin(int width, int height, const Color& background) override;
  void MoveTo(Real x, Real y) override;
  void LineTo(Real x, Real y) override;
  void Arc(Real cx, Real cy, Real r, Real a1, Real a2, bool connect) override;
  void Circle(Real cx, Real cy, Real r) override;
  void ClosePath() override { out_ << "h\n"; }
  void Paint(const PathPaint& paint) override;
  void Text(const TextRun& text) override;
  // The level 2 `image` operator on DeviceRGB with ASCII85 data; alpha and opacity are blended
  // with the background like translucent colours.
  void Image(const ImageRun& image) override;
  // The pieces as free-form Gouraud shadings (type 4, `shfill`, LanguageLevel 3), their vertex
  // data an ASCII85 string, over their outlines filled flat
  // (PaintUnderlay: anti-aliased edges).
  void Shaded(std::span<const ShadedPiece> pieces) override;
  bool UnderlaysShadings() const override { return true; }
  void End() override;

 private:
  void NoteBlending();             // the comment on blending, once
  void SetColour(const Color& c);  // `k` unless it is already current
  void SetWidth(Real width);       // `w` unless it is already current
  void Prolog(int width, int height);

  bool deflate_images_ = false;
  bool shades_ = false;  // the frame has smooth meshes, which may be shaded (LanguageLevel 3)
  frontend::FileWriter file_;
  OutputBuffer out_;
  Color paper_ = {1, 1, 1};  // what translucent colours are blended with
  Color colour_ = Color::NoneColor();  // the current PostScript colour (none: not set yet)
  Real line_width_ = -1;
  bool blended_ = false;  // a translucent colour was blended (and the file says so)
  std::vector<std::uint32_t> glyphs_;  // glyphs of the labels, defined in the prolog
};

}  // namespace og::vector
