/// CpuRenderer: draws a Frame into an Image without OpenGL. It takes the same batches as GlRenderer
/// (FrameBatcher) and rasterises them with the rules of the GL pipelines: 4 samples a pixel at the
/// standard positions, the shaders' colours and coverage evaluated at pixel centres, a depth value
/// and colour per sample, the same depth tests, blending and drawing order. Pictures agree with
/// HeadlessGl's to a grey level or two at edges; starting it costs nothing, where an OpenGL context
/// on Mesa's llvmpipe costs a quarter of a second, so single pictures are made much faster.
#pragma once
#include <memory>

#include "og/draw/frame.h"
#include "og/render/image.h"

namespace og {

class CpuRenderer {
 public:
  explicit CpuRenderer(int samples = 4);  // 1 or 4 samples a pixel
  ~CpuRenderer();
  CpuRenderer(const CpuRenderer&) = delete;
  CpuRenderer& operator=(const CpuRenderer&) = delete;

  // Throws og::Error for a size outside 1..16384.
  Image Render(const Frame& frame, int width, int height);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace og
