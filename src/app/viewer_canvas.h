// ViewerCanvas: the scene's picture in the window — GlRenderer draws a frame into a multisampled
// framebuffer of the drawing area's size, resolved into a texture that is copied into the window
// between the bars, under ImGui's menus. Drawn only when the frame, the size or the light change,
// so menus cost no re-render. A frame of a running animation is a draft: drawn with one sample
// straight into the texture (lines keep their own coverage antialiasing, only the edges of faces
// step), at about 1.7 times the multisampled rate on llvmpipe; the window draws the last frame
// again multisampled once it stands still.
#pragma once
#include "og/draw/frame.h"
#include "og/render/gl_renderer.h"
#include "og/render/image.h"

namespace og {

class ViewerCanvas {
 public:
  ViewerCanvas();  // needs the window's current OpenGL context
  ~ViewerCanvas();
  ViewerCanvas(const ViewerCanvas&) = delete;
  ViewerCanvas& operator=(const ViewerCanvas&) = delete;

  enum class Quality { Draft, Full };
  void Render(const Frame& frame, int width, int height, Quality quality = Quality::Full);
  int Width() const { return width_; }
  int Height() const { return height_; }
  // Whether the picture shown was drawn with fewer samples than a still one gets.
  bool IsDraft() const { return drawn_samples_ < samples_; }
  // Copies the picture into the window's framebuffer with its lower left corner at pixel (x, y)
  // (GL's rows, bottom up): one copy, where an ImGui image would be a blended textured quad.
  void Present(int x, int y) const;
  Image Read() const;  // the picture as shown (for PNG export)
  const GlStats& Stats() const { return renderer_.LastStats(); }

 private:
  void Allocate(int width, int height);
  void Release();

  GlRenderer renderer_;
  int samples_ = 4;        // of a still picture
  int drawn_samples_ = 4;  // of the picture shown
  int width_ = 0, height_ = 0;
  unsigned multisampled_ = 0, color_ = 0, depth_ = 0;  // framebuffer and its renderbuffers
  unsigned resolved_ = 0, texture_ = 0;                 // framebuffer and its texture
  unsigned draft_depth_ = 0;  // the resolved framebuffer's depth, for drafts drawn straight into it
};

}  // namespace og
