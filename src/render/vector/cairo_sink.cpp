#include "cairo_sink.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

#include "font_face.h"

namespace og::vector {

void CairoSink::Begin(int width, int height, const Color& background) {
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  if (background.none || !(background.a > 0)) return;
  cairo_set_source_rgba(cr_, background.r, background.g, background.b, background.a);
  cairo_rectangle(cr_, 0, 0, width, height);
  cairo_fill(cr_);
}

void CairoSink::Arc(Real cx, Real cy, Real r, Real a1, Real a2, bool connect) {
  if (!connect) cairo_new_sub_path(cr_);
  cairo_arc(cr_, cx, cy, r, a1, a2);
}

void CairoSink::Circle(Real cx, Real cy, Real r) {
  cairo_new_sub_path(cr_);
  cairo_arc(cr_, cx, cy, r, 0, 2 * PI);
  cairo_close_path(cr_);
}

void CairoSink::Stroke(Real width) {
  cairo_set_line_width(cr_, width);
  if (!options_.coarse_stroke_extents) {
    cairo_stroke(cr_);
    return;
  }
  // A tolerance of one line width keeps Cairo's round pen at four vertices; from two line widths
  // on the pen degenerates to a point and Cairo drops the stroke as empty.
  const double tolerance = cairo_get_tolerance(cr_);
  cairo_set_tolerance(cr_, std::min(width, 2.0));
  cairo_stroke(cr_);
  cairo_set_tolerance(cr_, tolerance);  // cairo_arc uses it to choose its Bézier segments
}

void CairoSink::Paint(const PathPaint& paint) {
  const Color& c = paint.color;
  cairo_set_source_rgba(cr_, c.r, c.g, c.b, c.a);
  if (paint.op == PathPaint::Stroke) {
    Stroke(paint.width);
    return;
  }
  cairo_set_fill_rule(cr_, paint.op == PathPaint::FillEvenOdd ? CAIRO_FILL_RULE_EVEN_ODD : CAIRO_FILL_RULE_WINDING);
  if (paint.seam > 0) {
    cairo_fill_preserve(cr_);
    Stroke(paint.seam);
  } else {
    cairo_fill(cr_);
  }
}

void CairoSink::Shaded(std::span<const ShadedPiece> pieces) {
  if (!options_.mesh_patterns) {
    VectorSink::Shaded(pieces);
    return;
  }
  // With seams: the mesh is one fill a run, and runs end every few pieces; beneath the next
  // run, the seam covers the anti-aliased rim of the last, as between flat fills.
  PaintUnderlay(*this, pieces, pieces.front().flat.seam);
  cairo_pattern_t* mesh = cairo_pattern_create_mesh();
  const auto corner = [&](unsigned index, const Color& c) {
    cairo_mesh_pattern_set_corner_color_rgba(mesh, index, c.r, c.g, c.b, std::clamp(c.a, 0.0f, 1.0f));
  };
  for (const ShadedPiece& piece : pieces)
    for (std::size_t i = 1; i + 1 < piece.corners.size(); ++i) {
      cairo_mesh_pattern_begin_patch(mesh);
      cairo_mesh_pattern_move_to(mesh, piece.corners[0].x, piece.corners[0].y);
      cairo_mesh_pattern_line_to(mesh, piece.corners[i].x, piece.corners[i].y);
      cairo_mesh_pattern_line_to(mesh, piece.corners[i + 1].x, piece.corners[i + 1].y);
      corner(0, piece.colors[0]);
      corner(1, piece.colors[i]);
      corner(2, piece.colors[i + 1]);
      corner(3, piece.colors[0]);  // the fourth side closes back to the first corner
      cairo_mesh_pattern_end_patch(mesh);
    }
  for (const ShadedPiece& piece : pieces) {
    cairo_move_to(cr_, piece.corners[0].x, piece.corners[0].y);
    for (std::size_t i = 1; i < piece.corners.size(); ++i) cairo_line_to(cr_, piece.corners[i].x, piece.corners[i].y);
    cairo_close_path(cr_);
  }
  cairo_set_source(cr_, mesh);
  cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_WINDING);
  cairo_fill(cr_);
  cairo_pattern_destroy(mesh);
}

void CairoSink::Text(const TextRun& text) {
  if (!font_set_) {
    cairo_set_font_face(cr_, FontFace::DejaVuSans());
    font_set_ = true;
  }
  const std::string utf8(text.utf8);  // Cairo wants it NUL-terminated
  cairo_set_font_size(cr_, text.size);
  cairo_text_extents_t extents;
  cairo_text_extents(cr_, utf8.c_str(), &extents);
  Real x = text.x;
  if (text.align == TextAlign::Center) x -= 0.5 * extents.x_advance;
  if (text.align == TextAlign::Right) x -= extents.x_advance;
  const Color& c = text.color;
  cairo_set_source_rgba(cr_, c.r, c.g, c.b, c.a);
  cairo_move_to(cr_, x, text.y);
  cairo_show_text(cr_, utf8.c_str());
  cairo_new_path(cr_);  // drop the current point show_text leaves behind
}

void CairoSink::Image(const ImageRun& original) {
  const ImageRun image = options_.image_inset > 0 ? original.Inset(options_.image_inset) : original;
  // A surface of Cairo's own memory: vector surfaces keep a reference to it until the page is
  // finished, which is after this call returns.
  cairo_surface_t* surface =
      cairo_image_surface_create(image.opaque ? CAIRO_FORMAT_RGB24 : CAIRO_FORMAT_ARGB32, image.width, image.height);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    return;  // too big for Cairo (beyond 32767 pixels)
  }
  cairo_surface_flush(surface);
  unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int j = 0; j < image.height; ++j) {
    const std::uint8_t* in = image.rgba + static_cast<std::size_t>(j) * static_cast<std::size_t>(image.width) * 4;
    auto* out = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(j) * stride);
    for (int i = 0; i < image.width; ++i, in += 4) {
      // Native-endian 0xAARRGGBB, premultiplied.
      const std::uint32_t a = in[3];
      const auto pre = [a](std::uint32_t c) { return (c * a + 127) / 255; };
      out[i] = a << 24 | pre(in[0]) << 16 | pre(in[1]) << 8 | pre(in[2]);
    }
  }
  cairo_surface_mark_dirty(surface);
  cairo_save(cr_);
  cairo_matrix_t m;
  cairo_matrix_init(&m, image.a, image.b, image.c, image.d, image.e, image.f);
  cairo_transform(cr_, &m);
  cairo_set_source_surface(cr_, surface, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr_), image.Magnified() ? CAIRO_FILTER_NEAREST : CAIRO_FILTER_GOOD);
  cairo_new_path(cr_);
  cairo_rectangle(cr_, 0, 0, image.width, image.height);
  cairo_clip(cr_);
  cairo_paint_with_alpha(cr_, image.opacity);
  cairo_restore(cr_);
  cairo_surface_destroy(surface);
}

}  // namespace og::vector
