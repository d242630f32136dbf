// TranslucentDepth: the nearest depth of the frame's depth-tested translucent surfaces at every
// pixel's centre (a single-sample depth texture, 1 where none lies), drawn before the frame and
// read by the line shader, which draws the parts of 3D lines in front of those surfaces after them.
#pragma once
#include <epoxy/gl.h>

namespace og::gl {

class TranslucentDepth {
 public:
  TranslucentDepth() = default;
  ~TranslucentDepth();
  TranslucentDepth(const TranslucentDepth&) = delete;
  TranslucentDepth& operator=(const TranslucentDepth&) = delete;

  // Makes the texture's framebuffer current (width × height, cleared to depth 1, depth test
  // GL_LESS with depth writes), remembering the framebuffer and viewport it replaces; throws
  // og::Error when GL refuses.
  void Begin(int width, int height);
  // Puts the previous framebuffer and viewport back.
  void End() const;
  // Binds the texture to texture unit `unit` (and makes unit 0 active again).
  void Bind(int unit) const;

 private:
  void Release();

  int width_ = 0, height_ = 0;
  GLuint texture_ = 0, fbo_ = 0;
  GLint previous_fbo_ = 0;
  GLint previous_viewport_[4] = {0, 0, 0, 0};
};

}  // namespace og::gl
