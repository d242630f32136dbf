// ParamSurface: shading with a colour a vertex — by curvature (with a legend) or by a picture.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo2d/texture_map.h"
#include "og/geo3d/param_surface.h"
#include "grid_mesh.h"

namespace og {

namespace {

Color Mix(const Color& a, const Color& b, Real t) {
  const float s = static_cast<float>(t);
  return Color(a.r + s * (b.r - a.r), a.g + s * (b.g - a.g), a.b + s * (b.b - a.b));
}

// t in [0, 1] through the map's colours (the diverging map after Moreland's cool–warm; the other
// after matplotlib's viridis, by five of its colours).
Color MapColor(ColorMap map, Real t) {
  if (!std::isfinite(t)) return Color(0.6f, 0.6f, 0.6f);
  t = std::clamp(t, Real(0), Real(1));
  static const Color diverging[3] = {Color(0.23f, 0.30f, 0.75f), Color(0.95f, 0.95f, 0.95f), Color(0.71f, 0.02f, 0.15f)};
  static const Color viridis[5] = {Color(0.267f, 0.005f, 0.329f), Color(0.231f, 0.322f, 0.545f),
                                   Color(0.129f, 0.569f, 0.549f), Color(0.369f, 0.788f, 0.384f),
                                   Color(0.993f, 0.906f, 0.144f)};
  const Color* colors = map == ColorMap::Viridis ? viridis : diverging;
  const int n = map == ColorMap::Viridis ? 5 : 3;
  const Real x = t * (n - 1);
  const int i = std::min(static_cast<int>(x), n - 2);
  return Mix(colors[i], colors[i + 1], x - i);
}

std::string Number(Real x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", std::fabs(x) < 1e-12 ? 0.0 : x);
  return text;
}

// A colour bar with numbers at the right of the image, drawn on top in the plane through the
// target normal to the view (inside the image for aspect ratios from 4:3 on).
void Legend(ColorMap map, Real lo, Real hi, const std::string& title) {
  Frame& frame = CurrentFrame();
  if (frame.view.Is2d()) return;
  const Camera& camera = frame.view.camera;
  V3d right, top, forward;
  camera.Basis(right, top, forward);
  const Real h = camera.HalfHeightAtTarget();
  auto at = [&](Real x, Real y) { return camera.target + (x * h) * right + (y * h) * top; };
  constexpr int kBands = 48;
  Style style{Black, 1};
  style.zbuffer = false;
  for (int k = 0; k < kBands; ++k) {
    const Real y0 = -0.6 + 1.2 * k / kBands, y1 = -0.6 + 1.2 * (k + 1) / kBands;
    style.color = MapColor(map, (k + 0.5) / kBands);
    frame.AddPolygon({at(1.18, y0), at(1.26, y0), at(1.26, y1), at(1.18, y1)}, style);
  }
  style.color = Black;
  frame.AddPolyline({at(1.18, -0.6), at(1.26, -0.6), at(1.26, 0.6), at(1.18, 0.6)}, true, style);
  for (int k = 0; k <= 4; ++k) {
    const Real y = -0.6 + 0.3 * k;
    frame.AddText(at(1.15, y - 0.015), Number(lo + (hi - lo) * k / 4), 16, TextAlign::Right, style);
    frame.AddSegment(at(1.16, y), at(1.18, y), style);
  }
  frame.AddText(at(1.22, 0.66), title, 18, TextAlign::Center, style);
}

}  // namespace

void ParamSurface::ShadeColored(const std::vector<Color>& colors, int m1, int m2, ShadeMode mode, Reflection reflection) {
  Mesh mesh;
  mesh.reflecting = reflection == REFLECTING;
  mesh.style = Style{color_.none ? White : color_, 0};
  std::vector<Real> us(static_cast<std::size_t>(m1)), vs(static_cast<std::size_t>(m2));
  for (int i = 0; i < m1; ++i) us[static_cast<std::size_t>(i)] = u1 + (u2 - u1) * i / (m1 - 1);
  for (int j = 0; j < m2; ++j) vs[static_cast<std::size_t>(j)] = v1 + (v2 - v1) * j / (m2 - 1);
  const auto count = static_cast<std::size_t>(m1) * static_cast<std::size_t>(m2);
  mesh.vertices.resize(count);
  if (mode == SMOOTH) mesh.normals.resize(count);
  GridPoints(us, vs, mesh.vertices.data(), mode == SMOOTH ? mesh.normals.data() : nullptr);
  for (P3d& p : mesh.vertices) p = Place(p);
  for (V3d& n : mesh.normals) n = PlaceNormal(n);
  mesh.colors = colors;
  TriangulateGrid(mesh, m1, m2);
  CurrentFrame().items.push_back(std::move(mesh));
}

void ParamSurface::ShadeByCurvature(CurvatureKind kind, ColorMap map, Real limit, ShadeMode mode, bool legend) {
  const std::vector<Real> values = CurvatureGrid(kind);
  Real lo = std::numeric_limits<Real>::infinity(), hi = -lo;
  for (const Real x : values)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  if (!(lo <= hi)) lo = hi = 0;
  if (limit > 0) {
    lo = -limit;
    hi = limit;
  } else if (map == ColorMap::BlueWhiteRed) {
    hi = std::max(std::fabs(lo), std::fabs(hi));  // zero stays white
    lo = -hi;
  }
  const Real span = hi - lo > 0 ? hi - lo : 1;
  std::vector<Color> colors(values.size());
  for (std::size_t k = 0; k < values.size(); ++k) colors[k] = MapColor(map, (values[k] - lo) / span);
  ShadeColored(colors, n1_, n2_, mode, NOT_REFLECTING);
  if (legend) Legend(map, lo, hi, kind == CurvatureKind::Gaussian ? "K" : "H");
}

void ParamSurface::ShadeWithTexture(const TextureMap& texture, ShadeMode mode, Reflection reflection, Real repeat_u,
                                    Real repeat_v) {
  if (!texture.IsDefined()) throw Error(Name() + "::ShadeWithTexture: the texture has no picture (Def or load it first)");
  if (!(repeat_u > 0) || !(repeat_v > 0) || !std::isfinite(repeat_u) || !std::isfinite(repeat_v))
    throw Error(Name() + "::ShadeWithTexture: the repetitions must be positive");
  const int w = texture.Width(), h = texture.Height();
  // One vertex a texel (at most 512 a side, at least the shading grid), colours bilinear.
  const int m1 = std::clamp(static_cast<int>(std::ceil(w * repeat_u)) + 1, n1_, 513);
  const int m2 = std::clamp(static_cast<int>(std::ceil(h * repeat_v)) + 1, n2_, 513);
  const auto& rgba = *texture.Pixels();
  auto texel = [&](int x, int y, int c) {
    x = ((x % w) + w) % w;
    y = ((y % h) + h) % h;
    return rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 4 +
                static_cast<std::size_t>(c)] / 255.0f;
  };
  std::vector<Color> colors(static_cast<std::size_t>(m1) * static_cast<std::size_t>(m2));
  for (int i = 0; i < m1; ++i)
    for (int j = 0; j < m2; ++j) {
      // Texel centres at half-integers; column 0 at u1, the top row at v2.
      // (clamped to the outer texel centres at the borders, wrapped between repetitions)
      const Real x = std::clamp(repeat_u * w * i / (m1 - 1) - 0.5, Real(0), repeat_u * w - 1);
      const Real y = std::clamp(repeat_v * h * (m2 - 1 - j) / (m2 - 1) - 0.5, Real(0), repeat_v * h - 1);
      const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
      const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
      float c[3];
      for (int k = 0; k < 3; ++k)
        c[k] = (1 - fy) * ((1 - fx) * texel(x0, y0, k) + fx * texel(x0 + 1, y0, k)) +
               fy * ((1 - fx) * texel(x0, y0 + 1, k) + fx * texel(x0 + 1, y0 + 1, k));
      colors[static_cast<std::size_t>(i * m2 + j)] = Color(c[0], c[1], c[2]);
    }
  ShadeColored(colors, m1, m2, mode, reflection);
}

}  // namespace og
