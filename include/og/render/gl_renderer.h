/// GlRenderer: draws a Frame with OpenGL 3.3 core into whatever framebuffer is bound.
/// The same code serves the headless EGL context and the interactive window.
#pragma once
#include <memory>

#include "og/draw/frame.h"

namespace og {
/// What the last frame cost OpenGL: draw calls and vertices, and whether the shadow map was drawn
/// (1) or the previous frame's was still right and kept (0).
struct GlStats {
  int draw_calls = 0;
  long long vertices = 0;
  int shadow_passes = 0;
};

class GlRenderer {
 public:
  GlRenderer();  // needs a current OpenGL 3.3 core context; throws og::Error otherwise
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  // Clears to the frame's background and draws every primitive for a width × height target.
  void Draw(const Frame& frame, int width, int height);
  const GlStats& LastStats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace og
