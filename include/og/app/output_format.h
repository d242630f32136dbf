/// OutputFormat: the kinds of file `og render` writes — each format of a render backend (found in
/// the registry of og/render/backend.h) and the videos — and writing one frame as such a file.
#pragma once
#include <string>

#include "og/draw/frame.h"
#include "og/render/image.h"

namespace og {

struct OutputFormat {
  std::string name;  // as `--format` takes it: "png", "svg", "mp4", …

  // The formats the program itself names.
  static const OutputFormat Png, Svg, Pdf, Eps, Mp4, Gif;
  bool operator==(const OutputFormat&) const = default;
};

inline const OutputFormat OutputFormat::Png{"png"};
inline const OutputFormat OutputFormat::Svg{"svg"};
inline const OutputFormat OutputFormat::Pdf{"pdf"};
inline const OutputFormat OutputFormat::Eps{"eps"};
inline const OutputFormat OutputFormat::Mp4{"mp4"};
inline const OutputFormat OutputFormat::Gif{"gif"};

// "png" → Png …: a backend's format or a video; throws og::Error naming the format otherwise.
OutputFormat ParseOutputFormat(const std::string& name);
// Every format, "png, svg, …, mp4 or gif", for help texts and errors.
std::string OutputFormatList();
// The file name's extension.
std::string Extension(const OutputFormat& format);
// Mp4 and Gif: all frames go into one file.
bool IsVideo(const OutputFormat& format);

// What makes the pixels: OpenGL (the program's one shared headless context, as the window draws),
// the CPU rasteriser (same batches and rules, no OpenGL start-up), or Auto: the CPU for frames of
// moderate size, OpenGL for very large ones (millions of segments or triangles).
enum class PixelRenderer { Auto, Gl, Cpu };

// "auto", "gl", "cpu"; throws og::Error naming the renderer otherwise.
PixelRenderer ParsePixelRenderer(const std::string& name);
// The renderer Auto chooses for this frame.
PixelRenderer ChooseRenderer(const Frame& frame, PixelRenderer wanted);

// The frame as pixels.
Image RenderImage(const Frame& frame, int width, int height, PixelRenderer renderer = PixelRenderer::Gl);

// Writes the frame at width × height with the backend of the format (PNG: the pixel renderer);
// a video format throws og::Error (videos are written by RenderJob).
void WriteFrame(const Frame& frame, const OutputFormat& format, int width, int height, const std::string& path,
                PixelRenderer renderer = PixelRenderer::Auto);

}  // namespace og
