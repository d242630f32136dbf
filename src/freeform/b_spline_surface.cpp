#include "og/freeform/b_spline_surface.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "og/core/error.h"

namespace og::freeform {

namespace {

// The knots of class C^continuity for pnum points in one direction, as the curves' second
// definition makes them: k-fold end knots when open; when closed, the first continuity + 1
// points repeated (count of them in all) over uniform knots.
void ClassKnots(int pnum, int continuity, bool closed, int& order, int& count, std::vector<Real>& t) {
  count = closed ? pnum + continuity + 1 : pnum;
  order = std::min(continuity + 2, count);
  const int n = count - 1, m = order + count;
  t.assign(static_cast<std::size_t>(m), 0);
  for (int i = 0; i < m; ++i) {
    if (closed) t[i] = i;
    else if (i > n) t[i] = n - order + 2;
    else if (i >= order) t[i] = i - order + 1;
  }
}

// Parameters in [0, 1] along one line of points by chord length or its square root; false when
// the line has no length (a collapsed row, the pole of a sphere).
bool LineParameters(const std::vector<P3d>& p, ParameterChoice choice, std::vector<Real>& out) {
  out.assign(p.size(), 0);
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Real d = p[i].Distance(p[i - 1]);
    out[i] = out[i - 1] + (choice == CENTRIPETAL ? std::sqrt(d) : d);
  }
  const Real total = out.back();
  if (!(total > 0) || !std::isfinite(total)) return false;
  for (Real& x : out) x /= total;
  out.back() = 1;
  return true;
}

// The NURBS Book (9.8)–(9.10): the parameters of every line, averaged over the lines that have a
// length; strictly increasing, or og::Error naming the data that coincide.
std::vector<Real> AveragedParameters(const std::string& name, const std::vector<std::vector<P3d>>& lines,
                                     ParameterChoice choice, const char* what) {
  const std::size_t n = lines.front().size();
  std::vector<Real> sum(n, 0), line;
  int counted = 0;
  for (const auto& l : lines)
    if (LineParameters(l, choice, line)) {
      for (std::size_t i = 0; i < n; ++i) sum[i] += line[i];
      ++counted;
    }
  if (counted == 0) throw Error(name + ": all " + what + " coincide; there is nothing to interpolate");
  for (Real& x : sum) x /= counted;
  sum.front() = 0;
  sum.back() = 1;
  for (std::size_t i = 1; i < n; ++i)
    if (!(sum[i] > sum[i - 1]))
      throw Error(name + ": " + what + " " + std::to_string(i - 1) + " and " + std::to_string(i) +
                  " coincide; interpolation needs distinct neighbours");
  return sum;
}

constexpr Real kKnotTolerance = 1e-12;

}  // namespace

template <bool Rational>
void BSplineSurf<Rational>::Finish(const std::string& name, const Color& col, int n1, int n2, int order_u, int order_v,
                                   std::vector<Real> knots_u, std::vector<Real> knots_v, int rows, int cols,
                                   std::vector<H> net) {
  this->core_.Def(name, order_u, order_v, std::move(knots_u), std::move(knots_v), rows, cols, std::move(net));
  this->core_.SetName(this->Name());
  ParamSurface::Def(col, n1, n2, this->core_.LoU(), this->core_.HiU(), this->core_.LoV(), this->core_.HiV());
  this->Changed();
}

template <bool Rational>
void BSplineSurf<Rational>::Def(const Color& col, int n1, int n2, const std::vector<Real>& knots_u,
                                const std::vector<Real>& knots_v, const Net& net, const NetWeights& weights) {
  const std::string name = this->Name() + "::Def";
  int rows = 0, cols = 0;
  auto h = this->Homogeneous(name, net, weights, rows, cols);
  auto need_more = [&](const char* dir, int points, std::size_t knots) {
    if (static_cast<int>(knots) <= points)
      throw Error(name + ": " + std::to_string(points) + " control points in " + dir +
                  " need more knots than points (order = knots − points), got " + std::to_string(knots) + " knots");
  };
  need_more("u", rows, knots_u.size());
  need_more("v", cols, knots_v.size());
  this->periodic_u_ = this->periodic_v_ = false;
  this->period_u_ = this->period_v_ = 0;
  params_u_.clear();
  params_v_.clear();
  Finish(name, col, n1, n2, static_cast<int>(knots_u.size()) - rows, static_cast<int>(knots_v.size()) - cols, knots_u,
         knots_v, rows, cols, std::move(h));
}

template <bool Rational>
void BSplineSurf<Rational>::Def(const Color& col, int n1, int n2, int knum1, const Real knots_u[], int knum2,
                                const Real knots_v[], int pnum1, int pnum2, const P3d points[], const Real weights[]) {
  Net net;
  NetWeights w;
  NetFromArray(pnum1, pnum2, points, weights, net, w);
  Def(col, n1, n2, std::vector<Real>(knots_u, knots_u + std::max(knum1, 0)),
      std::vector<Real>(knots_v, knots_v + std::max(knum2, 0)), net, w);
}

template <bool Rational>
void BSplineSurf<Rational>::Def(const Color& col, int n1, int n2, const Net& net, const NetWeights& weights,
                                int continuity_u, int continuity_v, bool closed_u, bool closed_v) {
  const std::string name = this->Name() + "::Def";
  if (continuity_u < 0 || continuity_v < 0)
    throw Error(name + ": the continuity classes must be ≥ 0, got " + std::to_string(continuity_u) + " and " +
                std::to_string(continuity_v));
  int rows = 0, cols = 0;
  const auto h = this->Homogeneous(name, net, weights, rows, cols);
  if (rows < 2 || cols < 2)
    throw Error(name + ": a B-spline surface needs at least 2 × 2 control points, got " + std::to_string(rows) +
                " × " + std::to_string(cols));
  int ku, kv, count_u, count_v;
  std::vector<Real> tu, tv;
  ClassKnots(rows, continuity_u, closed_u, ku, count_u, tu);
  ClassKnots(cols, continuity_v, closed_v, kv, count_v, tv);
  std::vector<H> periodic(static_cast<std::size_t>(count_u * count_v));
  for (int i = 0; i < count_u; ++i)
    for (int j = 0; j < count_v; ++j) periodic[i * count_v + j] = h[(i % rows) * cols + j % cols];
  this->periodic_u_ = closed_u;
  this->periodic_v_ = closed_v;
  this->period_u_ = closed_u ? rows : 0;
  this->period_v_ = closed_v ? cols : 0;
  params_u_.clear();
  params_v_.clear();
  Finish(name, col, n1, n2, ku, kv, std::move(tu), std::move(tv), count_u, count_v, std::move(periodic));
}

template <bool Rational>
void BSplineSurf<Rational>::Def(const Color& col, int n1, int n2, const Net& net, int continuity_u, int continuity_v,
                                bool closed_u, bool closed_v) {
  Def(col, n1, n2, net, NetWeights{}, continuity_u, continuity_v, closed_u, closed_v);
}

template <bool Rational>
void BSplineSurf<Rational>::DefInterpolating(const Color& col, int n1, int n2, const Net& data, int continuity_u,
                                             int continuity_v, ParameterChoice choice) {
  const std::string name = this->Name() + "::DefInterpolating";
  if (continuity_u < 0 || continuity_v < 0)
    throw Error(name + ": the continuity classes must be ≥ 0, got " + std::to_string(continuity_u) + " and " +
                std::to_string(continuity_v));
  int rows = 0, cols = 0;
  this->Homogeneous(name, data, {}, rows, cols);  // the checks: not ragged, finite
  if (rows < 2 || cols < 2)
    throw Error(name + ": interpolation needs at least 2 × 2 points, got " + std::to_string(rows) + " × " +
                std::to_string(cols));
  std::vector<std::vector<P3d>> columns(static_cast<std::size_t>(cols));
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) columns[j].push_back(data[i][j]);
  auto pu = AveragedParameters(name, columns, choice, "rows");
  auto pv = AveragedParameters(name, data, choice, "columns");
  const int ku = std::min(continuity_u + 2, rows), kv = std::min(continuity_v + 2, cols);
  auto tu = curves::AveragedKnots(pu, ku), tv = curves::AveragedKnots(pv, kv);
  // Curves through every column at the u-parameters, then through their control points along v.
  using H3 = HPoint<3>;
  std::vector<std::vector<H3>> r(static_cast<std::size_t>(rows), std::vector<H3>(static_cast<std::size_t>(cols)));
  for (int j = 0; j < cols; ++j) {
    std::vector<H3> q;
    for (const P3d& p : columns[j]) q.push_back({p.x, p.y, p.z});
    const auto d = curves::InterpolationPoints<3>(name, q, pu, tu, ku);
    for (int i = 0; i < rows; ++i) r[i][j] = d[i];
  }
  std::vector<H> net;
  for (int i = 0; i < rows; ++i)
    for (const H3& x : curves::InterpolationPoints<3>(name, r[i], pv, tv, kv)) {
      H h{};
      for (int c = 0; c < 3; ++c) h[c] = x[c];
      if constexpr (Rational) h[3] = 1;
      net.push_back(h);
    }
  this->periodic_u_ = this->periodic_v_ = false;
  this->period_u_ = this->period_v_ = 0;
  Finish(name, col, n1, n2, ku, kv, std::move(tu), std::move(tv), rows, cols, std::move(net));
  params_u_ = std::move(pu);
  params_v_ = std::move(pv);
}

template <bool Rational>
Real BSplineSurf<Rational>::GetInterpolationParameterU(int i) const {
  if (i < 0 || i >= static_cast<int>(params_u_.size()))
    throw Error(this->Name() + "::GetInterpolationParameterU: index " + std::to_string(i) + " is not in 0 … " +
                std::to_string(static_cast<int>(params_u_.size()) - 1) + " (an interpolating or lofted surface)");
  return params_u_[static_cast<std::size_t>(i)];
}

template <bool Rational>
Real BSplineSurf<Rational>::GetInterpolationParameterV(int j) const {
  if (j < 0 || j >= static_cast<int>(params_v_.size()))
    throw Error(this->Name() + "::GetInterpolationParameterV: index " + std::to_string(j) + " is not in 0 … " +
                std::to_string(static_cast<int>(params_v_.size()) - 1) + " (an interpolating surface)");
  return params_v_[static_cast<std::size_t>(j)];
}

template <bool Rational>
template <class Curve>
typename BSplineSurf<Rational>::Section BSplineSurf<Rational>::FromCurve(const Curve& curve) {
  Section s;
  const auto& core = curve.Core();
  s.order = core.Order();
  s.knots = core.Knots();
  s.closed = curve.IsClosed();
  for (const auto& p : core.Points()) {
    H h{};
    for (std::size_t c = 0; c < p.size() && c < h.size(); ++c) h[c] = p[c];
    if constexpr (Rational) {
      if (p.size() == 3) h[3] = 1;  // an integral curve's points have weight 1
    }
    s.points.push_back(h);
  }
  return s;
}

template <bool Rational>
void BSplineSurf<Rational>::DefLoft(const Color& col, int n1, int n2, const std::vector<NUBS3d>& sections,
                                    int continuity, ParameterChoice choice) {
  std::vector<Section> s;
  for (const NUBS3d& c : sections) s.push_back(FromCurve(c));
  Loft(col, n1, n2, std::move(s), continuity, choice);
}

template <bool Rational>
void BSplineSurf<Rational>::DefLoft(const Color& col, int n1, int n2, const std::vector<NURBS3d>& sections,
                                    int continuity, ParameterChoice choice)
  requires Rational
{
  std::vector<Section> s;
  for (const NURBS3d& c : sections) s.push_back(FromCurve(c));
  Loft(col, n1, n2, std::move(s), continuity, choice);
}

template <bool Rational>
void BSplineSurf<Rational>::Loft(const Color& col, int n1, int n2, std::vector<Section> sections, int continuity,
                                 ParameterChoice choice) {
  const std::string name = this->Name() + "::DefLoft";
  const int count = static_cast<int>(sections.size());
  if (count < 2) throw Error(name + ": lofting needs at least 2 section curves, got " + std::to_string(count));
  if (continuity < 0) throw Error(name + ": the continuity class must be ≥ 0, got " + std::to_string(continuity));
  const int order = sections.front().order;
  for (int k = 0; k < count; ++k) {
    if (sections[k].points.empty()) throw Error(name + ": section " + std::to_string(k) + " is not defined");
    if (sections[k].order != order)
      throw Error(name + ": the sections must have one order, but section " + std::to_string(k) + " has order " +
                  std::to_string(sections[k].order) + " and section 0 order " + std::to_string(order));
  }
  // Every section over [0, 1], then one knot vector for all: each gets the knots it lacks.
  std::vector<Real> merged;
  for (Section& s : sections) {
    const Real lo = s.knots[static_cast<std::size_t>(order - 1)], hi = s.knots[s.points.size()];
    for (Real& t : s.knots) t = (t - lo) / (hi - lo);
  }
  const auto& first = sections.front().knots;
  for (int k = 1; k < count; ++k) {
    const auto& t = sections[k].knots;
    for (int i = 0; i < order - 1; ++i)
      if (std::fabs(t[i] - first[i]) > 1e-9 || std::fabs(t[t.size() - 1 - i] - first[first.size() - 1 - i]) > 1e-9)
        throw Error(name + ": the knots of section " + std::to_string(k) +
                    " beyond its domain differ from section 0's (open and closed sections cannot be lofted together)");
  }
  auto interior = [&](const Section& s) {
    return std::vector<Real>(s.knots.begin() + order, s.knots.begin() + static_cast<long>(s.points.size()));
  };
  for (const Section& s : sections) {
    // The union of interior knots, each as often as the section that has it most often.
    std::vector<Real> mine = interior(s), result;
    std::size_t a = 0, b = 0;
    while (a < merged.size() || b < mine.size()) {
      if (b == mine.size() || (a < merged.size() && merged[a] < mine[b] - kKnotTolerance)) result.push_back(merged[a++]);
      else if (a == merged.size() || mine[b] < merged[a] - kKnotTolerance) result.push_back(mine[b++]);
      else {
        result.push_back(merged[a++]);
        ++b;
      }
    }
    merged = std::move(result);
  }
  bool inserted = false;
  for (Section& s : sections) {
    curves::BSplineCore<SplineSurface<Rational>::kH> curve;
    curve.Def(name, order, s.knots, s.points);
    const std::vector<Real> mine = interior(s);
    std::size_t b = 0;
    for (const Real x : merged) {
      if (b < mine.size() && std::fabs(mine[b] - x) <= kKnotTolerance) {
        ++b;
        continue;
      }
      curve.InsertKnot(x);
      inserted = true;
    }
    s.knots = curve.Knots();
    s.points = curve.Points();
    // One knot vector for all, exactly (the inserted values are the merged ones already).
    std::copy(merged.begin(), merged.end(), s.knots.begin() + order);
  }
  const int cols = static_cast<int>(sections.front().points.size());
  std::vector<std::vector<P3d>> lines(static_cast<std::size_t>(cols));
  for (int j = 0; j < cols; ++j)
    for (const Section& s : sections) lines[j].push_back(this->FromH(s.points[j], true));
  auto pu = AveragedParameters(name, lines, choice, "sections");
  const int ku = std::min(continuity + 2, count);
  auto tu = curves::AveragedKnots(pu, ku);
  // Across the sections the surface interpolates their homogeneous control points, so the
  // parameter line u = u_k is section k exactly, weights included.
  std::vector<H> net(static_cast<std::size_t>(count * cols));
  for (int j = 0; j < cols; ++j) {
    std::vector<H> q;
    for (const Section& s : sections) q.push_back(s.points[j]);
    const auto d = curves::InterpolationPoints<SplineSurface<Rational>::kH>(name, q, pu, tu, ku);
    for (int i = 0; i < count; ++i) net[i * cols + j] = d[i];
  }
  const bool closed = std::all_of(sections.begin(), sections.end(), [](const Section& s) { return s.closed; });
  this->periodic_u_ = false;
  this->period_u_ = 0;
  this->periodic_v_ = closed;
  this->period_v_ = closed && !inserted ? cols - (order - 1) : 0;
  Finish(name, col, n1, n2, ku, order, std::move(tu), sections.front().knots, count, cols, std::move(net));
  params_u_ = std::move(pu);
  params_v_.clear();
}

template <bool Rational>
void BSplineSurf<Rational>::DefExtrusion(const Color& col, int n1, int n2, const NUBS3d& profile,
                                         const V3d& direction) {
  Extrude(col, n1, n2, FromCurve(profile), direction);
}

template <bool Rational>
void BSplineSurf<Rational>::DefExtrusion(const Color& col, int n1, int n2, const NURBS3d& profile,
                                         const V3d& direction)
  requires Rational
{
  Extrude(col, n1, n2, FromCurve(profile), direction);
}

template <bool Rational>
void BSplineSurf<Rational>::Extrude(const Color& col, int n1, int n2, const Section& profile, const V3d& d) {
  const std::string name = this->Name() + "::DefExtrusion";
  if (profile.points.empty()) throw Error(name + ": the profile curve is not defined");
  if (!(d.Length() > 0) || !std::isfinite(d.Length()))
    throw Error(name + ": the direction of extrusion must be a finite non-zero vector");
  const int cols = static_cast<int>(profile.points.size());
  std::vector<H> net(static_cast<std::size_t>(2 * cols));
  for (int j = 0; j < cols; ++j) {
    H h = profile.points[j];
    net[j] = h;
    // (w·(P + d), w) = (w·P, w) + w·(d, 0); a point at infinity stays one.
    const Real w = Rational ? h[SplineSurface<Rational>::kH - 1] : 1;
    h[0] += w * d.x;
    h[1] += w * d.y;
    h[2] += w * d.z;
    net[cols + j] = h;
  }
  this->periodic_u_ = false;
  this->period_u_ = 0;
  this->periodic_v_ = profile.closed;
  this->period_v_ = profile.closed ? cols - (profile.order - 1) : 0;
  params_u_.clear();
  params_v_.clear();
  Finish(name, col, n1, n2, 2, profile.order, {0, 0, 1, 1}, profile.knots, 2, cols, std::move(net));
}

template <bool Rational>
void BSplineSurf<Rational>::DefRevolution(const Color& col, int n1, int n2, const NUBS3d& meridian,
                                          const StrL3d& axis, Real angle)
  requires Rational
{
  if constexpr (Rational) {
    Revolve(col, n1, n2, FromCurve(meridian), axis, angle);
  }
}

template <bool Rational>
void BSplineSurf<Rational>::DefRevolution(const Color& col, int n1, int n2, const NURBS3d& meridian,
                                          const StrL3d& axis, Real angle)
  requires Rational
{
  if constexpr (Rational) {
    Revolve(col, n1, n2, FromCurve(meridian), axis, angle);
  }
}

template <bool Rational>
void BSplineSurf<Rational>::Revolve(const Color& col, int n1, int n2, const Section& meridian, const StrL3d& axis,
                                    Real angle)
  requires Rational
{
  // Clang 14 instantiates constrained members with the class (a bug); only the rational
  // surface has a body.
  if constexpr (Rational) {
    const std::string name = this->Name() + "::DefRevolution";
    if (meridian.points.empty()) throw Error(name + ": the meridian curve is not defined");
    if (!(angle > 0 && angle <= 360))
      throw Error(name + ": the angle of revolution must lie in (0°, 360°], got " + std::to_string(angle));
    constexpr int kH = SplineSurface<Rational>::kH;
    // Arcs of at most 90°, each a quadratic rational Bézier arc with middle weight cos(θ/2).
    const int arcs = angle <= 90 + 1e-9 ? 1 : angle <= 180 + 1e-9 ? 2 : angle <= 270 + 1e-9 ? 3 : 4;
    const Real step = Arc(angle) / arcs, middle = std::cos(step / 2);
    const bool full = angle == 360;
    const int rows = 2 * arcs + 1, cols = static_cast<int>(meridian.points.size());
    std::vector<H> net(static_cast<std::size_t>(rows * cols));
    const P3d s = axis.GetPoint();
    const V3d t = axis.GetDir();
    for (int j = 0; j < cols; ++j) {
      const H& h = meridian.points[j];
      const Real w = h[kH - 1];
      if (!(w > 0)) throw Error(name + ": meridian control point " + std::to_string(j) + " lies at infinity (weight 0)");
      const P3d p(h[0] / w, h[1] / w, h[2] / w);
      const P3d o = s + ((p - s) * t) * t;
      const V3d x = p - o;
      const Real r = x.Length();
      const V3d ex = r > 0 ? x / r : V3d(0, 0, 0), ey = t ^ ex;
      for (int i = 0; i < rows; ++i) {
        const bool corner = i % 2 == 0;
        const Real a = corner ? i / 2 * step : (i / 2 + 0.5) * step;
        const Real radius = corner ? r : r / middle;
        // Row 0 is the meridian itself; the last row of a full turn is row 0 again, bit for bit.
        P3d q = i == 0 || (full && i == rows - 1) ? p : o + radius * (std::cos(a) * ex + std::sin(a) * ey);
        const Real weight = corner ? w : w * middle;
        net[i * cols + j] = {q.x * weight, q.y * weight, q.z * weight, weight};
      }
    }
    std::vector<Real> tu = {0, 0, 0};
    for (int k = 1; k < arcs; ++k) tu.insert(tu.end(), {Real(k) / arcs, Real(k) / arcs});
    tu.insert(tu.end(), {1, 1, 1});
    this->periodic_u_ = false;
    this->period_u_ = 0;
    this->periodic_v_ = meridian.closed;
    this->period_v_ = meridian.closed ? cols - (meridian.order - 1) : 0;
    params_u_.clear();
    params_v_.clear();
    Finish(name, col, n1, n2, 3, meridian.order, std::move(tu), meridian.knots, rows, cols, std::move(net));
  }
}

template <bool Rational>
void BSplineSurf<Rational>::DefTorus(const Color& col, int n1, int n2, const P3d& center, Real R, Real r)
  requires Rational
{
  if constexpr (Rational) {
    if (!(r > 0) || !(R > r) || !std::isfinite(R))
      throw Error(this->Name() + "::DefTorus: the radii need 0 < r < R, got R = " + std::to_string(R) + ", r = " +
                  std::to_string(r));
    // The meridian circle about (R, 0, 0) in the xz-plane, counter-clockwise from its outer point:
    // nine points, the corners of its square with weight √2/2, knots in quarters.
    const Real s = std::sqrt(0.5);
    const Real x[9] = {1, 1, 0, -1, -1, -1, 0, 1, 1}, z[9] = {0, 1, 1, 1, 0, -1, -1, -1, 0};
    Section m;
    m.order = 3;
    m.knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
    for (int k = 0; k < 9; ++k) {
      const Real w = k % 2 ? s : 1;
      const P3d p = center + V3d(R + r * x[k], 0, r * z[k]);
      m.points.push_back({w * p.x, w * p.y, w * p.z, w});
    }
    Revolve(col, n1, n2, m, StrL3d(center, Zdir), 360);
  }
}

template <bool Rational>
void BSplineSurf<Rational>::DefSphere(const Color& col, int n1, int n2, const P3d& center, Real radius)
  requires Rational
{
  if constexpr (Rational) {
    if (!(radius > 0) || !std::isfinite(radius))
      throw Error(this->Name() + "::DefSphere: the radius must be positive, got " + std::to_string(radius));
    // The meridian half circle from the south pole through (r, 0, 0) to the north pole.
    const Real s = std::sqrt(0.5);
    const Real x[5] = {0, 1, 1, 1, 0}, z[5] = {-1, -1, 0, 1, 1};
    Section m;
    m.order = 3;
    m.knots = {0, 0, 0, 0.5, 0.5, 1, 1, 1};
    for (int k = 0; k < 5; ++k) {
      const Real w = k % 2 ? s : 1;
      const P3d p = center + V3d(radius * x[k], 0, radius * z[k]);
      m.points.push_back({w * p.x, w * p.y, w * p.z, w});
    }
    Revolve(col, n1, n2, m, StrL3d(center, Zdir), 360);
  }
}

template <bool Rational>
void BSplineSurf<Rational>::InsertKnotU(Real u) {
  this->CheckDefined("InsertKnotU");
  this->core_.InsertKnotU(u);
  this->period_u_ = 0;  // the rows no longer repeat, though the surface stays closed
  this->Changed();
}

template <bool Rational>
void BSplineSurf<Rational>::InsertKnotV(Real v) {
  this->CheckDefined("InsertKnotV");
  this->core_.InsertKnotV(v);
  this->period_v_ = 0;
  this->Changed();
}

template <bool Rational>
Real BSplineSurf<Rational>::GetKnotU(int i) const {
  if (i < 0 || i >= GetKnotNumU())
    throw Error(this->Name() + "::GetKnotU: index " + std::to_string(i) + " is not in 0 … " +
                std::to_string(GetKnotNumU() - 1));
  return this->core_.KnotsU()[static_cast<std::size_t>(i)];
}

template <bool Rational>
Real BSplineSurf<Rational>::GetKnotV(int j) const {
  if (j < 0 || j >= GetKnotNumV())
    throw Error(this->Name() + "::GetKnotV: index " + std::to_string(j) + " is not in 0 … " +
                std::to_string(GetKnotNumV() - 1));
  return this->core_.KnotsV()[static_cast<std::size_t>(j)];
}

template <bool Rational>
Real BSplineSurf<Rational>::BaseFunctionU(int i, Real u) const {
  this->CheckIndex(i, 0, "BaseFunctionU");
  return this->core_.BasisU(i, u);
}

template <bool Rational>
Real BSplineSurf<Rational>::BaseFunctionV(int j, Real v) const {
  this->CheckIndex(0, j, "BaseFunctionV");
  return this->core_.BasisV(j, v);
}

template class BSplineSurf<false>;
template class BSplineSurf<true>;

}  // namespace og::freeform
