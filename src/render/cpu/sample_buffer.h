// SampleBuffer: the multisampled colour and depth of one band of rows of a CPU-drawn picture, in
// GL's window coordinates (row 0 at the bottom), and the per-sample depth test and blending of
// the GL state.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>

#include "og/core/color.h"
#include "og/render/image.h"

namespace og::cpu {

enum class DepthFunc { Less, LessEqual };
// None: the colour replaces; Alpha: GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA; Premultiplied: GL_ONE,
// GL_ONE_MINUS_SRC_ALPHA; DepthOnly: no colour is written (glColorMask all false), only the depth.
// Alpha is never written, as GlRenderer masks it. NearestTranslucent: neither colour nor depth,
// the fragment's depth at the pixel's centre, where it covers that, into the nearest translucent
// depth (GlRenderer's TranslucentDepth, a single-sample depth pass).
enum class Blend { None, Alpha, Premultiplied, DepthOnly, NearestTranslucent };

// Which fragments of opaque lines in space are drawn, by their depth at the pixel's centre
// against the nearest translucent depth (the line shader's u_translucent_split): Behind also
// where no translucent surface lies.
enum class TranslucentSplit { All, Behind, InFront };

struct MergeState {
  DepthFunc depth_func = DepthFunc::LessEqual;
  bool depth_write = true;
  Blend blend = Blend::None;
  float polygon_offset = 0;  // glPolygonOffset( factor, 0 ) for triangles: factor × the depth slope
  TranslucentSplit translucent_split = TranslucentSplit::All;
};

// Sample positions inside a pixel (x right, y up), in 1/256 pixel: the standard 4× pattern.
struct SamplePattern {
  int count;
  int x[4], y[4];
};
const SamplePattern& PatternFor(int samples);  // 1 or 4

class SampleBuffer {
 public:
  // Room for `rows` rows of `width` pixels.
  SampleBuffer(int width, int rows, int samples);

  int Width() const { return width_; }
  const SamplePattern& Pattern() const { return pattern_; }

  // Starts the band of window rows [y0, y0 + rows) (fewer at the top of the picture).
  void Begin(int y0, int rows, const Color& color, float depth);
  // Merges one fragment colour (r, g, b, a in [0, 1]) into the samples of pixel (x, y) in `mask`
  // whose depth (one a sample) passes the test.
  void Merge(int x, int y, unsigned mask, const float (&depth)[4], const float (&rgba)[4], const MergeState& state);
  // The samples of `mask` whose depth passes the test now: GL's early depth test, which spares
  // the fragment shader for hidden pixels (Merge tests again, as blending may follow).
  unsigned DepthPasses(int x, int y, unsigned mask, const float (&depth)[4], DepthFunc func) const;
  // The nearest translucent depth of pixel (x, y), 1 where none was noted since Begin.
  void NoteTranslucentDepth(int x, int y, float depth);
  float TranslucentDepth(int x, int y) const {
    return translucent_noted_ ? translucent_depth_[static_cast<std::size_t>(y - y0_) * width_ + x] : 1.0f;
  }
  // Whether a fragment at `depth` (the pixel's centre) is drawn in `split`.
  bool InSplit(int x, int y, float depth, TranslucentSplit split) const {
    if (split == TranslucentSplit::All) return true;
    const float nearest = TranslucentDepth(x, y);
    return (nearest < 1 && depth <= nearest) == (split == TranslucentSplit::InFront);
  }
  // Box-filters the band into its rows of `image` (top row first).
  void Resolve(Image& image) const;

 private:
  int width_, rows_, y0_ = 0, band_rows_ = 0;
  const SamplePattern& pattern_;
  // Left uninitialised until Clear: zeroing first would touch megabytes twice.
  std::size_t sample_count_;
  std::unique_ptr<std::uint8_t[]> color_;  // 4 bytes a sample, samples of a pixel together
  std::unique_ptr<float[]> depth_;
  // One a pixel, allocated and cleared on the first note of a band: most frames have none.
  bool translucent_noted_ = false;
  std::unique_ptr<float[]> translucent_depth_;
};

}  // namespace og::cpu
