// WriteVector: the public entry point of the vector export (og/render/vector_writer.h).
#include "og/render/vector_writer.h"

#include "cairo_writer.h"
#include "eps_sink.h"
#include "frame_painter.h"
#include "og/core/atomic_file.h"
#include "og/core/error.h"
#include "og/render/image.h"
#include "pdf_sink.h"
#include "svg_sink.h"
#include "vector_backend.h"

namespace og {

namespace {

void CheckSize(int width, int height) { RequireImageSize("", width, height); }

// Paints the frame with the writer of the format into `file`; throws og::Error with the reason.
void WriteDirect(const Frame& frame, int width, int height, VectorFormat format, const std::string& file) {
  const auto paint = [&](vector::VectorSink& sink) { vector::FramePainter(sink, frame, width, height).Paint(); };
  switch (format) {
    case VectorFormat::Svg: {
      vector::SvgSink sink(file);
      return paint(sink);
    }
    case VectorFormat::Eps: {
      vector::EpsSink sink(file, frame);
      return paint(sink);
    }
    case VectorFormat::Pdf: {
      vector::PdfSink sink(file);
      return paint(sink);
    }
    case VectorFormat::CairoPng:
      return vector::WriteWithCairo(frame, width, height, format, file);
  }
  throw Error("unknown vector format");
}

}  // namespace

namespace vector {

void WriteVectorWith(VectorBackend backend, const Frame& frame, int width, int height, VectorFormat format,
                     const std::string& path) {
  CheckSize(width, height);
  AtomicFile file(path);  // throws "cannot write <path>: ..." for a missing or unwritable folder
  try {
    if (backend == VectorBackend::Cairo) WriteWithCairo(frame, width, height, format, file.TempPath());
    else WriteDirect(frame, width, height, format, file.TempPath());
  } catch (const Error& e) {
    throw Error("cannot write " + path + ": " + e.what());
  }
  file.Commit();
}

}  // namespace vector

void WriteVector(const Frame& frame, int width, int height, VectorFormat format, const std::string& path) {
  vector::WriteVectorWith(vector::VectorBackend::Direct, frame, width, height, format, path);
}

}  // namespace og
