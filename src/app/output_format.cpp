#include "og/app/output_format.h"

#include <type_traits>
#include <variant>

#include "og/core/error.h"
#include "og/render/cpu_renderer.h"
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

PixelRenderer ParsePixelRenderer(const std::string& name) {
  if (name == "auto") return PixelRenderer::Auto;
  if (name == "gl") return PixelRenderer::Gl;
  if (name == "cpu") return PixelRenderer::Cpu;
  throw Error("unknown renderer '" + name + "' (use auto, gl or cpu)");
}

namespace {

// Beyond this many segments and triangles the CPU rasteriser (one thread a core, per-primitive
// set-up) takes longer than starting OpenGL on llvmpipe and drawing there (about 0.3 s).
constexpr std::size_t kCpuPrimitiveLimit = 1'000'000;

// Segments and triangles the frame will become, roughly.
std::size_t PrimitiveEstimate(const Frame& frame) {
  std::size_t n = 0;
  for (const Primitive& item : frame.items)
    std::visit(
        [&](const auto& p) {
          using T = std::decay_t<decltype(p)>;
          if constexpr (std::is_same_v<T, Polyline>) n += p.points.size();
          if constexpr (std::is_same_v<T, FilledPolygon>)
            for (const auto& loop : p.loops) n += loop.size();
          if constexpr (std::is_same_v<T, Mesh>) n += p.indices.size() / 3;
          if constexpr (std::is_same_v<T, CircleArc>) n += 64;
          if constexpr (std::is_same_v<T, Text>) n += p.text.size();
        },
        item);
  return n;
}

// One CPU renderer for the whole run: its glyph atlas and image mipmaps are kept between frames.
CpuRenderer& SharedCpu() {
  static CpuRenderer cpu;
  return cpu;
}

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

PixelRenderer ChooseRenderer(const Frame& frame, PixelRenderer wanted) {
  if (wanted != PixelRenderer::Auto) return wanted;
  return PrimitiveEstimate(frame) <= kCpuPrimitiveLimit ? PixelRenderer::Cpu : PixelRenderer::Gl;
}

Image RenderImage(const Frame& frame, int width, int height, PixelRenderer renderer) {
  if (ChooseRenderer(frame, renderer) == PixelRenderer::Cpu) return SharedCpu().Render(frame, width, height);
  return SharedGl(width, height).Render(frame);
}

void WriteFrame(const Frame& frame, OutputFormat format, int width, int height, const std::string& path,
                PixelRenderer renderer) {
  switch (format) {
    case OutputFormat::Png: WritePng(RenderImage(frame, width, height, renderer), path); return;
    case OutputFormat::Svg: WriteVector(frame, width, height, VectorFormat::Svg, path); return;
    case OutputFormat::Pdf: WriteVector(frame, width, height, VectorFormat::Pdf, path); return;
    case OutputFormat::Eps: WriteVector(frame, width, height, VectorFormat::Eps, path); return;
    case OutputFormat::Mp4:
    case OutputFormat::Gif: throw Error(std::string("cannot write one frame as ") + Extension(format) + ": " + path);
  }
}

}  // namespace og
