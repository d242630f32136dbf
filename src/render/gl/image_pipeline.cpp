#include "image_pipeline.h"

#include <cstddef>
#include <string>

#include "shaders.h"

namespace og::gl {

namespace {

std::string Source(const char* body) { return std::string(shaders::kVersion) + shaders::kCommon + body; }

// Straight alpha → premultiplied (what blending and filtering of transparent pixels need).
void Premultiply(const std::vector<std::uint8_t>& in, std::vector<std::uint8_t>& out) {
  out.resize(in.size());
  for (std::size_t i = 0; i + 3 < in.size(); i += 4) {
    const unsigned a = in[i + 3];
    for (std::size_t k = 0; k < 3; ++k) out[i + k] = static_cast<std::uint8_t>((in[i + k] * a + 127) / 255);
    out[i + 3] = static_cast<std::uint8_t>(a);
  }
}

bool HasTranslucentPixels(const std::vector<std::uint8_t>& rgba) {
  std::uint8_t all = 255;
  for (std::size_t i = 3; i < rgba.size(); i += 4) all &= rgba[i];
  return all != 255;
}

void AddQuad(const frontend::ImageQuad& q, std::vector<ImageVertex>& out) {
  const PixelImage& m = *q.image;
  const auto corner = [&](Real x, Real y, float u, float v) {
    out.push_back({{static_cast<float>(x), static_cast<float>(y), 0.0f}, {u, v}, q.layer, q.offset, q.opacity});
  };
  // A strip; texel (0, 0) is the top left corner: x1, y2.
  corner(m.x1, m.y1, 0, 1);
  corner(m.x2, m.y1, 1, 1);
  corner(m.x1, m.y2, 0, 0);
  corner(m.x2, m.y2, 1, 0);
}

}  // namespace

ImagePipeline::ImagePipeline() : program_("image", Source(shaders::kImageVertex), Source(shaders::kImageFragment)) {
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  buffer_.Bind();
  using V = ImageVertex;
  SetAttributes({{0, 3, GL_FLOAT, offsetof(V, position)},
                 {1, 2, GL_FLOAT, offsetof(V, texel)},
                 {2, 1, GL_FLOAT, offsetof(V, layer)},
                 {3, 1, GL_FLOAT, offsetof(V, offset)},
                 {4, 1, GL_FLOAT, offsetof(V, opacity)}},
                sizeof(V), 0, 0);
  glBindVertexArray(0);
}

ImagePipeline::~ImagePipeline() {
  for (const auto& [key, texture] : textures_) glDeleteTextures(1, &texture.id);
  glDeleteVertexArrays(1, &vao_);
}

GLuint ImagePipeline::TextureOf(const PixelImage& image) {
  Texture& t = textures_[image.rgba.get()];
  t.frame = frame_;
  if (t.id != 0) return t.id;
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (image.width > max_size || image.height > max_size) return 0;  // not drawn (beyond 16384 on Mesa)
  t.pixels = image.rgba;
  glGenTextures(1, &t.id);
  glBindTexture(GL_TEXTURE_2D, t.id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  const std::vector<std::uint8_t>* data = image.rgba.get();
  if (HasTranslucentPixels(*data)) {
    Premultiply(*data, premultiplied_);
    data = &premultiplied_;
  }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, data->data());
  // Nearest when magnified (and at 1:1, where GL also magnifies), so a picture made for the output
  // size is exact pixel for pixel and an enlarged one shows its pixels, as the handbook's marked
  // pixels are; smooth from mipmaps when reduced.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenerateMipmap(GL_TEXTURE_2D);
  ++uploads_;
  return t.id;
}

void ImagePipeline::Upload(const frontend::FrameBatches& batches) {
  ++frame_;
  uploads_ = 0;
  vertices_.clear();
  opaque_textures_.clear();
  translucent_textures_.clear();
  for (const frontend::ImageQuad& q : batches.opaque_images) {
    AddQuad(q, vertices_);
    opaque_textures_.push_back(TextureOf(*q.image));
  }
  for (const frontend::ImageQuad& q : batches.translucent_images) {
    AddQuad(q, vertices_);
    translucent_textures_.push_back(TextureOf(*q.image));
  }
  // Textures of images this frame did not bring back are not needed any more.
  for (auto it = textures_.begin(); it != textures_.end();) {
    if (it->second.frame == frame_) {
      ++it;
      continue;
    }
    glDeleteTextures(1, &it->second.id);
    it = textures_.erase(it);
  }
  if (!vertices_.empty()) buffer_.Upload(vertices_);
}

void ImagePipeline::DrawOpaque(const FrameUniforms& u, GlStats& stats) {
  Draw(opaque_textures_, 0, 0, opaque_textures_.size(), u, stats);
}

void ImagePipeline::DrawTranslucent(const FrameUniforms& u, std::size_t first, std::size_t count, GlStats& stats) {
  // Premultiplied colours blend with ONE; the caller's blend function comes back afterwards.
  glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  Draw(translucent_textures_, opaque_textures_.size(), first, count, u, stats);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

// Quad k of `textures` starts at vertex 4 (vertex_base + k).
void ImagePipeline::Draw(const std::vector<GLuint>& textures, std::size_t vertex_base, std::size_t first,
                         std::size_t count, const FrameUniforms& u, GlStats& stats) {
  if (count == 0) return;
  u.ApplyTo(program_);
  glUniform1i(program_.Uniform("u_image"), 0);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(vao_);
  glEnable(GL_CLIP_DISTANCE0);  // the near plane, since the shader rewrites clip-space depth
  for (std::size_t k = first; k < first + count && k < textures.size(); ++k) {
    if (textures[k] == 0) continue;
    glBindTexture(GL_TEXTURE_2D, textures[k]);
    glDrawArrays(GL_TRIANGLE_STRIP, static_cast<GLint>(4 * (vertex_base + k)), 4);
    ++stats.draw_calls;
    stats.vertices += 4;
  }
  glDisable(GL_CLIP_DISTANCE0);
}

}  // namespace og::gl
