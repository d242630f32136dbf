#include "image_stage.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace og::cpu {

namespace {

using Texture = ImageStage::Texture;

// Level 0 only: the image's own pixels, or a premultiplied copy where it has transparency.
ImageStage::Texture MakeTexture(const PixelImage& image) {
  Texture t;
  t.source = image.rgba;
  t.levels.emplace_back();  // empty: level 0 is the source
  if (!image.IsOpaque()) {  // straight alpha → premultiplied, as the GL pipeline uploads it
    std::vector<std::uint8_t> base = *image.rgba;
    for (std::size_t i = 0; i + 3 < base.size(); i += 4)
      for (std::size_t k = 0; k < 3; ++k) base[i + k] = static_cast<std::uint8_t>((base[i + k] * base[i + 3] + 127u) / 255u);
    t.levels[0] = std::move(base);
  }
  t.widths.push_back(image.width);
  t.heights.push_back(image.height);
  return t;
}

const std::uint8_t* LevelData(const Texture& t, int level) {
  return level == 0 && t.levels[0].empty() ? t.source->data() : t.levels[static_cast<std::size_t>(level)].data();
}

// Each level the 2 × 2 box average of the one before, down to 1 × 1 (glGenerateMipmap); made
// the first time a reduced image needs them.
void MakeMipmaps(Texture& t) {
  while (t.widths.back() > 1 || t.heights.back() > 1) {
    const int w = t.widths.back(), h = t.heights.back();
    const int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
    const std::uint8_t* in = LevelData(t, static_cast<int>(t.levels.size()) - 1);
    std::vector<std::uint8_t> out(static_cast<std::size_t>(nw) * nh * 4);
    for (int y = 0; y < nh; ++y)
      for (int x = 0; x < nw; ++x)
        for (int k = 0; k < 4; ++k) {
          unsigned sum = 0;
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) {
              const int sx = std::min(2 * x + dx, w - 1), sy = std::min(2 * y + dy, h - 1);
              sum += in[(static_cast<std::size_t>(sy) * w + sx) * 4 + k];
            }
          out[(static_cast<std::size_t>(y) * nw + x) * 4 + k] = static_cast<std::uint8_t>((sum + 2) / 4);
        }
    t.levels.push_back(std::move(out));
    t.widths.push_back(nw);
    t.heights.push_back(nh);
  }
}

void Fetch(const Texture& t, int level, int x, int y, float (&out)[4]) {
  const int w = t.widths[level], h = t.heights[level];
  x = std::clamp(x, 0, w - 1);
  y = std::clamp(y, 0, h - 1);
  const std::uint8_t* p = LevelData(t, level) + (static_cast<std::size_t>(y) * w + x) * 4;
  for (int k = 0; k < 4; ++k) out[k] = Unorm(p[k]);
}

void Bilinear(const Texture& t, int level, double s, double tt, float (&out)[4]) {
  const double u = s * t.widths[level] - 0.5, v = tt * t.heights[level] - 0.5;
  const double fu = std::floor(u), fv = std::floor(v);
  const auto au = static_cast<float>(u - fu), av = static_cast<float>(v - fv);
  const int x = static_cast<int>(fu), y = static_cast<int>(fv);
  float c00[4], c10[4], c01[4], c11[4];
  Fetch(t, level, x, y, c00);
  Fetch(t, level, x + 1, y, c10);
  Fetch(t, level, x, y + 1, c01);
  Fetch(t, level, x + 1, y + 1, c11);
  for (int k = 0; k < 4; ++k)
    out[k] = (c00[k] * (1 - au) + c10[k] * au) * (1 - av) + (c01[k] * (1 - au) + c11[k] * au) * av;
}

// texture() with GL_NEAREST magnification and GL_LINEAR_MIPMAP_LINEAR minification; `lod` is
// log2 of texels a pixel.
void Sample(const Texture& t, double s, double tt, double lod, float (&out)[4]) {
  if (!(lod > 0)) {
    const auto x = static_cast<int>(std::floor(s * t.widths[0])), y = static_cast<int>(std::floor(tt * t.heights[0]));
    Fetch(t, 0, x, y, out);
    return;
  }
  const int last = static_cast<int>(t.levels.size()) - 1;
  const double clamped = std::min(lod, static_cast<double>(last));
  const int lower = static_cast<int>(std::floor(clamped)), upper = std::min(lower + 1, last);
  const auto f = static_cast<float>(clamped - lower);
  float a[4], b[4];
  Bilinear(t, lower, s, tt, a);
  Bilinear(t, upper, s, tt, b);
  for (int k = 0; k < 4; ++k) out[k] = a[k] * (1 - f) + b[k] * f;
}

ClipVertex Corner(Real x, Real y, float s, float t, const frontend::ImageQuad& q, const frontend::Uniforms& u) {
  const V3d p(x, y, 0);
  const V3d world = p + static_cast<Real>(q.offset) * u.TowardEye(p);
  const Vec4 c = u.world_to_clip.Apply(P3d(world.x, world.y, world.z));
  ClipVertex v;
  v.c[0] = c.x;
  v.c[1] = c.y;
  v.c[2] = LayerClipZ(c.z, c.w, q.layer);
  v.c[3] = c.w;
  v.clip_distance = u.clip_near ? c.z + c.w : 1.0;
  v.attr[0] = s;
  v.attr[1] = t;
  return v;
}

// The texture and opacity of each quad, by the quad's flat value, and its level of detail where
// it is the same at every pixel (a quad drawn without perspective), NaN otherwise.
struct QuadLook {
  const Texture* texture;
  float opacity;
  double lod;
};

// log2 of texels a pixel of an image quad mapped affinely: corners c0 (texel 0, 1), c1 (1, 1) and
// c2 (0, 0) in pixels; NaN under perspective, where it changes from pixel to pixel.
double AffineLod(const ClipVertex& c0, const ClipVertex& c1, const ClipVertex& c2, const ClipVertex& c3,
                 const Texture& t, const frontend::Uniforms& u) {
  if (!(c0.c[3] == c1.c[3] && c1.c[3] == c2.c[3] && c2.c[3] == c3.c[3]) || !(c0.c[3] > 0))
    return std::numeric_limits<double>::quiet_NaN();
  const double sx = u.viewport[0] / 2 / c0.c[3], sy = u.viewport[1] / 2 / c0.c[3];
  // Pixels moved when s grows by 1 (e) and when t falls by 1 (f).
  const double ex = (c1.c[0] - c0.c[0]) * sx, ey = (c1.c[1] - c0.c[1]) * sy;
  const double fx = (c2.c[0] - c0.c[0]) * sx, fy = (c2.c[1] - c0.c[1]) * sy;
  const double det = ex * fy - ey * fx;
  if (!(std::fabs(det) > 0)) return std::numeric_limits<double>::quiet_NaN();
  // Inverse map: (s, −t) per pixel step in x and in y, scaled to texels.
  const double ds_dx = fy / det, dt_dx = -(-ey / det), ds_dy = -fx / det, dt_dy = -(ex / det);
  const double tw = t.widths[0], th = t.heights[0];
  const double rx = std::sqrt(ds_dx * ds_dx * tw * tw + dt_dx * dt_dx * th * th);
  const double ry = std::sqrt(ds_dy * ds_dy * tw * tw + dt_dy * dt_dy * th * th);
  return std::log2(std::max(rx, ry));
}

struct Shade {
  std::shared_ptr<const std::vector<QuadLook>> looks;

  bool operator()(int px, int py, const TriangleWeights& w, const float (&b)[3], float (&rgba)[4], unsigned&,
                  std::uint32_t index) const {
    const QuadLook& look = (*looks)[index];
    const Texture& texture = *look.texture;
    const float opacity = look.opacity;
    const double s = w.Attr(b, 0), t = w.Attr(b, 1);
    double lod = look.lod;
    if (std::isnan(lod)) {  // from the change of texel position to the next pixel right and up
      float bx[3], by[3];
      w.At(px + 1.5, py + 0.5, bx);
      w.At(px + 0.5, py + 1.5, by);
      const double tw = texture.widths[0], th = texture.heights[0];
      const double dx = std::hypot((w.Attr(bx, 0) - s) * tw, (w.Attr(bx, 1) - t) * th);
      const double dy = std::hypot((w.Attr(by, 0) - s) * tw, (w.Attr(by, 1) - t) * th);
      lod = std::log2(std::max(dx, dy));
    }
    Sample(texture, s, t, lod, rgba);
    for (float& c : rgba) c *= opacity;  // premultiplied
    return rgba[3] > 0;  // transparent pixels leave the depth alone, too
  }
};

}  // namespace

void ImageStage::Prepare(const frontend::FrameBatches& batches) {
  ++frame_;
  for (const auto* list : {&batches.opaque_images, &batches.translucent_images})
    for (const frontend::ImageQuad& q : *list) {
      auto found = textures_.find(q.image->rgba.get());
      if (found == textures_.end()) found = textures_.emplace(q.image->rgba.get(), MakeTexture(*q.image)).first;
      found->second.frame = frame_;
    }
  std::erase_if(textures_, [&](const auto& entry) { return entry.second.frame != frame_; });
}

std::unique_ptr<DrawCommand> ImageStage::Prepare(const std::vector<frontend::ImageQuad>& quads, std::size_t first,
                                                 std::size_t count, const frontend::Uniforms& u, const BandLayout& layout,
                                                 const MergeState& state) {
  auto geometry = std::make_shared<Geometry>(layout, 2);
  auto looks = std::make_shared<std::vector<QuadLook>>();
  for (std::size_t i = first; i < first + count && i < quads.size(); ++i) {
    const frontend::ImageQuad& q = quads[i];
    const auto found = textures_.find(q.image->rgba.get());
    if (found == textures_.end()) continue;
    Texture& texture = found->second;
    const PixelImage& m = *q.image;
    // Texel (0, 0) is the top left corner: x1, y2.
    const ClipVertex c0 = Corner(m.x1, m.y1, 0, 1, q, u), c1 = Corner(m.x2, m.y1, 1, 1, q, u);
    const ClipVertex c2 = Corner(m.x1, m.y2, 0, 0, q, u), c3 = Corner(m.x2, m.y2, 1, 0, q, u);
    const double lod = AffineLod(c0, c1, c2, c3, texture, u);
    if (!(lod <= 0) && texture.levels.size() == 1) MakeMipmaps(texture);  // reduced, or perspective
    const auto index = static_cast<std::uint32_t>(looks->size());
    looks->push_back({&texture, q.opacity, lod});
    geometry->Add(Clip(c0, c1, c2, u.clip_near), index);
    geometry->Add(Clip(c2, c1, c3, u.clip_near), index);
  }
  return MakeCommand(std::move(geometry), Shade{std::move(looks)}, state);
}

}  // namespace og::cpu
