#include "texture_target.h"

#include <string>

#include "og/core/error.h"

namespace og::gl {

TextureTarget::~TextureTarget() { Release(); }

void TextureTarget::Release() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &depth_);
  glDeleteTextures(1, &texture_);
  fbo_ = depth_ = texture_ = 0;
  width_ = height_ = 0;
}

void TextureTarget::Remember() {
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_fbo_);
  glGetIntegerv(GL_VIEWPORT, previous_viewport_);
}

void TextureTarget::CheckComplete(const char* what, int width, int height) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    Release();
    glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous_fbo_));
    throw Error(std::string("GlRenderer: ") + what + " is incomplete (status " + std::to_string(status) + ")");
  }
  width_ = width;
  height_ = height;
}

void TextureTarget::Use() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

void TextureTarget::End() const {
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous_fbo_));
  glViewport(previous_viewport_[0], previous_viewport_[1], previous_viewport_[2], previous_viewport_[3]);
}

void TextureTarget::Bind(int unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace og::gl
