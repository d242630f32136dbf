// TextureTarget: what the framebuffers drawn before the frame and read as textures (the shadow
// map, the translucent surfaces' depth) share: the framebuffer and viewport they replace and put
// back, the check that GL took their attachments, and binding their texture for the shaders.
#pragma once
#include <epoxy/gl.h>

namespace og::gl {

class TextureTarget {
 public:
  TextureTarget(const TextureTarget&) = delete;
  TextureTarget& operator=(const TextureTarget&) = delete;

  // Puts the framebuffer and viewport back that the last Begin replaced.
  void End() const;
  // Binds the texture to texture unit `unit` (and makes unit 0 active again).
  void Bind(int unit) const;

 protected:
  TextureTarget() = default;
  ~TextureTarget();

  // Remembers the current framebuffer and viewport for End.
  void Remember();
  // Whether the objects are made for width × height (none are after Release).
  bool Made(int width, int height) const { return width == width_ && height == height_; }
  // After the attachments are made into fbo_: throws og::Error naming `what` when GL refuses them
  // (the objects released, the remembered framebuffer current again), else records the size.
  void CheckComplete(const char* what, int width, int height);
  // Makes fbo_ current with a viewport of its size.
  void Use() const;
  void Release();

  GLuint texture_ = 0, depth_ = 0, fbo_ = 0;

 private:
  int width_ = 0, height_ = 0;
  GLint previous_fbo_ = 0;
  GLint previous_viewport_[4] = {0, 0, 0, 0};
};

}  // namespace og::gl
