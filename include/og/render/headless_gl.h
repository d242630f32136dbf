/// HeadlessGl: an offscreen OpenGL 3.3 core context (EGL, Mesa surfaceless platform) with a
/// multisampled framebuffer; renders frames to Images without any display.
#pragma once
#include <memory>

#include "og/draw/frame.h"
#include "og/render/gl_renderer.h"
#include "og/render/image.h"

namespace og {

class HeadlessGl {
 public:
  // Throws og::Error with the reason when no EGL/OpenGL 3.3 context can be made or the size is invalid.
  HeadlessGl(int width, int height, int samples = 4);
  ~HeadlessGl();
  HeadlessGl(const HeadlessGl&) = delete;
  HeadlessGl& operator=(const HeadlessGl&) = delete;

  void Resize(int width, int height);
  int Width() const;
  int Height() const;

  void Draw(const Frame& frame);  // into the multisampled framebuffer, no read-back
  void Finish();                  // waits until the drawing is done (for timing without read-back)
  Image ReadBack();               // resolves and reads the last drawn frame
  Image Render(const Frame& frame) { Draw(frame); return ReadBack(); }
  const GlStats& LastStats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace og
