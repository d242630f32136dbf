// ImagePipeline: draws pixel images as textured quads, keeping each image's texture for as long
// as frames bring the same pixels back.
#pragma once
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "../frontend/frame_batches.h"
#include "frame_uniforms.h"
#include "og/render/gl_renderer.h"
#include "shader_program.h"
#include "stream_buffer.h"

namespace og::gl {

struct ImageVertex {
  float position[3];
  float texel[2];
  float layer;
  float offset;
  float opacity;
};

class ImagePipeline {
 public:
  ImagePipeline();
  ~ImagePipeline();
  ImagePipeline(const ImagePipeline&) = delete;
  ImagePipeline& operator=(const ImagePipeline&) = delete;

  // Uploads the quads, and the textures of images not seen in the previous frame; textures of
  // images that are gone are deleted.
  void Upload(const frontend::FrameBatches& batches);
  void DrawOpaque(const FrameUniforms& u, GlStats& stats);
  // Images [first, first + count) of the translucent ones, blended (premultiplied alpha).
  void DrawTranslucent(const FrameUniforms& u, std::size_t first, std::size_t count, GlStats& stats);
  // Textures uploaded by the last Upload (0 when every image was known already).
  int LastUploads() const { return uploads_; }

 private:
  struct Texture {
    GLuint id = 0;
    std::shared_ptr<const std::vector<std::uint8_t>> pixels;  // held, so the address stays unique
    std::uint64_t frame = 0;
  };
  GLuint TextureOf(const PixelImage& image);
  void Draw(const std::vector<GLuint>& textures, std::size_t vertex_base, std::size_t first, std::size_t count,
            const FrameUniforms& u, GlStats& stats);

  ShaderProgram program_;
  StreamBuffer buffer_;
  GLuint vao_ = 0;
  std::vector<ImageVertex> vertices_;
  std::vector<GLuint> opaque_textures_, translucent_textures_;
  std::unordered_map<const void*, Texture> textures_;
  std::vector<std::uint8_t> premultiplied_;
  std::uint64_t frame_ = 0;
  int uploads_ = 0;
};

}  // namespace og::gl
