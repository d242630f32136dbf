#include "og/geo2d/texture_map.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo2d/poly2d.h"

namespace og {

TextureMap& TextureMap::Def(int width, int height, std::vector<std::uint8_t> rgba) {
  if (width < 1 || height < 1 || rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4)
    throw Error("TextureMap::Def: " + std::to_string(rgba.size()) + " bytes are not " + std::to_string(width) + " × " +
                std::to_string(height) + " RGBA pixels");
  width_ = width;
  height_ = height;
  pixels_ = std::make_shared<const std::vector<std::uint8_t>>(std::move(rgba));
  return *this;
}

// The picture stretched over the rectangle; the frame's pixel images are axis-parallel, so the
// polygon must be an axis-parallel rectangle (as the handbook's translated Rect2d objects are).
void Poly2d::ShadeWithTexture(const TextureMap& map, Real opacity) const {
  if (!map.IsDefined()) throw Error("Poly2d::ShadeWithTexture: the texture map has no picture (Def or LoadFromBitmapFile)");
  if (points_.size() != 4) throw Error("Poly2d::ShadeWithTexture: only a rectangle (4 vertices) can be textured");
  Real x1 = points_[0].x, x2 = x1, y1 = points_[0].y, y2 = y1;
  for (const P2d& p : points_) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw Error("Poly2d::ShadeWithTexture: a vertex is not finite");
    x1 = std::min(x1, p.x);
    x2 = std::max(x2, p.x);
    y1 = std::min(y1, p.y);
    y2 = std::max(y2, p.y);
  }
  const Real tol = 1e-9 * std::max({1.0, x2 - x1, y2 - y1});
  for (const P2d& p : points_)
    if ((std::fabs(p.x - x1) > tol && std::fabs(p.x - x2) > tol) || (std::fabs(p.y - y1) > tol && std::fabs(p.y - y2) > tol))
      throw Error("Poly2d::ShadeWithTexture: the rectangle must be parallel to the axes");
  if (!(x2 > x1) || !(y2 > y1)) throw Error("Poly2d::ShadeWithTexture: the rectangle has no area");
  Style style;
  style.color = Color{1, 1, 1, static_cast<float>(std::clamp(opacity, 0.0, 1.0))};
  CurrentFrame().AddImage(map.Width(), map.Height(), map.Pixels(), x1, x2, y1, y2, style);
}

}  // namespace og
