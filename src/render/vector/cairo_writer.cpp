#include "cairo_writer.h"

#include <cairo.h>

#include <algorithm>
#include <memory>

#include "cairo_sink.h"
#include "cairo_surface.h"
#include "frame_painter.h"

namespace og::vector {

namespace {

bool HasTranslucency(const Frame& frame) {
  const auto translucent = [](const Color& c) { return !c.none && c.a < 1; };
  if (translucent(frame.background)) return true;
  return std::any_of(frame.items.begin(), frame.items.end(), [&](const Primitive& item) {
    if (const PixelImage* image = std::get_if<PixelImage>(&item); image && !image->IsOpaque()) return true;
    return std::visit([&](const auto& p) { return translucent(p.style.color); }, item);
  });
}

CairoSink::Options OptionsFor(VectorFormat format, const Frame& frame) {
  CairoSink::Options options;
  if (format == VectorFormat::CairoPng) options.max_shapes = 8;
  options.mesh_patterns = format == VectorFormat::CairoPng;
  if (format == VectorFormat::Pdf) options.image_inset = kPdfImageInset;
  // PostScript has no transparency, so Cairo rasterises translucent parts into fallback images.
  options.coarse_stroke_extents =
      format == VectorFormat::Svg || format == VectorFormat::Pdf || (format == VectorFormat::Eps && !HasTranslucency(frame));
  return options;
}

}  // namespace

void WriteWithCairo(const Frame& frame, int width, int height, VectorFormat format, const std::string& file) {
  CairoSurface surface(format, file, width, height);
  const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.Get()), &cairo_destroy);
  CairoSink sink(cr.get(), OptionsFor(format, frame));
  FramePainter(sink, frame, width, height).Paint();
  // A failing operation puts the context into an error state and makes later ones no-ops, so one
  // check at the end catches every error.
  CheckCairo(cairo_status(cr.get()), "");
  surface.Finish();
}

}  // namespace og::vector
