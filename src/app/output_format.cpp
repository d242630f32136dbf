#include "og/app/output_format.h"

#include <map>
#include <type_traits>
#include <variant>

#include "og/core/error.h"
#include "og/render/backend.h"

namespace og {

namespace {

constexpr const char* kVideoFormats[] = {"mp4", "gif"};

}  // namespace

bool IsVideo(const OutputFormat& format) {
  for (const char* video : kVideoFormats)
    if (format.name == video) return true;
  return false;
}

std::string OutputFormatList() {
  std::string list;
  for (const std::string_view format : BackendFormats()) list += std::string(format) + ", ";
  return list + kVideoFormats[0] + " or " + kVideoFormats[1];
}

OutputFormat ParseOutputFormat(const std::string& name) {
  OutputFormat format{name};
  if (IsVideo(format) || FindBackendForFormat(name)) return format;
  throw Error("unknown format '" + name + "' (use " + OutputFormatList() + ")");
}

std::string Extension(const OutputFormat& format) {
  if (const BackendInfo* backend = FindBackendForFormat(format.name)) return std::string(backend->extension);
  return format.name;
}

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

// One backend of each name for the whole run: the CPU renderer keeps its glyph atlas and image
// mipmaps between frames, and the offscreen OpenGL context costs far more to make than a frame.
// They are never destroyed, so no EGL teardown races the driver's own exit handlers; the map is
// never destroyed either, so they stay reachable to the end (no leak for LeakSanitizer).
Backend& SharedBackend(const BackendInfo& info) {
  static auto* const backends = new std::map<std::string_view, Backend*>;
  Backend*& backend = (*backends)[info.name];
  if (!backend) backend = info.make().release();
  return *backend;
}

const BackendInfo& PixelBackend(const Frame& frame, PixelRenderer renderer) {
  return *FindBackend(ChooseRenderer(frame, renderer) == PixelRenderer::Cpu ? "cpu" : "gl");
}

}  // namespace

PixelRenderer ChooseRenderer(const Frame& frame, PixelRenderer wanted) {
  if (wanted != PixelRenderer::Auto) return wanted;
  return PrimitiveEstimate(frame) <= kCpuPrimitiveLimit ? PixelRenderer::Cpu : PixelRenderer::Gl;
}

Image RenderImage(const Frame& frame, int width, int height, PixelRenderer renderer) {
  Backend& backend = SharedBackend(PixelBackend(frame, renderer));
  backend.Open(width, height);
  backend.Render(frame);
  return backend.ReadBack();
}

void WriteFrame(const Frame& frame, const OutputFormat& format, int width, int height, const std::string& path,
                PixelRenderer renderer) {
  if (IsVideo(format)) throw Error("cannot write one frame as " + format.name + ": " + path);
  const BackendInfo* info = FindBackendForFormat(format.name);
  if (!info) throw Error("unknown format '" + format.name + "' (use " + OutputFormatList() + ")");
  Backend& backend = SharedBackend(info->pixels ? PixelBackend(frame, renderer) : *info);
  backend.Open(width, height);
  backend.Render(frame);
  backend.Finish(path);
}

}  // namespace og
