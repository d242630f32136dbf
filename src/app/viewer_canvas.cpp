#include "viewer_canvas.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "og/core/error.h"

namespace og {

ViewerCanvas::ViewerCanvas() {
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(max_samples, 1, 4);
}

ViewerCanvas::~ViewerCanvas() { Release(); }

void ViewerCanvas::Release() {
  glDeleteFramebuffers(1, &multisampled_);
  glDeleteRenderbuffers(1, &color_);
  glDeleteRenderbuffers(1, &depth_);
  glDeleteFramebuffers(1, &resolved_);
  glDeleteTextures(1, &texture_);
  glDeleteRenderbuffers(1, &draft_depth_);
  multisampled_ = color_ = depth_ = resolved_ = texture_ = draft_depth_ = 0;
  width_ = height_ = 0;
}

void ViewerCanvas::Allocate(int width, int height) {
  Release();
  glGenRenderbuffers(1, &color_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &multisampled_);
  glBindFramebuffer(GL_FRAMEBUFFER, multisampled_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const bool multisampled_ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;

  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  // Shown pixel for pixel: no filtering may blur it.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenRenderbuffers(1, &draft_depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, draft_depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &resolved_);
  glBindFramebuffer(GL_FRAMEBUFFER, resolved_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, draft_depth_);
  const bool resolved_ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!multisampled_ok || !resolved_ok) {
    Release();
    throw Error("viewer: cannot make a " + std::to_string(width) + "x" + std::to_string(height) + " drawing area");
  }
  width_ = width;
  height_ = height;
}

void ViewerCanvas::Render(const Frame& frame, int width, int height, Quality quality) {
  if (width <= 0 || height <= 0) return;
  if (width != width_ || height != height_) Allocate(width, height);
  if (quality == Quality::Draft && samples_ > 1) {  // no resolve: one sample a pixel already
    glBindFramebuffer(GL_FRAMEBUFFER, resolved_);
    renderer_.Draw(frame, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    drawn_samples_ = 1;
    return;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, multisampled_);
  renderer_.Draw(frame, width, height);
  drawn_samples_ = samples_;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, multisampled_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void ViewerCanvas::Present(int x, int y) const {
  if (width_ == 0) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_, height_, x, y, x + width_, y + height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image ViewerCanvas::Read() const {
  Image image(width_, height_);
  if (width_ == 0) return image;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> rows(image.rgba.size());
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  const std::size_t stride = static_cast<std::size_t>(width_) * 4;
  for (int y = 0; y < height_; ++y)  // OpenGL's rows go bottom up, the Image's top down
    std::memcpy(&image.rgba[y * stride], &rows[(height_ - 1 - y) * stride], stride);
  return image;
}

}  // namespace og
