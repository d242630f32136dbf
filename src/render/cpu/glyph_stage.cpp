#include "glyph_stage.h"

#include <algorithm>
#include <cmath>

namespace og::cpu {

namespace {

// GL_LINEAR with GL_CLAMP_TO_EDGE on the 8-bit atlas, at a position in texels.
float Bilinear(const frontend::GlyphAtlas& atlas, double tx, double ty) {
  const double u = tx - 0.5, v = ty - 0.5;
  const double fu = std::floor(u), fv = std::floor(v);
  const auto au = static_cast<float>(u - fu), av = static_cast<float>(v - fv);
  const int w = atlas.Width(), h = atlas.Height();
  const auto texel = [&](int x, int y) {
    x = std::clamp(x, 0, w - 1);
    y = std::clamp(y, 0, h - 1);
    return Unorm(atlas.Pixels()[static_cast<std::size_t>(y) * w + x]);
  };
  const int x0 = static_cast<int>(fu), y0 = static_cast<int>(fv);
  const float top = texel(x0, y0) * (1 - au) + texel(x0 + 1, y0) * au;
  const float bottom = texel(x0, y0 + 1) * (1 - au) + texel(x0 + 1, y0 + 1) * au;
  return top * (1 - av) + bottom * av;
}

ClipVertex Transform(const frontend::GlyphVertex& g, const frontend::Uniforms& u) {
  ClipVertex v;
  v.c[0] = g.pixel[0] / u.viewport[0] * 2 - 1;
  v.c[1] = 1 - g.pixel[1] / u.viewport[1] * 2;
  v.c[2] = g.depth;
  v.c[3] = 1;
  v.attr[0] = g.texel[0];
  v.attr[1] = g.texel[1];
  for (int k = 0; k < 4; ++k) v.attr[2 + k] = Unorm(g.color[k]);
  return v;
}

struct Shade {
  const frontend::GlyphAtlas& atlas;

  bool operator()(int, int, const TriangleWeights& w, const float (&b)[3], float (&rgba)[4], unsigned&,
                  std::uint32_t) const {
    const float coverage = Bilinear(atlas, w.Attr(b, 0), w.Attr(b, 1));
    if (coverage <= 0) return false;
    for (int k = 0; k < 4; ++k) rgba[k] = w.Attr(b, 2 + k);
    rgba[3] *= coverage;
    return true;
  }
};

}  // namespace

std::unique_ptr<DrawCommand> GlyphStage::Prepare(const std::vector<frontend::GlyphVertex>& vertices, std::size_t first,
                                                 std::size_t count, const frontend::GlyphAtlas& atlas, const frontend::Uniforms& u,
                                                 const BandLayout& layout, const MergeState& state) {
  auto geometry = std::make_shared<Geometry>(layout, 6);
  geometry->Reserve(count / 3);
  for (std::size_t i = first; i + 2 < first + count && i + 2 < vertices.size(); i += 3)
    geometry->Add(Clip(Transform(vertices[i], u), Transform(vertices[i + 1], u), Transform(vertices[i + 2], u), false), 0);
  return MakeCommand(std::move(geometry), Shade{atlas}, state);
}

}  // namespace og::cpu
