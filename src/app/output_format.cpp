#include "og/app/output_format.h"

#include "og/core/error.h"
#include "og/render/headless_gl.h"
#include "og/render/vector_writer.h"

namespace og {

OutputFormat ParseOutputFormat(const std::string& name) {
  if (name == "png") return OutputFormat::Png;
  if (name == "svg") return OutputFormat::Svg;
  if (name == "pdf") return OutputFormat::Pdf;
  if (name == "eps") return OutputFormat::Eps;
  if (name == "mp4") return OutputFormat::Mp4;
  if (name == "gif") return OutputFormat::Gif;
  throw Error("unknown format '" + name + "' (use png, svg, pdf, eps, mp4 or gif)");
}

const char* Extension(OutputFormat format) {
  switch (format) {
    case OutputFormat::Png: return "png";
    case OutputFormat::Svg: return "svg";
    case OutputFormat::Pdf: return "pdf";
    case OutputFormat::Eps: return "eps";
    case OutputFormat::Mp4: return "mp4";
    case OutputFormat::Gif: return "gif";
  }
  return "";
}

bool IsVideo(OutputFormat format) { return format == OutputFormat::Mp4 || format == OutputFormat::Gif; }

namespace {
// One offscreen context for the whole run: creating it costs far more than a frame. It is never
// destroyed, so no EGL teardown races the driver's own exit handlers.
HeadlessGl& SharedGl(int width, int height) {
  static HeadlessGl* gl = nullptr;
  if (!gl) {
    gl = new HeadlessGl(width, height);
  } else if (gl->Width() != width || gl->Height() != height) {
    gl->Resize(width, height);
  }
  return *gl;
}
}  // namespace

Image RenderImage(const Frame& frame, int width, int height) { return SharedGl(width, height).Render(frame); }

void WriteFrame(const Frame& frame, OutputFormat format, int width, int height, const std::string& path) {
  switch (format) {
    case OutputFormat::Png: WritePng(SharedGl(width, height).Render(frame), path); return;
    case OutputFormat::Svg: WriteVector(frame, width, height, VectorFormat::Svg, path); return;
    case OutputFormat::Pdf: WriteVector(frame, width, height, VectorFormat::Pdf, path); return;
    case OutputFormat::Eps: WriteVector(frame, width, height, VectorFormat::Eps, path); return;
    case OutputFormat::Mp4:
    case OutputFormat::Gif: throw Error(std::string("cannot write one frame as ") + Extension(format) + ": " + path);
  }
}

}  // namespace og
