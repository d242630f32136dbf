/// VideoWriter: frames as a video file (MP4/H.264 or GIF) through the ffmpeg program — raw RGBA
/// frames go down a pipe to ffmpeg's standard input; the file appears under its name only when
/// ffmpeg has finished it.
#pragma once
#include <memory>
#include <string>

#include "og/render/image.h"

namespace og {

enum class VideoFormat { Mp4, Gif };

class VideoWriter {
 public:
  // Starts ffmpeg for width × height frames at `fps` frames a second. Throws og::Error when ffmpeg
  // is not installed, the folder cannot be written or the size is invalid.
  VideoWriter(const std::string& path, VideoFormat format, int width, int height, int fps = 30);
  ~VideoWriter();  // without Finish: stops ffmpeg and removes the unfinished file
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Appends one frame (its size must be the video's); og::Error when ffmpeg has stopped.
  void Add(const Image& frame);
  // Closes the pipe, waits for ffmpeg and puts the file in place; og::Error with ffmpeg's
  // message when it failed (then no file is left).
  void Finish();
  int Frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The folder of the ffmpeg program on PATH, or "" when there is none.
std::string FindFfmpeg();

}  // namespace og
