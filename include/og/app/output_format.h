// OutputFormat: the kinds of file `og render` writes, and writing one frame as such a file.
#pragma once
#include <string>

#include "og/draw/frame.h"
#include "og/render/image.h"

namespace og {

enum class OutputFormat { Png, Svg, Pdf, Eps, Mp4, Gif };

// "png" → Png …; throws og::Error naming the format otherwise.
OutputFormat ParseOutputFormat(const std::string& name);
const char* Extension(OutputFormat format);
// Mp4 and Gif: all frames go into one file.
bool IsVideo(OutputFormat format);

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

// Writes the frame at width × height: PNG through RenderImage, the others through the vector
// writers; a video format throws og::Error (videos are written by RenderJob).
void WriteFrame(const Frame& frame, OutputFormat format, int width, int height, const std::string& path,
                PixelRenderer renderer = PixelRenderer::Auto);

}  // namespace og
