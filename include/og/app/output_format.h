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

// The frame as pixels from the one shared headless OpenGL context of the program.
Image RenderImage(const Frame& frame, int width, int height);

// Writes the frame at width × height: PNG through headless OpenGL, the others through the vector
// writers; a video format throws og::Error (videos are written by RenderJob).
void WriteFrame(const Frame& frame, OutputFormat format, int width, int height, const std::string& path);

}  // namespace og
