#include "og/geo3d/param_surface.h"

#include <cmath>
#include <string>
#include <vector>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "grid_mesh.h"

namespace og {

void ParamSurface::Def(const Color& col, int n1, int n2, Real a1, Real a2, Real b1, Real b2) {
  if (n1 < 2 || n2 < 2) throw Error(Name() + "::Def: at least 2 × 2 grid points are needed");
  if (!(a1 < a2) || !(b1 < b2))
    throw Error(Name() + "::Def: the parameter intervals must not be empty or reversed (u1 < u2 and v1 < v2), got [" +
                std::to_string(a1) + ", " + std::to_string(a2) + "] × [" + std::to_string(b1) + ", " + std::to_string(b2) + "]");
  color_ = col;
  n1_ = n1;
  n2_ = n2;
  u1 = a1;
  u2 = a2;
  v1 = b1;
  v2 = b2;
  // A new definition starts unmoved, so a scene that defines and then moves its surfaces in Init
  // looks the same when it is run again (restart, or the gallery coming back to it).
  placement_ = RotMatrix();
  shift_ = V3d(0, 0, 0);
  placed_ = false;
}

ParamSurface& ParamSurface::Translate(const V3d& v) {
  shift_ += v;
  placed_ = true;
  return *this;
}

ParamSurface& ParamSurface::SetThreads(int threads) {
  if (threads < 0) throw Error(Name() + "::SetThreads: the number of threads must be 0 (one a core) or more, not " + std::to_string(threads));
  threads_ = threads;
  return *this;
}

ParamSurface& ParamSurface::Rotate(const StrL3d& axis, Real degrees) {
  RotMatrix r;
  r.Def(Arc(degrees), axis.GetDir());
  const V3d a = axis.GetPoint().ToVector();
  placement_ = r * placement_;
  shift_ = r * (shift_ - a) + a;
  placed_ = true;
  return *this;
}

ParamSurface& ParamSurface::MatrixMult(const RotMatrix& m) {
  const V3d c0(m(0, 0), m(1, 0), m(2, 0)), c1(m(0, 1), m(1, 1), m(2, 1)), c2(m(0, 2), m(1, 2), m(2, 2));
  const Real det = c0 * (c1 ^ c2);
  if (!(std::fabs(det) > 1e-12) || !std::isfinite(det)) throw Error("ParamSurface::MatrixMult: the matrix is singular");
  placement_ = m * placement_;
  shift_ = m * shift_;
  placed_ = true;
  return *this;
}

P3d ParamSurface::Point(Real u, Real v) { return Place(SurfacePoint(u, v)); }

V3d ParamSurface::Normal(Real u, Real v) { return PlaceNormal(NormalVector(u, v)); }

Mat4 ParamSurface::Placement() const {
  Mat4 m = Mat4::Identity();
  if (!placed_) return m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m.m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = placement_(r, c);
  }
  m.m[0][3] = shift_.x;
  m.m[1][3] = shift_.y;
  m.m[2][3] = shift_.z;
  return m;
}

P3d ParamSurface::Place(const P3d& p) const { return placed_ ? placement_ * p + shift_ : p; }

V3d ParamSurface::PlaceNormal(const V3d& n) const {
  if (!placed_) return n;
  // Normals go with the cofactor matrix det·M^-T: columns c_i give Σ n_i (c_{i+1} × c_{i+2}).
  const RotMatrix& m = placement_;
  const V3d c0(m(0, 0), m(1, 0), m(2, 0)), c1(m(0, 1), m(1, 1), m(2, 1)), c2(m(0, 2), m(1, 2), m(2, 2));
  const Real det = c0 * (c1 ^ c2);
  const V3d w = n.x * (c1 ^ c2) + n.y * (c2 ^ c0) + n.z * (c0 ^ c1);
  return w.Length() > 0 ? (det < 0 ? -1.0 : 1.0) * w.Normalized() : V3d(0, 0, 0);
}

void ParamSurface::GridPoints(std::span<const Real> us, std::span<const Real> vs, P3d* points, V3d* normals) {
  std::size_t k = 0;
  for (const Real u : us)
    for (const Real v : vs) {
      points[k] = SurfacePoint(u, v);
      if (normals) normals[k] = NormalVector(u, v);
      ++k;
    }
}

void ParamSurface::Shade(ShadeMode mode, Reflection reflection) {
  if (color_.none) return;
  Mesh mesh;
  mesh.reflecting = reflection == REFLECTING;
  mesh.style = Style{color_, 0};
  auto u_at = [&](int i) { return u1 + (u2 - u1) * i / (n1_ - 1); };
  auto v_at = [&](int j) { return v1 + (v2 - v1) * j / (n2_ - 1); };
  const auto count = static_cast<std::size_t>(n1_) * static_cast<std::size_t>(n2_);
  std::vector<Real> us(static_cast<std::size_t>(n1_)), vs(static_cast<std::size_t>(n2_));
  for (int i = 0; i < n1_; ++i) us[static_cast<std::size_t>(i)] = u_at(i);
  for (int j = 0; j < n2_; ++j) vs[static_cast<std::size_t>(j)] = v_at(j);
  mesh.vertices.resize(count);
  if (mode == SMOOTH) mesh.normals.resize(count);
  GridPoints(us, vs, mesh.vertices.data(), mode == SMOOTH ? mesh.normals.data() : nullptr);
  for (P3d& p : mesh.vertices) p = Place(p);
  for (V3d& n : mesh.normals) n = PlaceNormal(n);
  TriangulateGrid(mesh, n1_, n2_);
  // A flat-shaded surface shows its facets on purpose: only smooth ones become exact objects.
  if (mode == SMOOTH)
    if (std::optional<Shape> shape = NativeShape()) {
      shape->to_world = Placement() * shape->to_world;
      mesh.shape = std::make_shared<const Shape>(std::move(*shape));
    }
  Frame& frame = CurrentFrame();
  if (frame.shadows && frame.central_light && color_.a >= 1 && IsClosed())
    CheckLampOutside(frame, {&mesh, 1}, Name() + "::Shade");
  frame.items.push_back(std::move(mesh));
}

void ParamSurface::ULine(const Color& col, Real u, ThinOrThick weight) {
  std::vector<P3d> points;
  const int n = 4 * n2_;
  for (int j = 0; j <= n; ++j) points.push_back(Point(u, v1 + (v2 - v1) * j / n));
  Style style{col, static_cast<float>(weight)};
  style.offset = 0.02f;
  CurrentFrame().AddPolyline(std::move(points), false, style);
}

void ParamSurface::VLine(const Color& col, Real v, ThinOrThick weight) {
  std::vector<P3d> points;
  const int n = 4 * n1_;
  for (int i = 0; i <= n; ++i) points.push_back(Point(u1 + (u2 - u1) * i / n, v));
  Style style{col, static_cast<float>(weight)};
  style.offset = 0.02f;
  CurrentFrame().AddPolyline(std::move(points), false, style);
}

void ParamSurface::WireFrame(const Color& col, ThinOrThick weight, int every) {
  if (every < 1) every = 1;
  for (int i = 0; i < n1_; i += every) ULine(col, u1 + (u2 - u1) * i / (n1_ - 1), weight);
  for (int j = 0; j < n2_; j += every) VLine(col, v1 + (v2 - v1) * j / (n2_ - 1), weight);
}

}  // namespace og
