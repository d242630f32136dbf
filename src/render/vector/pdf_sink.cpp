#include "pdf_sink.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "../frontend/png_memory.h"
#include "deflate.h"
#include "fragment_merge.h"
#include "mesh_shading.h"
#include "pdf_file.h"
#include "text_layout.h"

namespace og::vector {

namespace {

constexpr int kDecimals = 2;  // 1/100 pixel
// zlib level 1 is several times faster than the default and compresses these streams almost as
// well (they are mostly digits).
constexpr int kDeflateLevel = 1;

// Circles are placed forms only where the scaled numbers keep their precision: big enough that
// the radius (three decimals) is exact to 0.1 %, and lines not much wider than the circle (the
// stroke's width is divided by the radius and the form's box grows with it).
constexpr Real kMinFormRadius = 0.5, kMaxFormWidthRatio = 100;

constexpr int kPngLevel = 6;

constexpr Real kKappa = 0.5522847498307936;  // 4/3 (√2 − 1): a quarter circle's Bézier controls

bool SameRgb(const Color& a, const Color& b) { return !b.none && a.r == b.r && a.g == b.g && a.b == b.b; }

// Collects bytes in a string (a compressed stream written later).
struct StringSink final : frontend::ByteSink {
  std::string bytes;
  void Write(std::string_view more) override { bytes.append(more); }
};

// The stream's data, deflated (and /Filter added to its dictionary) in builds with zlib.
std::string Compressed(std::string_view data, OutputBuffer& dictionary) {
  if (!CanDeflate()) return std::string(data);
  dictionary << " /Filter /FlateDecode";
  StringSink compressed;
  Deflater deflater(compressed, kDeflateLevel);
  deflater.Write(data);
  deflater.Finish();
  return std::move(compressed.bytes);
}

// Twice the signed area of a loop (positive counterclockwise in y-up terms).
Real SignedArea(std::span<const PixelPoint> loop) {
  Real sum = 0;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) sum += loop[j].x * loop[i].y - loop[i].x * loop[j].y;
  return sum;
}

// "12 0 R"
std::string Reference(int object) { return std::to_string(object) + " 0 R"; }

}  // namespace

PdfSink::PdfSink(const std::string& file)
    : file_(file),
      catalog_(file_.NewObject()),
      pages_(file_.NewObject()),
      page_(file_.NewObject()),
      contents_(file_.NewObject()),
      length_(file_.NewObject()),
      resources_(file_.NewObject()) {}

PdfSink::~PdfSink() = default;

void PdfSink::WritePage(int width, int height) {
  file_.BeginObject(catalog_) << "<< /Type /Catalog /Pages " << Reference(pages_) << " >>";
  file_.EndObject();
  file_.BeginObject(pages_) << "<< /Type /Pages /Kids [" << Reference(page_) << "] /Count 1 >>";
  file_.EndObject();
  OutputBuffer& page = file_.BeginObject(page_);
  page << "<< /Type /Page /Parent " << Reference(pages_) << " /MediaBox [0 0 ";
  page.Integer(width) << ' ';
  page.Integer(height) << "] /Resources " << Reference(resources_) << " /Contents " << Reference(contents_) << " >>";
  file_.EndObject();
}

void PdfSink::Begin(int width, int height, const Color& background) {
  WritePage(width, height);
  frontend::ByteSink& stream = file_.BeginStream(contents_, length_, CanDeflate() ? "/Filter /FlateDecode" : "");
  if (CanDeflate()) deflater_ = std::make_unique<Deflater>(stream, kDeflateLevel);
  content_.SetTarget(deflater_ ? static_cast<frontend::ByteSink*>(deflater_.get()) : &stream);
  content_ << "1 0 0 -1 0 ";
  content_.Integer(height) << " cm\n1 J 1 j\n";
  if (background.none || !(background.a > 0)) return;
  SetAlpha(background.a);
  SetFill(background);
  content_ << "0 0 ";
  content_.Integer(width) << ' ';
  content_.Integer(height) << " re f\n";
}

void PdfSink::MoveTo(Real x, Real y) {
  path_empty_ = false;
  content_.Number(x, kDecimals).Number(y, kDecimals) << "m\n";
}

void PdfSink::LineTo(Real x, Real y) {
  path_empty_ = false;
  content_.Number(x, kDecimals).Number(y, kDecimals) << "l\n";
}

void PdfSink::Curve(Real x1, Real y1, Real x2, Real y2, Real x3, Real y3) {
  content_.Number(x1, kDecimals).Number(y1, kDecimals).Number(x2, kDecimals).Number(y2, kDecimals);
  content_.Number(x3, kDecimals).Number(y3, kDecimals) << "c\n";
}

void PdfSink::Arc(Real cx, Real cy, Real r, Real a1, Real a2, bool connect) {
  const Real x0 = cx + r * std::cos(a1), y0 = cy + r * std::sin(a1);
  if (connect) LineTo(x0, y0);
  else MoveTo(x0, y0);
  const int pieces = std::max(1, static_cast<int>(std::ceil((a2 - a1) / PI_2 - 1e-9)));
  const Real step = (a2 - a1) / pieces;
  // The cubic closest to an arc of angle θ has its controls at 4/3 tan(θ/4) r along the tangents.
  const Real k = 4.0 / 3.0 * std::tan(step / 4) * r;
  Real c0 = std::cos(a1), s0 = std::sin(a1);
  for (int i = 1; i <= pieces; ++i) {
    const Real t = a1 + step * i, c1 = std::cos(t), s1 = std::sin(t);
    Curve(cx + r * c0 - k * s0, cy + r * s0 + k * c0, cx + r * c1 + k * s1, cy + r * s1 - k * c1, cx + r * c1, cy + r * s1);
    c0 = c1;
    s0 = s1;
  }
}

void PdfSink::Circle(Real cx, Real cy, Real r) {
  if (r >= kMinFormRadius) circles_.push_back({cx, cy, r});
  else BezierCircle(cx, cy, r);
}

void PdfSink::BezierCircle(Real cx, Real cy, Real r) {
  // Four quarters from angle 0 toward increasing angles (down first, since y points down).
  const Real k = kKappa * r;
  MoveTo(cx + r, cy);
  Curve(cx + r, cy + k, cx + k, cy + r, cx, cy + r);
  Curve(cx - k, cy + r, cx - r, cy + k, cx - r, cy);
  Curve(cx - r, cy - k, cx - k, cy - r, cx, cy - r);
  Curve(cx + k, cy - r, cx + r, cy - k, cx + r, cy);
  content_ << "h\n";
}

void PdfSink::SetAlpha(float alpha) {
  alpha = std::clamp(alpha, 0.0f, 1.0f);
  if (alpha == alpha_) return;
  alpha_ = alpha;
  const auto [it, added] = alphas_.emplace(alpha, static_cast<int>(alphas_.size()));
  content_ << "/a";
  content_.Integer(it->second) << " gs\n";
}

void PdfSink::Colour(const Color& c, const char* op) {
  content_.Number(c.r, 3).Number(c.g, 3).Number(c.b, 3) << op << '\n';
}

void PdfSink::SetStroke(const Color& c, Real width) {
  if (!SameRgb(c, stroke_)) {
    stroke_ = c;
    Colour(c, "RG");
  }
  if (width != line_width_) {
    line_width_ = width;
    content_.Number(width, 3) << "w\n";
  }
}

void PdfSink::SetFill(const Color& c) {
  if (SameRgb(c, fill_)) return;
  fill_ = c;
  Colour(c, "rg");
}

void PdfSink::Paint(const PathPaint& paint) {
  const bool stroke = paint.op == PathPaint::Stroke || paint.seam > 0;
  const Real width = paint.op == PathPaint::Stroke ? paint.width : paint.seam;
  if (stroke) {
    // Circles whose line would be too wide for their form are drawn as Béziers after all.
    std::erase_if(circles_, [&](const PlacedCircle& c) {
      if (width / c.r <= kMaxFormWidthRatio) return false;
      BezierCircle(c.x, c.y, c.r);
      return true;
    });
  }
  SetAlpha(paint.color.a);
  if (paint.op != PathPaint::Stroke) SetFill(paint.color);
  if (stroke) SetStroke(paint.color, width);
  if (!path_empty_) {
    const bool even_odd = paint.op == PathPaint::FillEvenOdd;
    if (paint.op == PathPaint::Stroke) content_ << "S\n";
    else if (paint.seam > 0) content_ << (even_odd ? "B*\n" : "B\n");  // fill, then stroke the outline
    else content_ << (even_odd ? "f*\n" : "f\n");
    path_empty_ = true;
  }
  PlaceCircles(paint);
}

void PdfSink::PlaceCircles(const PathPaint& paint) {
  const bool filled = paint.op != PathPaint::Stroke, stroked = !filled || paint.seam > 0;
  const Real width = filled ? paint.seam : paint.width;
  if (filled && filled_circle_ == 0 && !circles_.empty()) filled_circle_ = file_.NewObject();
  if (stroked && stroked_circle_ == 0 && !circles_.empty()) stroked_circle_ = file_.NewObject();
  for (const PlacedCircle& c : circles_) {
    content_ << "q ";
    content_.Number(c.r, 3) << "0 0 ";
    content_.Number(c.r, 3).Number(c.x, kDecimals).Number(c.y, kDecimals) << "cm";
    if (filled) content_ << " /D Do";
    if (stroked) {
      const Real scaled = width / c.r;  // the form's unit is the radius
      circle_margin_ = std::max(circle_margin_, 1 + scaled / 2);
      content_ << ' ';
      content_.Number(scaled, 5) << "w /C Do";
    }
    content_ << " Q\n";  // Q also restores the line width
  }
  circles_.clear();
}

void PdfSink::Text(const TextRun& text) {
  OutlineFont& font = OutlineFont::DejaVuSans();
  const TextLayout layout(font, text.utf8);
  if (layout.glyphs.empty()) return;
  SetAlpha(text.color.a);
  SetFill(text.color);
  // Tm flips text space back to y up at the baseline's start; the font size scales the glyphs.
  content_ << "BT\n1 0 0 -1 ";
  content_.Number(layout.StartX(text.x, text.size / font.UnitsPerEm(), text.align), kDecimals);
  content_.Number(text.y, kDecimals) << "Tm\n";
  int current = -1;
  for (const PlacedGlyph& g : layout.glyphs) {
    const PdfGlyphFonts::Code code = fonts_.Encode(g.glyph, g.code);
    if (code.font != current) {  // another font: end the string and switch
      if (current >= 0) content_ << "> Tj\n";
      current = code.font;
      content_ << "/T";
      content_.Integer(code.font) << ' ';
      content_.Fixed(text.size, 3) << " Tf\n<";
    }
    static constexpr char kDigits[] = "0123456789ABCDEF";
    content_ << kDigits[code.code >> 4] << kDigits[code.code & 15];
  }
  content_ << "> Tj\nET\n";
}

void PdfSink::Image(const ImageRun& original) {
  const ImageRun image = original.Inset(kPdfImageInset);
  PendingImage pending;
  pending.object = file_.NewObject();
  pending.mask = image.opaque ? 0 : file_.NewObject();
  pending.width = image.width;
  pending.height = image.height;
  pending.interpolate = image.Reduced();
  pending.data = frontend::PngImageData(frontend::EncodePng(image.rgba, image.width, image.height, frontend::PngChannels::Rgb, kPngLevel));
  if (!image.opaque)
    pending.mask_data = frontend::PngImageData(frontend::EncodePng(image.rgba, image.width, image.height, frontend::PngChannels::Alpha, kPngLevel));
  // The image fills the unit square of its space, first row at the top (y = 1): with the page
  // flipped to y down, the pixel map (a b c d e f) becomes (a·w, b·w, −c·h, −d·h, e + c·h, f + d·h).
  const Real w = image.width, h = image.height;
  SetAlpha(image.opacity);  // outside q … Q, which would undo it behind the sink's back
  content_ << "q ";
  content_.Number(image.a * w, 6).Number(image.b * w, 6).Number(-image.c * h, 6).Number(-image.d * h, 6);
  content_.Number(image.e + image.c * h, 4).Number(image.f + image.d * h, 4) << "cm /I";
  content_.Integer(static_cast<long long>(images_.size())) << " Do Q\n";
  images_.push_back(std::move(pending));
}

void PdfSink::WriteImage(const PendingImage& image) {
  const auto dictionary = [&](const char* colour_space, int colours, int mask) {
    OutputBuffer d;
    d << "/Type /XObject /Subtype /Image /Width ";
    d.Integer(image.width) << " /Height ";
    d.Integer(image.height) << " /ColorSpace " << colour_space << " /BitsPerComponent 8";
    if (image.interpolate) d << " /Interpolate true";
    if (mask != 0) d << " /SMask " << Reference(mask);
    d << " /Filter /FlateDecode /DecodeParms << /Predictor 15 /Colors ";
    d.Integer(colours) << " /BitsPerComponent 8 /Columns ";
    d.Integer(image.width) << " >>";
    return std::string(d.View());
  };
  file_.Stream(image.object, dictionary("/DeviceRGB", 3, image.mask), image.data);
  if (image.mask != 0) file_.Stream(image.mask, dictionary("/DeviceGray", 1, 0), image.mask_data);
}

int PdfSink::AddShading(std::span<const ShadedPiece> pieces, Real grow) {
  const MeshShading mesh(pieces, nullptr, grow);
  PendingShading shading{file_.NewObject(), {}, {}};
  OutputBuffer d;
  d << "/ShadingType 4 /ColorSpace /DeviceRGB /BitsPerCoordinate 16 /BitsPerComponent 8 /BitsPerFlag 8 /Decode [";
  d.Number(mesh.x0, 4).Number(mesh.x1, 4).Number(mesh.y0, 4).Number(mesh.y1, 4) << "0 1 0 1 0 1]";
  shading.data = Compressed(mesh.data, d);
  shading.dictionary = std::string(d.View());
  const int object = shading.object;
  shadings_.push_back(std::move(shading));
  return object;
}

void PdfSink::Shaded(std::span<const ShadedPiece> pieces) {
  if (pieces.empty()) return;
  if (pieces.front().flat.color.a < 1) {
    TranslucentShaded(pieces);
    return;
  }
  PaintUnderlay(*this, pieces);
  AddShading(pieces);
  SetAlpha(1);
  content_ << "/S";
  content_.Integer(static_cast<long long>(shadings_.size() - 1)) << " sh\n";
}

void PdfSink::TranslucentShaded(std::span<const ShadedPiece> pieces) {
  constexpr Real kGrow = 0.5;  // pixels: poppler leaves gaps between a shading's triangles
  const PendingPattern pattern{file_.NewObject(), AddShading(pieces, kGrow)};
  patterns_.push_back(pattern);
  // The outline of the union; FragmentMerge wants every loop wound the same way.
  FragmentMerge merge;
  std::vector<PixelPoint> loop;
  Real x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
  for (const ShadedPiece& piece : pieces) {
    loop.assign(piece.corners.begin(), piece.corners.end());
    if (SignedArea(loop) < 0) std::reverse(loop.begin(), loop.end());
    merge.Add(loop);
    for (const PixelPoint& p : loop) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  std::vector<PixelPoint> points;
  std::vector<PointRange> loops;
  merge.Outline(points, loops);
  if (loops.empty()) return;
  OutputBuffer form;
  form << "/Pattern cs /P scn\n";
  for (const PointRange& range : loops) {
    for (std::uint32_t k = 0; k < range.count; ++k)
      form.Number(points[range.first + k].x, kDecimals).Number(points[range.first + k].y, kDecimals) << (k == 0 ? "m\n" : "l\n");
    form << "h\n";
  }
  form << "f\n";
  // The group's box: the pieces' box and a pixel for anti-aliasing; its space is the page's at Do.
  OutputBuffer d;
  d << "/Type /XObject /Subtype /Form /BBox [";
  d.Number(x0 - 1, kDecimals).Number(y0 - 1, kDecimals).Number(x1 + 1, kDecimals).Number(y1 + 1, kDecimals);
  d << "] /Group << /S /Transparency >> /Resources << /Pattern << /P " << Reference(pattern.object) << " >> >>";
  PendingShading group{file_.NewObject(), {}, {}};
  group.data = Compressed(form.View(), d);
  group.dictionary = std::string(d.View());
  groups_.push_back(std::move(group));
  SetAlpha(pieces.front().flat.color.a);
  content_ << "/G";
  content_.Integer(static_cast<long long>(groups_.size() - 1)) << " Do\n";
}

void PdfSink::WriteResources(const std::vector<int>& states, const std::vector<int>& fonts) {
  OutputBuffer& out = file_.BeginObject(resources_);
  out << "<< /ExtGState <<";
  for (const auto& [alpha, index] : alphas_) {
    out << " /a";
    out.Integer(index) << ' ' << Reference(states[index]);
  }
  out << " >>\n/XObject <<";
  if (stroked_circle_ != 0) out << " /C " << Reference(stroked_circle_);
  if (filled_circle_ != 0) out << " /D " << Reference(filled_circle_);
  for (std::size_t i = 0; i < images_.size(); ++i) {
    out << " /I";
    out.Integer(static_cast<long long>(i)) << ' ' << Reference(images_[i].object);
  }
  for (std::size_t i = 0; i < groups_.size(); ++i) {
    out << " /G";
    out.Integer(static_cast<long long>(i)) << ' ' << Reference(groups_[i].object);
  }
  if (!shadings_.empty()) {
    out << " >>\n/Shading <<";
    for (std::size_t i = 0; i < shadings_.size(); ++i) {
      out << " /S";
      out.Integer(static_cast<long long>(i)) << ' ' << Reference(shadings_[i].object);
    }
  }
  out << " >>\n/Font <<";
  for (std::size_t i = 0; i < fonts.size(); ++i) {
    out << " /T";
    out.Integer(static_cast<long long>(i)) << ' ' << Reference(fonts[i]);
  }
  out << " >> >>";
  file_.EndObject();
}

void PdfSink::WriteCircleForm(int number, bool filled) {
  OutputBuffer data;
  const Real k = kKappa;
  data << "1 0 m\n";
  const Real curves[4][6] = {{1, k, k, 1, 0, 1}, {-k, 1, -1, k, -1, 0}, {-1, -k, -k, -1, 0, -1}, {k, -1, 1, -k, 1, 0}};
  for (const auto& curve : curves) {
    for (Real v : curve) data.Number(v, 6);
    data << "c\n";
  }
  data << (filled ? "h f\n" : "h S\n");
  // The box clips the form: the unit circle, plus half the widest line it is stroked with.
  const Real margin = filled ? 1.01 : 1.01 * circle_margin_;
  OutputBuffer dictionary;
  dictionary << "/Type /XObject /Subtype /Form /BBox [";
  dictionary.Number(-margin, 3).Number(-margin, 3).Number(margin, 3).Fixed(margin, 3) << "] /Resources << >>";
  file_.Stream(number, dictionary.View(), data.View());
}

void PdfSink::End() {
  content_.Flush();
  if (deflater_) deflater_->Finish();
  file_.EndStream();
  std::vector<int> states, font_objects;
  for (std::size_t i = 0; i < alphas_.size(); ++i) states.push_back(file_.NewObject());
  for (int i = 0; i < fonts_.FontCount(); ++i) font_objects.push_back(file_.NewObject());
  WriteResources(states, font_objects);
  for (const auto& [alpha, index] : alphas_) {
    OutputBuffer& out = file_.BeginObject(states[index]);
    out << "<< /Type /ExtGState /CA ";
    out.Fixed(alpha, 3) << " /ca ";
    out.Fixed(alpha, 3) << " >>";
    file_.EndObject();
  }
  if (stroked_circle_ != 0) WriteCircleForm(stroked_circle_, false);
  if (filled_circle_ != 0) WriteCircleForm(filled_circle_, true);
  for (const PendingImage& image : images_) WriteImage(image);
  for (const PendingShading& shading : shadings_) file_.Stream(shading.object, shading.dictionary, shading.data);
  for (const PendingShading& group : groups_) file_.Stream(group.object, group.dictionary, group.data);
  for (const PendingPattern& pattern : patterns_) {
    file_.BeginObject(pattern.object) << "<< /PatternType 2 /Shading " << Reference(pattern.shading) << " >>";
    file_.EndObject();
  }
  fonts_.Write(file_, font_objects);
  file_.Finish(catalog_);
}

}  // namespace og::vector
