#include "sample_buffer.h"

#include <algorithm>
#include <cmath>

namespace og::cpu {

namespace {

// GL's conversion of a colour in [0, 1] to an 8-bit channel.
std::uint8_t ToUnorm(float c) {
  const float clamped = c > 0 ? (c < 1 ? c : 1) : 0;  // NaN becomes 0
  return static_cast<std::uint8_t>(clamped * 255.0f + 0.5f);
}

bool Passes(float incoming, float stored, DepthFunc func) {
  return func == DepthFunc::Less ? incoming < stored : incoming <= stored;
}

}  // namespace

const SamplePattern& PatternFor(int samples) {
  static const SamplePattern one{1, {128}, {128}};
  // Mesa's (and Direct3D's) standard pattern for 4 samples.
  static const SamplePattern four{4, {96, 224, 32, 160}, {32, 96, 160, 224}};
  return samples >= 4 ? four : one;
}

SampleBuffer::SampleBuffer(int width, int rows, int samples)
    : width_(width),
      rows_(rows),
      pattern_(PatternFor(samples)),
      sample_count_(static_cast<std::size_t>(width) * rows * pattern_.count),
      color_(new std::uint8_t[sample_count_ * 4]),
      depth_(new float[sample_count_]) {}

void SampleBuffer::Begin(int y0, int rows, const Color& color, float depth) {
  y0_ = y0;
  band_rows_ = std::min(rows, rows_);
  const std::size_t used = static_cast<std::size_t>(width_) * band_rows_ * pattern_.count;
  const std::uint8_t c[4] = {ToUnorm(color.r), ToUnorm(color.g), ToUnorm(color.b), ToUnorm(color.a)};
  for (std::size_t i = 0; i < used; ++i) std::copy(c, c + 4, &color_[i * 4]);
  std::fill(depth_.get(), depth_.get() + used, depth);
  translucent_noted_ = false;
}

void SampleBuffer::NoteTranslucentDepth(int x, int y, float depth) {
  const std::size_t pixels = static_cast<std::size_t>(width_) * rows_;
  if (!translucent_noted_) {
    if (!translucent_depth_) translucent_depth_.reset(new float[pixels]);
    std::fill(translucent_depth_.get(), translucent_depth_.get() + pixels, 1.0f);
    translucent_noted_ = true;
  }
  float& nearest = translucent_depth_[static_cast<std::size_t>(y - y0_) * width_ + x];
  nearest = std::min(nearest, depth);
}

void SampleBuffer::Merge(int x, int y, unsigned mask, const float (&depth)[4], const float (&rgba)[4],
                         const MergeState& state) {
  const std::size_t first = (static_cast<std::size_t>(y - y0_) * width_ + x) * pattern_.count;
  // Without blending every passing sample gets the same bytes.
  const std::uint8_t plain[3] = {ToUnorm(rgba[0]), ToUnorm(rgba[1]), ToUnorm(rgba[2])};
  const float source[3] = {state.blend == Blend::Alpha ? rgba[0] * rgba[3] : rgba[0],
                           state.blend == Blend::Alpha ? rgba[1] * rgba[3] : rgba[1],
                           state.blend == Blend::Alpha ? rgba[2] * rgba[3] : rgba[2]};
  const float keep = (1.0f - rgba[3]) / 255.0f;
  for (int s = 0; s < pattern_.count; ++s) {
    if (!(mask & (1u << s))) continue;
    float& stored = depth_[first + s];
    if (!Passes(depth[s], stored, state.depth_func)) continue;
    if (state.depth_write) stored = depth[s];
    if (state.blend == Blend::DepthOnly || state.blend == Blend::NearestTranslucent) continue;
    std::uint8_t* out = &color_[(first + s) * 4];
    if (state.blend == Blend::None) {
      std::copy(plain, plain + 3, out);
      continue;
    }
    for (int k = 0; k < 3; ++k) out[k] = ToUnorm(source[k] + static_cast<float>(out[k]) * keep);
  }
}

unsigned SampleBuffer::DepthPasses(int x, int y, unsigned mask, const float (&depth)[4], DepthFunc func) const {
  const std::size_t first = (static_cast<std::size_t>(y - y0_) * width_ + x) * pattern_.count;
  for (int s = 0; s < pattern_.count; ++s)
    if ((mask & (1u << s)) && !Passes(depth[s], depth_[first + s], func)) mask &= ~(1u << s);
  return mask;
}

void SampleBuffer::Resolve(Image& image) const {
  const int n = pattern_.count;
  for (int row = 0; row < band_rows_; ++row) {
    const std::uint8_t* in = &color_[static_cast<std::size_t>(row) * width_ * n * 4];
    std::uint8_t* out = &image.rgba[static_cast<std::size_t>(image.height - 1 - (y0_ + row)) * width_ * 4];
    for (int x = 0; x < width_; ++x, in += n * 4, out += 4)
      for (int k = 0; k < 4; ++k) {
        int sum = 0;
        for (int s = 0; s < n; ++s) sum += in[s * 4 + k];
        out[k] = static_cast<std::uint8_t>((sum + n / 2) / n);
      }
  }
}

}  // namespace og::cpu
