#include "og/projective/collineation2d.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "homogeneous.h"
#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo2d/texture_map.h"

namespace og {

using projective::H3;
using projective::M3;

namespace {

// Whether three of four points are collinear (relative to their spread).
bool ThreeCollinear(const P2d p[4]) {
  Real size = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) size = std::max(size, p[i].Distance(p[j]));
  if (!(size > 0)) return true;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      for (int k = j + 1; k < 4; ++k)
        if (std::fabs(Cross(p[j] - p[i], p[k] - p[i])) <= 1e-10 * size * size) return true;
  return false;
}

// The matrix taking the standard frame (1:0:0), (0:1:0), (0:0:1), (1:1:1) to the four points.
M3 FrameMatrix(const P2d p[4]) {
  const H3 a = projective::Hom(p[0]), b = projective::Hom(p[1]), c = projective::Hom(p[2]), d = projective::Hom(p[3]);
  const M3 abc = projective::FromColumns(a, b, c);
  const Real det = projective::Determinant(abc);
  const H3 lambda = projective::Apply(projective::Adjugate(abc), d);  // det · (λ, μ, ν)
  const auto scaled = [&](const H3& v, Real f) { return H3{v[0] * f / det, v[1] * f / det, v[2] * f / det}; };
  return projective::FromColumns(scaled(a, lambda[0]), scaled(b, lambda[1]), scaled(c, lambda[2]));
}

bool AllFinite(const P2d p[4]) {
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(p[i].x) || !std::isfinite(p[i].y)) return false;
  return true;
}

}  // namespace

Collineation2d& Collineation2d::Def(const P2d P[4], const P2d Q[4]) {
  if (!AllFinite(P) || !AllFinite(Q)) throw Error("Collineation2d::Def: a point is not finite");
  if (ThreeCollinear(P)) throw Error("Collineation2d::Def: three of the four points P are collinear (or two coincide); four pairs in general position are needed");
  if (ThreeCollinear(Q)) throw Error("Collineation2d::Def: three of the four image points Q are collinear (or two coincide); four pairs in general position are needed");
  m_ = projective::Normalized(projective::Multiply(FrameMatrix(Q), projective::Adjugate(FrameMatrix(P))));
  return *this;
}

Collineation2d& Collineation2d::DefPerspective(const P2d& Z, const StrL2d& axis, const P2d& P, const P2d& P1) {
  const Real size = std::max({1.0, Z.Distance(P), Z.Distance(P1), P.Distance(P1)});
  if (P.Distance(Z) <= 1e-12 * size || P1.Distance(Z) <= 1e-12 * size)
    throw Error("Collineation2d::DefPerspective: P and its image must differ from the centre Z");
  if (std::fabs(Cross(P - Z, P1 - Z)) > 1e-9 * size * size)
    throw Error("Collineation2d::DefPerspective: the centre Z, the point P and its image P1 must be collinear");
  if (axis.Distance(P) <= 1e-12 * size || axis.Distance(P1) <= 1e-12 * size)
    throw Error("Collineation2d::DefPerspective: P and its image must not lie on the axis (its points are fixed)");
  // H = I + k z aᵀ fixes the axis a pointwise and every line through z; P1 = (1 − μ) P + μ Z.
  const H3 z = projective::Hom(Z), a = projective::Hom(axis), p = projective::Hom(P);
  const Real mu = ((P1 - P) * (Z - P)) / (Z - P).SquaredLength();
  const Real k = mu / ((1 - mu) * projective::Dot(a, p));
  M3 m{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] += k * z[i] * a[j];
  m_ = projective::Normalized(m);
  return *this;
}

Collineation2d& Collineation2d::Def(const std::array<std::array<Real, 3>, 3>& m) {
  const M3 n = projective::Normalized(m);
  const Real det = projective::Determinant(n);
  if (!std::isfinite(det) || std::fabs(det) <= 1e-14) throw Error("Collineation2d::Def: the matrix is singular (or not finite)");
  m_ = n;
  return *this;
}

std::optional<P2d> Collineation2d::TryMap(const P2d& p) const {
  const H3 q = projective::Apply(m_, projective::Hom(p));
  if (!projective::IsFinitePoint(q)) return std::nullopt;
  return projective::Euclidean(q);
}

P2d Collineation2d::Map(const P2d& p) const {
  const auto q = TryMap(p);
  if (!q) throw Error("Collineation2d::Map: the point lies on the vanishing line, its image is at infinity");
  return *q;
}

StrL2d Collineation2d::Map(const StrL2d& line) const {
  // Lines map by the inverse transpose; the orientation follows the image of the direction.
  const H3 l = projective::Apply(projective::Transposed(projective::Adjugate(m_)), projective::Hom(line));
  if (!(std::hypot(l[0], l[1]) > 1e-14 * std::fabs(l[2])))
    throw Error("Collineation2d::Map: the line is the vanishing line, its image is the line at infinity");
  StrL2d image = projective::LineOf(l);
  const auto a = TryMap(line.GetPoint()), b = TryMap(line.InBetweenPoint(1));
  if (a && b && (*b - *a) * image.GetDir() < 0) image = StrL2d(image.GetPoint(), -image.GetDir());
  return image;
}

Poly2d Collineation2d::Map(const Poly2d& poly) const {
  std::vector<P2d> points;
  for (const P2d& p : poly.Points()) {
    const auto q = TryMap(p);
    if (!q) throw Error("Collineation2d::Map: a vertex of the polygon lies on the vanishing line");
    points.push_back(*q);
  }
  Poly2d image;
  image.Def(poly.GetColor(), static_cast<int>(points.size()), points.data(), poly.IsFilled() ? FILLED : EMPTY);
  return image;
}

L2d Collineation2d::Map(const L2d& chain) const {
  // A segment whose ends lie on either side of the vanishing line maps to the two rays outside
  // its ends' images (through infinity): they are drawn far out, with a gap between them.
  std::vector<P2d> points;
  points.reserve(chain.Points().size());
  const Real nan = std::nan("");
  const P2d gap(nan, nan);
  H3 previous{0, 0, 0};
  for (const P2d& p : chain.Points()) {
    const H3 q = projective::Apply(m_, projective::Hom(p));
    if (!projective::IsFinitePoint(q) || !std::isfinite(p.x + p.y)) {
      points.push_back(gap);
      previous = {0, 0, 0};
      continue;
    }
    const P2d image = projective::Euclidean(q);
    if (previous[2] * q[2] < 0) {
      const P2d before = projective::Euclidean(previous);
      const V2d away = image - before;
      const Real far = 1e3 * (1 + before.Distance(Origin2d) + image.Distance(Origin2d));
      if (away.Length() > 0) {
        points.push_back(before - (far / away.Length()) * away);
        points.push_back(gap);
        points.push_back(image + (far / away.Length()) * away);
      }
    }
    points.push_back(image);
    previous = q;
  }
  L2d image;
  image.Def(chain.GetColor(), std::move(points));
  return image;
}

Conic Collineation2d::Map(const Conic& conic, const Color& col, int n) const {
  const auto& k = conic.Coefficients();  // a x² + 2b xy + c y² + 2d x + 2e y + f
  const M3 c{{{k[0], k[1], k[3]}, {k[1], k[2], k[4]}, {k[3], k[4], k[5]}}};
  const M3 inverse = projective::Adjugate(m_);
  const M3 image = projective::Multiply(projective::Transposed(inverse), projective::Multiply(c, inverse));
  const Real d[6] = {image[0][0], 2 * image[0][1], image[1][1], 2 * image[0][2], 2 * image[1][2], image[2][2]};
  Conic result;
  result.Def(col, n, d);
  return result;
}

std::optional<StrL2d> Collineation2d::VanishingLine() const {
  const H3 l{m_[2][0], m_[2][1], m_[2][2]};  // the points with image w = 0
  if (!(std::hypot(l[0], l[1]) > 1e-14 * std::fabs(l[2]))) return std::nullopt;
  return projective::LineOf(l);
}

Collineation2d Collineation2d::Inverse() const {
  Collineation2d inverse;
  inverse.m_ = projective::Normalized(projective::Adjugate(m_));
  return inverse;
}

Collineation2d Collineation2d::operator*(const Collineation2d& b) const {
  Collineation2d product;
  product.m_ = projective::Normalized(projective::Multiply(m_, b.m_));
  return product;
}

bool Collineation2d::IsAffine() const { return !VanishingLine().has_value(); }

namespace {

// Bilinear sample of premultiplied colours at texel coordinates (u, v) (texel centres at
// integers); fully transparent outside the picture.
std::array<Real, 4> Sample(const TextureMap& map, Real u, Real v) {
  const int w = map.Width(), h = map.Height();
  const auto& px = *map.Pixels();
  std::array<Real, 4> out{0, 0, 0, 0};
  const int i0 = static_cast<int>(std::floor(u)), j0 = static_cast<int>(std::floor(v));
  const Real fu = u - i0, fv = v - j0;
  for (int dj = 0; dj <= 1; ++dj)
    for (int di = 0; di <= 1; ++di) {
      const int i = std::clamp(i0 + di, 0, w - 1), j = std::clamp(j0 + dj, 0, h - 1);
      const Real weight = (di ? fu : 1 - fu) * (dj ? fv : 1 - fv);
      const std::uint8_t* p = px.data() + (static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i)) * 4;
      const Real alpha = p[3] / 255.0;
      for (int c = 0; c < 3; ++c) out[static_cast<std::size_t>(c)] += weight * alpha * p[c] / 255.0;
      out[3] += weight * alpha;
    }
  return out;
}

Real WorldPerReferencePixel() {
  const View& view = CurrentFrame().view;
  if (view.Is2d()) return (view.window.y2 - view.window.y1) * View::kWindowMargin / kReferenceHeight;
  return 2 * view.camera.HalfHeightAtTarget() / kReferenceHeight;
}

}  // namespace

void Collineation2d::ShadeWithTexture(const TextureMap& map, Real x1, Real x2, Real y1, Real y2, Real opacity) const {
  if (!map.IsDefined()) throw Error("Collineation2d::ShadeWithTexture: the texture map has no picture (Def or LoadFromBitmapFile)");
  if (!(x2 > x1) || !(y2 > y1) || !std::isfinite(x2 - x1) || !std::isfinite(y2 - y1))
    throw Error("Collineation2d::ShadeWithTexture: the rectangle needs x1 < x2 and y1 < y2");
  const P2d corners[4] = {{x1, y1}, {x2, y1}, {x2, y2}, {x1, y2}};
  int sign = 0;
  Real bx1 = 1e300, bx2 = -1e300, by1 = 1e300, by2 = -1e300;
  for (const P2d& c : corners) {
    const H3 q = projective::Apply(m_, projective::Hom(c));
    const int s = q[2] > 0 ? 1 : -1;
    if (!projective::IsFinitePoint(q) || (sign != 0 && s != sign))
      throw Error("Collineation2d::ShadeWithTexture: the vanishing line crosses the picture, its image would reach infinity");
    sign = s;
    const P2d p = projective::Euclidean(q);
    bx1 = std::min(bx1, p.x), bx2 = std::max(bx2, p.x), by1 = std::min(by1, p.y), by2 = std::max(by2, p.y);
  }
  // Fine enough for a picture 1.5 times the reference height, but no finer than half a texel of
  // the picture on average (more would only interpolate), and at most 2048 pixels a side.
  Real area = 0;  // of the image quadrangle
  for (int k = 0; k < 4; ++k) {
    const P2d a = Map(corners[k]), b = Map(corners[(k + 1) % 4]);
    area += 0.5 * Cross(a - Origin2d, b - Origin2d);
  }
  const Real texel = std::sqrt(std::fabs(area) / (static_cast<Real>(map.Width()) * map.Height()));
  const Real pixel = std::max({WorldPerReferencePixel() / 1.5, texel / 2, (bx2 - bx1) / 2048, (by2 - by1) / 2048});
  const int w = std::max(1, static_cast<int>(std::ceil((bx2 - bx1) / pixel)));
  const int h = std::max(1, static_cast<int>(std::ceil((by2 - by1) / pixel)));
  bx2 = bx1 + w * pixel;
  by1 = by2 - h * pixel;
  const M3 inverse = projective::Adjugate(m_);
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0);
  const Real su = map.Width() / (x2 - x1), sv = map.Height() / (y2 - y1);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const H3 s = projective::Apply(inverse, H3{bx1 + (i + 0.5) * pixel, by2 - (j + 0.5) * pixel, 1});
      if (!projective::IsFinitePoint(s)) continue;
      const P2d src = projective::Euclidean(s);
      if (src.x < x1 || src.x > x2 || src.y < y1 || src.y > y2) continue;
      const auto c = Sample(map, (src.x - x1) * su - 0.5, (y2 - src.y) * sv - 0.5);
      std::uint8_t* out = rgba.data() + (static_cast<std::size_t>(j) * static_cast<std::size_t>(w) + static_cast<std::size_t>(i)) * 4;
      if (!(c[3] > 0)) continue;
      for (int k = 0; k < 3; ++k) out[k] = static_cast<std::uint8_t>(std::lround(std::clamp(c[static_cast<std::size_t>(k)] / c[3], 0.0, 1.0) * 255));
      out[3] = static_cast<std::uint8_t>(std::lround(std::clamp(c[3], 0.0, 1.0) * 255));
    }
  Style style;
  style.color = Color{1, 1, 1, static_cast<float>(std::clamp(opacity, 0.0, 1.0))};
  CurrentFrame().AddImage(w, h, std::move(rgba), bx1, bx2, by1, by2, style);
}

CollineationCurve2d& CollineationCurve2d::Def(const Color& col, ParamCurve2d& curve, const Collineation2d& map, int n) {
  curve_ = &curve;
  map_ = map;
  ParamCurve2d::Def(col, n, curve.u1, curve.u2);
  return *this;
}

P2d CollineationCurve2d::CurvePoint(Real u) {
  if (!curve_) throw Error("CollineationCurve2d::CurvePoint: the curve is not defined (Def)");
  const Real nan = std::nan("");
  return map_.TryMap(curve_->CurvePoint(u)).value_or(P2d(nan, nan));
}

}  // namespace og
