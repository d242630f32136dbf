#include "eps_sink.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "../frontend/utf8.h"
#include "ascii85_encoder.h"
#include "deflate.h"
#include "glyph_path.h"
#include "mesh_shading.h"
#include "outline_font.h"
#include "text_layout.h"

namespace og::vector {

namespace {

constexpr int kDecimals = 2;      // 1/100 pixel

Real Degrees(Real radians) { return radians * 180 / PI; }

// The colour over an opaque background as PostScript can show it.
Color Blend(const Color& c, const Color& paper) {
  const float a = std::clamp(c.a, 0.0f, 1.0f);
  return {c.r * a + paper.r * (1 - a), c.g * a + paper.g * (1 - a), c.b * a + paper.b * (1 - a), 1};
}

// Whether the painter may hand some of the mesh's triangles to Shaded: it is smooth, and its colour
// may change across a triangle (normals or colours differ at its corners, or the light or the
// highlight is taken from every point).
bool MayShade(const Mesh& mesh, const Frame& frame) {
  const std::size_t n = mesh.vertices.size();
  if (mesh.normals.size() != n) return false;
  if (frame.central_light || (mesh.reflecting && !frame.view.camera.ortho)) return !mesh.indices.empty();
  const bool colors = mesh.colors.size() == n;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    if (a >= n || b >= n || c >= n) continue;
    if (!(mesh.normals[a] == mesh.normals[b]) || !(mesh.normals[a] == mesh.normals[c])) return true;
    if (colors && (!(mesh.colors[a] == mesh.colors[b]) || !(mesh.colors[a] == mesh.colors[c]))) return true;
  }
  return false;
}

void GlyphProcedure(OutputBuffer& out, std::uint32_t index, const GlyphOutline& glyph) {
  out << "/G";
  out.Integer(index) << " {";
  WriteGlyphPath(out, glyph, {"m", "l", "C", "h", 4});
  out << "\n} bind def\n";
}

}  // namespace

EpsSink::EpsSink(const std::string& file, const Frame& frame) : file_(file), out_(&file_) {
  OutlineFont* font = nullptr;
  for (const Primitive& item : frame.items)
    if (const og::Text* text = std::get_if<og::Text>(&item)) {
      if (font == nullptr) font = &OutlineFont::DejaVuSans();
      for (std::uint32_t code : frontend::DecodeUtf8(text->text)) glyphs_.push_back(font->GlyphIndex(code));
    }
  // Pixel images are compressed (FlateDecode, PostScript LanguageLevel 3); the rest is level 2.
  for (const Primitive& item : frame.items) deflate_images_ |= std::holds_alternative<PixelImage>(item) && CanDeflate();
  for (const Primitive& item : frame.items)
    if (const Mesh* mesh = std::get_if<Mesh>(&item)) shades_ = shades_ || MayShade(*mesh, frame);
  std::sort(glyphs_.begin(), glyphs_.end());
  glyphs_.erase(std::unique(glyphs_.begin(), glyphs_.end()), glyphs_.end());
}

void EpsSink::Begin(int width, int height, const Color& background) {
  Prolog(width, height);
  const bool has_background = !background.none && background.a > 0;
  if (has_background) paper_ = Blend(background, {1, 1, 1});  // a translucent one over white paper
  if (has_background && background.a < 1) NoteBlending();
  out_ << "ogdict begin\n0 ";
  out_.Integer(height) << " translate 1 -1 scale\n1 setlinecap 1 setlinejoin\n";
  if (!has_background) return;
  SetColour(paper_);
  out_ << "0 0 ";
  out_.Integer(width) << ' ';
  out_.Integer(height) << " rectfill\n";
}

void EpsSink::MoveTo(Real x, Real y) {
  out_.Number(x, kDecimals).Number(y, kDecimals) << "m\n";
}

void EpsSink::LineTo(Real x, Real y) {
  out_.Number(x, kDecimals).Number(y, kDecimals) << "l\n";
}

void EpsSink::Arc(Real cx, Real cy, Real r, Real a1, Real a2, bool connect) {
  // `arc` starts with a line from the current point; a move to the start makes it a new subpath.
  if (!connect) MoveTo(cx + r * std::cos(a1), cy + r * std::sin(a1));
  out_.Number(cx, kDecimals).Number(cy, kDecimals).Number(r, kDecimals);
  out_.Number(Degrees(a1), 3).Number(Degrees(a2), 3) << "a\n";
}

void EpsSink::Circle(Real cx, Real cy, Real r) {
  out_.Number(cx, kDecimals).Number(cy, kDecimals).Number(r, kDecimals) << "c\n";
}

void EpsSink::NoteBlending() {
  if (blended_) return;
  blended_ = true;
  out_ << "% PostScript has no transparency: translucent colours are blended with the background\n"
          "% (exact over the background, approximate over other shapes).\n";
}

void EpsSink::SetColour(const Color& wanted) {
  const Color c = wanted.a < 1 ? Blend(wanted, paper_) : wanted;
  if (wanted.a < 1) NoteBlending();
  if (!colour_.none && c.r == colour_.r && c.g == colour_.g && c.b == colour_.b) return;
  colour_ = c;
  out_.Number(c.r, 3).Number(c.g, 3).Number(c.b, 3) << "k\n";
}

void EpsSink::SetWidth(Real width) {
  if (width == line_width_) return;
  line_width_ = width;
  out_.Number(width, 3) << "w\n";
}

void EpsSink::Paint(const PathPaint& paint) {
  SetColour(paint.color);
  if (paint.op == PathPaint::Stroke) {
    SetWidth(paint.width);
    out_ << "s\n";
    return;
  }
  if (paint.seam > 0) {
    SetWidth(paint.seam);
    out_ << (paint.op == PathPaint::FillEvenOdd ? "B\n" : "b\n");
    return;
  }
  out_ << (paint.op == PathPaint::FillEvenOdd ? "F\n" : "f\n");
}

void EpsSink::Text(const TextRun& text) {
  OutlineFont& font = OutlineFont::DejaVuSans();
  const TextLayout layout(font, text.utf8);
  SetColour(text.color);
  // Font units are y up; the page is y down, hence the negative vertical scale. PostScript
  // divides, so the scale is exact.
  out_ << "gsave ";
  out_.Number(layout.StartX(text.x, text.size / font.UnitsPerEm(), text.align), kDecimals).Number(text.y, kDecimals);
  out_ << "translate ";
  out_.Number(text.size, 3).Integer(font.UnitsPerEm()) << " div dup neg scale\n";
  Real pen = 0;
  for (const PlacedGlyph& g : layout.glyphs) {
    if (g.x != pen) {
      out_.Number(g.x - pen, 0) << "0 translate ";
      pen = g.x;
    }
    out_ << 'G';
    out_.Integer(g.glyph) << '\n';
  }
  out_ << "f grestore\n";
}

void EpsSink::Image(const ImageRun& image) {
  if (!image.opaque || image.opacity < 1) NoteBlending();
  out_ << "gsave [";
  out_.Number(image.a, 6).Number(image.b, 6).Number(image.c, 6).Number(image.d, 6).Number(image.e, 4);
  out_.Fixed(image.f, 4) << "] concat /DeviceRGB setcolorspace\n<< /ImageType 1 /Width ";
  out_.Integer(image.width) << " /Height ";
  out_.Integer(image.height) << " /BitsPerComponent 8 /Decode [0 1 0 1 0 1] /ImageMatrix [1 0 0 1 0 0]";
  if (image.Reduced()) out_ << " /Interpolate true";
  out_ << "\n/DataSource currentfile /ASCII85Decode filter" << (deflate_images_ ? " /FlateDecode filter" : "")
       << " >> image\n";
  const float opacity = std::clamp(image.opacity, 0.0f, 1.0f);
  const auto channel = [&](const std::uint8_t* p, int c) -> std::uint8_t {
    if (image.opaque && opacity >= 1) return p[c];
    const float a = opacity * static_cast<float>(p[3]) / 255.0f;
    const float paper = c == 0 ? paper_.r : c == 1 ? paper_.g : paper_.b;
    return static_cast<std::uint8_t>(std::lround(std::clamp(static_cast<float>(p[c]) / 255.0f * a + paper * (1 - a), 0.0f, 1.0f) * 255.0f));
  };
  // Row by row, RGB (over the paper where the image is translucent), compressed when it can be.
  Ascii85Encoder text(out_);
  std::unique_ptr<Deflater> deflater;
  if (deflate_images_) deflater = std::make_unique<Deflater>(text, 6);
  frontend::ByteSink& data = deflater ? static_cast<frontend::ByteSink&>(*deflater) : text;
  std::string row(static_cast<std::size_t>(image.width) * 3, '\0');
  for (int j = 0; j < image.height; ++j) {
    const std::uint8_t* p = image.rgba + static_cast<std::size_t>(j) * static_cast<std::size_t>(image.width) * 4;
    for (int i = 0; i < image.width; ++i, p += 4)
      for (int c = 0; c < 3; ++c) row[static_cast<std::size_t>(i) * 3 + static_cast<std::size_t>(c)] = static_cast<char>(channel(p, c));
    data.Write(row);
  }
  if (deflater) deflater->Finish();
  text.Finish();
  out_ << "grestore\n";
}

void EpsSink::Shaded(std::span<const ShadedPiece> pieces) {
  PaintUnderlay(*this, pieces);
  for (const ShadedPiece& piece : pieces)
    if (piece.flat.color.a < 1) NoteBlending();
  // A PostScript string holds at most 65535 bytes: that many vertices a shading.
  constexpr std::size_t kMaxTriangles = 65535 / (3 * MeshShading::kVertexBytes);
  std::size_t first = 0;
  while (first < pieces.size()) {
    std::size_t end = first, triangles = 0;
    while (end < pieces.size() && (end == first || triangles + pieces[end].corners.size() - 2 <= kMaxTriangles))
      triangles += pieces[end++].corners.size() - 2;
    const MeshShading mesh(pieces.subspan(first, end - first), &paper_);
    out_ << "<< /ShadingType 4 /ColorSpace /DeviceRGB /BitsPerCoordinate 16 /BitsPerComponent 8 /BitsPerFlag 8\n/Decode [";
    out_.Number(mesh.x0, 4).Number(mesh.x1, 4).Number(mesh.y0, 4).Number(mesh.y1, 4) << "0 1 0 1 0 1] /DataSource <~\n";
    Ascii85Encoder text(out_);
    text.Write(mesh.data);
    text.Finish();
    out_ << " >> shfill\n";
    first = end;
  }
}

void EpsSink::Prolog(int width, int height) {
  out_ << "%!PS-Adobe-3.0 EPSF-3.0\n%%Creator: opengeom\n%%BoundingBox: 0 0 ";
  out_.Integer(width) << ' ';
  out_.Integer(height) << "\n%%HiResBoundingBox: 0 0 ";
  out_.Integer(width) << ' ';
  out_.Integer(height) << "\n%%LanguageLevel: " << (deflate_images_ || shades_ ? "3" : "2") << "\n%%DocumentData: Clean7Bit\n%%EndComments\n%%BeginProlog\n/ogdict ";
  out_.Integer(static_cast<long long>(glyphs_.size()) + 20) << " dict def\nogdict begin\n"
          "/m /moveto load def /l /lineto load def /C /curveto load def /h /closepath load def\n"
          "/a /arc load def /k /setrgbcolor load def /w /setlinewidth load def\n"
          "/s /stroke load def /f /fill load def /F /eofill load def\n"
          "% x y r c: a circle as a closed subpath of its own\n"
          "/c { 3 copy 3 -1 roll add exch moveto 0 360 arc closepath } bind def\n"
          "% fill, then stroke the outline in the same colour (hides seams between triangles)\n"
          "/b { gsave fill grestore stroke } bind def /B { gsave eofill grestore stroke } bind def\n";
  if (!glyphs_.empty()) {
    out_ << "% glyphs of DejaVu Sans in font units, y up (G<index>)\n";
    OutlineFont& font = OutlineFont::DejaVuSans();
    for (std::uint32_t index : glyphs_) GlyphProcedure(out_, index, font.Glyph(index));
  }
  out_ << "end\n%%EndProlog\n";
}

void EpsSink::End() {
  out_ << "end\nshowpage\n%%Trailer\n%%EOF\n";
  out_.Flush();
  file_.Close();
}

}  // namespace og::vector
