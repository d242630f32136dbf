// ShadowMap: the light's depth picture of the frame (an R32F texture of linear depths with a depth
// buffer of its own), drawn before the frame and read by the triangle shader.
#pragma once
#include <epoxy/gl.h>

namespace og::gl {

class ShadowMap {
 public:
  ShadowMap() = default;
  ~ShadowMap();
  ShadowMap(const ShadowMap&) = delete;
  ShadowMap& operator=(const ShadowMap&) = delete;

  // Makes the map's framebuffer current (size × size, cleared to depth 1, "nothing here"),
  // remembering the framebuffer and viewport it replaces; throws og::Error when GL refuses.
  void Begin(int size);
  // Puts the previous framebuffer and viewport back.
  void End() const;
  // Binds the map's texture to texture unit `unit` (and makes unit 0 active again).
  void Bind(int unit) const;

 private:
  void Release();

  int size_ = 0;
  GLuint texture_ = 0, depth_ = 0, fbo_ = 0;
  GLint previous_fbo_ = 0;
  GLint previous_viewport_[4] = {0, 0, 0, 0};
};

}  // namespace og::gl
