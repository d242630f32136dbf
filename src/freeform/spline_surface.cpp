#include "og/freeform/spline_surface.h"

#include <algorithm>
#include <cmath>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/drawing3d.h"

namespace og::freeform {

namespace {

Real Binomial(int n, int k) {
  Real b = 1;
  for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
  return b;
}

// Within a billionth of the interval: the grid parameters Shade computes for the ends.
bool AtEnd(Real x, Real end, Real lo, Real hi) { return std::fabs(x - end) <= 1e-12 * (hi - lo); }

// How many spans of the knots t lie in [lo, hi].
std::size_t SpansIn(const std::vector<Real>& t, Real lo, Real hi) {
  std::size_t spans = 1;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > lo && t[i] < hi && (i == 0 || t[i] != t[i - 1])) ++spans;
  return spans;
}

// A Bézier curve's points raised to degree 3 (exactly: each new point a convex combination).
template <int D>
std::array<HPoint<D>, 4> Cubic(std::vector<HPoint<D>> points) {
  curves::BezierCore<D> line;
  line.b = std::move(points);
  if (line.Degree() < 3) line.ElevateDegree(3 - line.Degree());
  return {line.b[0], line.b[1], line.b[2], line.b[3]};
}

}  // namespace

void NetFromArray(int rows, int cols, const P3d points[], const Real weights[], Net& net, NetWeights& w) {
  if (rows < 0 || cols < 0) rows = cols = 0;
  net.assign(static_cast<std::size_t>(rows), {});
  w.assign(weights ? static_cast<std::size_t>(rows) : 0, {});
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      net[i].push_back(points[i * cols + j]);
      if (weights) w[i].push_back(weights[i * cols + j]);
    }
}

template <bool Rational>
typename SplineSurface<Rational>::H SplineSurface<Rational>::ToH(const P3d& p, Real w) {
  // (w·x, w·y, w·z, w); with w = 0 the point at infinity in the direction (x, y, z).
  const Real f = Rational && w != 0 ? w : 1;
  H h{};
  h[0] = p.x * f;
  h[1] = p.y * f;
  h[2] = p.z * f;
  if constexpr (Rational) h[3] = w;
  return h;
}

template <bool Rational>
P3d SplineSurface<Rational>::FromH(const H& h, bool control) {
  if constexpr (Rational) {
    // A control point of weight 0 is kept as its direction; a surface point of weight 0 is at
    // infinity (not finite, so renderers leave it out).
    const Real w = h[3];
    if (w != 0 || !control) return P3d(h[0] / w, h[1] / w, h[2] / w);
  }
  return P3d(h[0], h[1], h[2]);
}

template <bool Rational>
std::vector<typename SplineSurface<Rational>::H> SplineSurface<Rational>::Homogeneous(const std::string& name,
                                                                                      const Net& net,
                                                                                      const NetWeights& weights,
                                                                                      int& rows, int& cols) {
  if (net.empty() || net.front().empty()) throw Error(name + ": the net of control points is empty");
  rows = static_cast<int>(net.size());
  cols = static_cast<int>(net.front().size());
  for (int i = 1; i < rows; ++i)
    if (static_cast<int>(net[i].size()) != cols)
      throw Error(name + ": the net is ragged: row " + std::to_string(i) + " has " + std::to_string(net[i].size()) +
                  " points, row 0 has " + std::to_string(cols));
  if (!weights.empty()) {
    bool same = static_cast<int>(weights.size()) == rows;
    for (int i = 0; same && i < rows; ++i) same = static_cast<int>(weights[i].size()) == cols;
    if (!same)
      throw Error(name + ": the weights must have the net's shape, " + std::to_string(rows) + " × " +
                  std::to_string(cols));
    if (!Rational)
      for (const auto& row : weights)
        for (const Real w : row)
          if (w != 1) throw Error(name + ": an integral surface has no weights (use the rational kind)");
  }
  std::vector<H> h;
  h.reserve(static_cast<std::size_t>(rows * cols));
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const P3d& p = net[i][j];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw Error(name + ": control point (" + std::to_string(i) + ", " + std::to_string(j) + ") is not finite");
      const Real w = weights.empty() ? 1 : weights[i][j];
      if (!(w >= 0) || !std::isfinite(w))
        throw Error(name + ": weights must be finite and non-negative, but weight (" + std::to_string(i) + ", " +
                    std::to_string(j) + ") is " + std::to_string(w));
      h.push_back(ToH(p, w));
    }
  return h;
}

template <bool Rational>
void SplineSurface<Rational>::CheckDefined(const char* what) const {
  if (core_.Empty()) throw Error(Name() + "::" + what + ": the surface is not defined (call Def first)");
}

template <bool Rational>
void SplineSurface<Rational>::CheckIndex(int i, int j, const char* what) const {
  CheckDefined(what);
  if (i < 0 || i >= core_.Rows() || j < 0 || j >= core_.Cols())
    throw Error(Name() + "::" + what + ": index (" + std::to_string(i) + ", " + std::to_string(j) + ") is not in (0 … " +
                std::to_string(core_.Rows() - 1) + ", 0 … " + std::to_string(core_.Cols() - 1) + ")");
}

template <bool Rational>
std::optional<Shape> SplineSurface<Rational>::NativeShape() const {
  if constexpr (Rational) {
    return std::nullopt;  // POV-Ray's bicubic_patch has no weights
  } else {
    const int ku = core_.OrderU(), kv = core_.OrderV();
    if (core_.Empty() || std::min(ku, kv) < 2 || std::max(ku, kv) > 4) return std::nullopt;
    if (!(u1 >= core_.LoU() && u1 < u2 && u2 <= core_.HiU() && v1 >= core_.LoV() && v1 < v2 && v2 <= core_.HiV()))
      return std::nullopt;
    if (SpansIn(core_.KnotsU(), u1, u2) * SpansIn(core_.KnotsV(), v1, v2) > kMaxPatches) return std::nullopt;
    BezierPatchShape shape;
    for (const std::vector<H>& net : core_.BezierNets(u1, u2, v1, v2)) {
      // Every row (along v) cubic, then every column of those (along u).
      std::vector<std::array<H, 4>> rows;
      for (int i = 0; i < ku; ++i) rows.push_back(Cubic<kH>({net.begin() + i * kv, net.begin() + (i + 1) * kv}));
      BezierPatchShape::Patch& patch = shape.patches.emplace_back();
      for (std::size_t j = 0; j < 4; ++j) {
        std::vector<H> column;
        for (const auto& row : rows) column.push_back(row[j]);
        const std::array<H, 4> cubic = Cubic<kH>(std::move(column));
        for (std::size_t i = 0; i < 4; ++i) patch[4 * i + j] = FromH(cubic[i], true);
      }
    }
    return Shape{std::move(shape), Mat4::Identity()};
  }
}

template <bool Rational>
void SplineSurface<Rational>::Changed() {
  collapsed_known_ = false;
  // A surface is closed in u when it repeats its rows periodically (a closed definition), or when
  // its clamped first and last rows coincide (a full surface of revolution).
  auto clamped = [](const std::vector<Real>& t, int k) {
    return std::count(t.begin(), t.end(), t.front()) >= k && std::count(t.begin(), t.end(), t.back()) >= k;
  };
  const int rows = core_.Rows(), cols = core_.Cols();
  bool same_rows = clamped(core_.KnotsU(), core_.OrderU()), same_cols = clamped(core_.KnotsV(), core_.OrderV());
  for (int j = 0; same_rows && j < cols; ++j) same_rows = core_.Point(0, j) == core_.Point(rows - 1, j);
  for (int i = 0; same_cols && i < rows; ++i) same_cols = core_.Point(i, 0) == core_.Point(i, cols - 1);
  closed_u_ = periodic_u_ || same_rows;
  closed_v_ = periodic_v_ || same_cols;
}

template <bool Rational>
Real SplineSurface<Rational>::WrapU(Real u) const {
  // Only B-spline surfaces are periodic; a Bézier patch continues its polynomial instead.
  if (!closed_u_ || core_.Unbounded() || !std::isfinite(u) || (u >= u1 && u <= u2)) return u;
  Real r = std::fmod(u - u1, u2 - u1);
  if (r < 0) r += u2 - u1;
  return u1 + r;
}

template <bool Rational>
Real SplineSurface<Rational>::WrapV(Real v) const {
  if (!closed_v_ || core_.Unbounded() || !std::isfinite(v) || (v >= v1 && v <= v2)) return v;
  Real r = std::fmod(v - v1, v2 - v1);
  if (r < 0) r += v2 - v1;
  return v1 + r;
}

template <bool Rational>
P3d SplineSurface<Rational>::SurfacePoint(Real u, Real v) {
  CheckDefined("SurfacePoint");
  return FromH(core_.DeBoor(WrapU(u), WrapV(v)), false);
}

template <bool Rational>
void SplineSurface<Rational>::ProjectedDerivatives(Real u, Real v, int nd, V3d* out) {
  CheckDefined("Derivative");
  const int w = nd + 1;
  std::array<H, 16> small;
  std::vector<H> big;
  H* a = small.data();
  if (w * w > static_cast<int>(small.size())) {
    big.resize(static_cast<std::size_t>(w * w));
    a = big.data();
  }
  core_.Derivatives(WrapU(u), WrapV(v), nd, a);
  for (int k = 0; k <= nd; ++k)
    for (int l = 0; k + l <= nd; ++l) {
      const H& h = a[k * w + l];
      V3d x(h[0], h[1], h[2]);
      if constexpr (Rational) {
        // The NURBS Book A4.4: A^(k,l) = Σ binom(k,i) binom(l,j) w^(i,j) S^(k−i,l−j).
        for (int j = 1; j <= l; ++j) x -= Binomial(l, j) * a[j][3] * out[k * w + l - j];
        for (int i = 1; i <= k; ++i) {
          x -= Binomial(k, i) * a[i * w][3] * out[(k - i) * w + l];
          for (int j = 1; j <= l; ++j) x -= Binomial(k, i) * Binomial(l, j) * a[i * w + j][3] * out[(k - i) * w + l - j];
        }
        x /= a[0][3];
      }
      out[k * w + l] = x;
    }
}

template <bool Rational>
V3d SplineSurface<Rational>::Derivative(Real u, Real v, int a, int b) {
  if (a < 0 || b < 0) throw Error(Name() + "::Derivative: the orders must be ≥ 0");
  const int nd = a + b;
  std::vector<V3d> out(static_cast<std::size_t>((nd + 1) * (nd + 1)));
  ProjectedDerivatives(u, v, nd, out.data());
  return out[static_cast<std::size_t>(a * (nd + 1) + b)];
}

template <bool Rational>
void SplineSurface<Rational>::FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) {
  V3d d[4];
  ProjectedDerivatives(u, v, 1, d);
  su = d[2];
  sv = d[1];
}

template <bool Rational>
void SplineSurface<Rational>::SecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv) {
  V3d d[9];
  ProjectedDerivatives(u, v, 2, d);
  suu = d[6];
  suv = d[4];
  svv = d[2];
}

template <bool Rational>
const std::array<bool, 4>& SplineSurface<Rational>::CollapsedBorders() {
  if (collapsed_known_) return collapsed_;
  Real scale = 1;
  for (const H& h : core_.Net()) scale = std::max({scale, std::fabs(h[0]), std::fabs(h[1]), std::fabs(h[2])});
  auto single_point = [&](bool along_v, Real fixed) {
    const int n = 2 * (along_v ? core_.Cols() : core_.Rows()) + 1;
    const Real lo = along_v ? v1 : u1, hi = along_v ? v2 : u2;
    P3d first;
    for (int s = 0; s < n; ++s) {
      const Real t = lo + (hi - lo) * s / (n - 1);
      const P3d p = FromH(along_v ? core_.DeBoor(fixed, t) : core_.DeBoor(t, fixed), false);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
      if (s == 0) first = p;
      else if (p.Distance(first) > 1e-12 * scale) return false;
    }
    return true;
  };
  collapsed_ = {single_point(true, u1), single_point(true, u2), single_point(false, v1), single_point(false, v2)};
  collapsed_known_ = true;
  return collapsed_;
}

template <bool Rational>
void SplineSurface<Rational>::GridPoints(std::span<const Real> us, std::span<const Real> vs, P3d* points,
                                         V3d* normals) {
  CheckDefined("GridPoints");
  if (us.empty() || vs.empty()) return;
  // Closed directions are periodic: wrap parameters beyond the domain first.
  std::vector<Real> wrapped_u, wrapped_v;
  if (closed_u_ && std::any_of(us.begin(), us.end(), [&](Real u) { return WrapU(u) != u; })) {
    for (const Real u : us) wrapped_u.push_back(WrapU(u));
    us = wrapped_u;
  }
  if (closed_v_ && std::any_of(vs.begin(), vs.end(), [&](Real v) { return WrapV(v) != v; })) {
    for (const Real v : vs) wrapped_v.push_back(WrapV(v));
    vs = wrapped_v;
  }
  static_assert(sizeof(P3d) == 3 * sizeof(Real) && sizeof(V3d) == 3 * sizeof(Real));
  core_.Grid(us, vs, Rational, reinterpret_cast<Real*>(points), reinterpret_cast<Real*>(normals));
  const std::size_t nu = us.size(), nv = vs.size();
  if (normals) {
    // On a collapsed border the batch normal is rounding noise: take the exact limit there.
    const auto& collapsed = CollapsedBorders();
    for (std::size_t i = 0; i < nu; ++i)
      if ((collapsed[0] && AtEnd(us[i], u1, u1, u2)) || (collapsed[1] && AtEnd(us[i], u2, u1, u2)))
        for (std::size_t j = 0; j < nv; ++j) normals[i * nv + j] = NormalVector(us[i], vs[j]);
    for (std::size_t j = 0; j < nv; ++j)
      if ((collapsed[2] && AtEnd(vs[j], v1, v1, v2)) || (collapsed[3] && AtEnd(vs[j], v2, v1, v2)))
        for (std::size_t i = 0; i < nu; ++i) normals[i * nv + j] = NormalVector(us[i], vs[j]);
  }
  // A closed surface's seam: the last row (column) is the first, bit for bit, so that meshes
  // built from the grid close without cracks.
  if (closed_u_ && nu > 1 && AtEnd(us.front(), u1, u1, u2) && AtEnd(us.back(), u2, u1, u2))
    for (std::size_t j = 0; j < nv; ++j) {
      points[(nu - 1) * nv + j] = points[j];
      if (normals) normals[(nu - 1) * nv + j] = normals[j];
    }
  if (closed_v_ && nv > 1 && AtEnd(vs.front(), v1, v1, v2) && AtEnd(vs.back(), v2, v1, v2))
    for (std::size_t i = 0; i < nu; ++i) {
      points[i * nv + nv - 1] = points[i * nv];
      if (normals) normals[i * nv + nv - 1] = normals[i * nv];
    }
}

template <bool Rational>
P3d SplineSurface<Rational>::GetControlPoint(int i, int j) const {
  CheckIndex(i, j, "GetControlPoint");
  return FromH(core_.Point(i, j), true);
}

template <bool Rational>
void SplineSurface<Rational>::SetNetPoint(int i, int j, const H& h) {
  // A closed definition repeats rows i, i + period, …: they stay one point.
  for (int a = period_u_ > 0 ? i % period_u_ : i; a < core_.Rows(); a += period_u_ > 0 ? period_u_ : core_.Rows())
    for (int b = period_v_ > 0 ? j % period_v_ : j; b < core_.Cols(); b += period_v_ > 0 ? period_v_ : core_.Cols())
      core_.SetPoint(a, b, h);
  Changed();
}

template <bool Rational>
void SplineSurface<Rational>::SetControlPoint(int i, int j, const P3d& p) {
  CheckIndex(i, j, "SetControlPoint");
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    throw Error(Name() + "::SetControlPoint: the point is not finite");
  SetNetPoint(i, j, ToH(p, GetWeight(i, j)));
}

template <bool Rational>
Real SplineSurface<Rational>::GetWeight(int i, int j) const {
  CheckIndex(i, j, "GetWeight");
  if constexpr (Rational) return core_.Point(i, j)[3];
  return 1;
}

template <bool Rational>
void SplineSurface<Rational>::SetWeight(int i, int j, Real w) {
  CheckIndex(i, j, "SetWeight");
  if constexpr (!Rational) {
    throw Error(Name() + "::SetWeight: an integral surface has no weights (use the rational kind)");
  } else {
    if (!(w >= 0) || !std::isfinite(w))
      throw Error(Name() + "::SetWeight: weights must be finite and non-negative, got " + std::to_string(w));
    SetNetPoint(i, j, ToH(GetControlPoint(i, j), w));
  }
}

template <bool Rational>
Net SplineSurface<Rational>::GetControlNet() const {
  Net net(static_cast<std::size_t>(core_.Rows()));
  for (int i = 0; i < core_.Rows(); ++i)
    for (int j = 0; j < core_.Cols(); ++j) net[i].push_back(FromH(core_.Point(i, j), true));
  return net;
}

template <bool Rational>
NetWeights SplineSurface<Rational>::GetWeights() const {
  NetWeights w(static_cast<std::size_t>(core_.Rows()));
  for (int i = 0; i < core_.Rows(); ++i)
    for (int j = 0; j < core_.Cols(); ++j) w[i].push_back(Rational ? core_.Point(i, j)[kH - 1] : 1);
  return w;
}

template <bool Rational>
void SplineSurface<Rational>::DrawControlNet(const Color& col, ThinOrThick weight) const {
  if (core_.Empty()) return;
  Style style{col, static_cast<float>(weight)};
  style.offset = static_cast<float>(DefaultOffset());
  // Control points at infinity (weight 0) break the polylines.
  auto add = [&](bool along_v, int k) {
    std::vector<P3d> chain;
    const int n = along_v ? core_.Cols() : core_.Rows();
    for (int s = 0; s <= n; ++s) {
      const bool end = s == n;
      const H& h = end ? core_.Point(0, 0) : along_v ? core_.Point(k, s) : core_.Point(s, k);
      if (!end && (!Rational || h[kH - 1] != 0)) {
        chain.push_back(Place(FromH(h, false)));
        continue;
      }
      if (chain.size() >= 2) CurrentFrame().AddPolyline(chain, false, style);
      chain.clear();
    }
  };
  for (int i = 0; i < core_.Rows(); ++i) add(true, i);
  for (int j = 0; j < core_.Cols(); ++j) add(false, j);
}

template <bool Rational>
void SplineSurface<Rational>::MarkControlPoints(const Color& col, Real r1, Real r2) const {
  for (const H& h : core_.Net())
    if (!Rational || h[kH - 1] != 0) Place(FromH(h, false)).Mark(col, r1, r2);
}

template class SplineSurface<false>;
template class SplineSurface<true>;

}  // namespace og::freeform
