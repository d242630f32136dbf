#include "og/freeform/path_surface.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "og/core/error.h"
#include "og/core/finite.h"
#include "og/core/ridders.h"
#include "og/geo3d/regular_unit_normal.h"

namespace og {

namespace {

std::string Num(Real x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// v turned about the unit axis t by the angle a (Rodrigues).
V3d Turn(const V3d& v, const V3d& t, Real a) {
  const Real c = std::cos(a), s = std::sin(a);
  return c * v + s * (t ^ v) + ((1 - c) * (t * v)) * t;
}

// One step of the double reflection method: the frame normal r0 at (x0, t0) carried to (x1, t1)
// by the reflection in the bisector plane of x0 x1 and then the one that takes the reflected
// tangent to t1 (Wang, Jüttler, Zheng, Liu 2008, fourth order).
V3d DoubleReflection(const P3d& x0, const V3d& t0, const V3d& r0, const P3d& x1, const V3d& t1) {
  const V3d v1 = x1 - x0;
  const Real c1 = v1 * v1;
  V3d r = r0, t = t0;
  if (c1 > 0) {
    r = r0 - (2 / c1 * (v1 * r0)) * v1;
    t = t0 - (2 / c1 * (v1 * t0)) * v1;
  }
  const V3d v2 = t1 - t;
  const Real c2 = v2 * v2;
  if (c2 > 0) r = r - (2 / c2 * (v2 * r)) * v2;
  // Rounding only: keep it a unit vector normal to t1.
  r = r - (r * t1) * t1;
  return r / r.Length();
}

// A polyline as a curve: point k (1-based) at v = k, straight between.
class PolylineCurve : public ParamCurve3d {
 public:
  explicit PolylineCurve(std::vector<P3d> points) : points_(std::move(points)) {
    Def(Black, static_cast<int>(points_.size()), 1, static_cast<Real>(points_.size()));
  }
  P3d CurvePoint(Real v) override {
    const int k = Segment(v);
    const Real f = v - 1 - k;
    return points_[k] + f * (points_[k + 1] - points_[k]);
  }
  V3d FirstDerivative(Real v) override {
    const int k = Segment(v);
    return points_[k + 1] - points_[k];
  }
  V3d SecondDerivative(Real) override { return V3d(0, 0, 0); }
  V3d ThirdDerivative(Real) override { return V3d(0, 0, 0); }

 private:
  // The segment from point k + 1 to k + 2 (0-based k) holding v; the next one at a corner.
  int Segment(Real v) const {
    const int last = static_cast<int>(points_.size()) - 2;
    if (!(v >= 1)) return 0;
    return std::min(last, static_cast<int>(std::floor(v - 1)));
  }
  std::vector<P3d> points_;
};

}  // namespace

void PathSurface::CheckDefined(const char* what) const {
  if (!profile_) throw Error(std::string("PathSurface::") + what + ": the surface is not defined (call Def first)");
}

void PathSurface::Def(const Color& col, int n1, int n2, ParamCurve3d& path, ParamCurve3d& profile, SweepFrame frame,
                      Real twist, Real end_scale, int frames) {
  owned_profile_.reset();
  DefPath("PathSurface::Def", col, n1, n2, path, profile, frame, twist, end_scale, frames);
}

void PathSurface::Def(const Color& col, int n1, int n2, ParamCurve3d& path, const L3d& profile, SweepFrame frame,
                      Real twist, Real end_scale, int frames) {
  if (profile.Size() < 2)
    throw Error("PathSurface::Def: a polyline profile needs at least 2 points, got " + std::to_string(profile.Size()));
  for (const P3d& p : profile.Points())
    if (!Finite(p)) throw Error("PathSurface::Def: a point of the polyline profile is not finite");
  auto polyline = std::make_shared<PolylineCurve>(profile.Points());
  DefPath("PathSurface::Def", col, n1, n2, path, *polyline, frame, twist, end_scale, frames);
  owned_profile_ = std::move(polyline);
}

void PathSurface::DefPath(const char* name, const Color& col, int n1, int n2, ParamCurve3d& path,
                          ParamCurve3d& profile, SweepFrame frame, Real twist, Real end_scale, int frames) {
  const std::string n = name;
  if (frames < 2) throw Error(n + ": at least 2 frames are needed, got " + std::to_string(frames));
  if (!(end_scale > 0) || !std::isfinite(end_scale))
    throw Error(n + ": the end scale must be positive, got " + Num(end_scale));
  if (!std::isfinite(twist)) throw Error(n + ": the twist is not finite");
  const Real a = path.u1, b = path.u2;
  // Sample the path: points, unit tangents, curvature; refuse what no frame can follow.
  std::vector<P3d> x(static_cast<std::size_t>(frames));
  std::vector<V3d> t(x.size()), d1(x.size()), d2(x.size());
  Real extent = 0;
  for (int i = 0; i < frames; ++i) {
    const Real u = a + (b - a) * i / (frames - 1);
    x[i] = path.CurvePoint(u);
    d1[i] = path.FirstDerivative(u);
    d2[i] = path.SecondDerivative(u);
    if (!Finite(x[i]) || !std::isfinite(d1[i].Length()) || !std::isfinite(d2[i].Length()))
      throw Error(n + ": the path is not finite at u = " + Num(u));
    extent = std::max(extent, x[i].Distance(x[0]));
  }
  const Real typical_speed = std::max(extent, 1e-300) / (b - a);
  Real max_curvature = 0, max_curvature_u = a;
  for (int i = 0; i < frames; ++i) {
    const Real u = a + (b - a) * i / (frames - 1), speed = d1[i].Length();
    if (!(speed > 1e-9 * typical_speed))
      throw Error(n + ": the path's tangent vanishes at u = " + Num(u) + "; a sweep needs a regular path");
    t[i] = d1[i] / speed;
    const V3d binormal = d1[i] ^ d2[i];
    const Real curvature = binormal.Length() / (speed * speed * speed);
    // Straight where the radius of curvature exceeds a million times the path's size.
    if (frame == FRENET_FRAME && !(curvature * std::max(extent, 1e-300) > 1e-6))
      throw Error(n + ": the Frenet frame is undefined where the path is straight (curvature 0 at u = " + Num(u) +
                  "); use ROTATION_MINIMIZING_FRAME");
    if (curvature > max_curvature) {
      max_curvature = curvature;
      max_curvature_u = u;
    }
  }
  ParamSurface::Def(col, n1, n2, a, b, profile.u1, profile.u2);
  kind_ = Kind::kPath;
  frame_ = frame;
  path_ = &path;
  profile_ = &profile;
  twist_ = twist;
  end_scale_ = end_scale;
  twist_rate_ = Arc(twist) / (b - a);
  scale_rate_ = (end_scale - 1) / (b - a);
  min_radius_ = max_curvature > 0 ? 1 / max_curvature : std::numeric_limits<Real>::infinity();
  min_radius_u_ = max_curvature_u;
  // The rotation-minimizing frames: from the principal normal at the start (any normal when the
  // path starts straight), one double reflection a step.
  V3d r0;
  const V3d b0 = d1[0] ^ d2[0];
  if (b0.Length() > 1e-10 * d1[0].Length() * d2[0].Length() && d2[0].Length() > 0) {
    r0 = (b0.Normalized() ^ t[0]).Normalized();
  } else {
    const V3d axis = std::fabs(t[0].x) < 0.6 ? Xdir : std::fabs(t[0].y) < 0.6 ? Ydir : Zdir;
    r0 = (axis - (axis * t[0]) * t[0]).Normalized();
  }
  sample_x_ = x;
  sample_t_ = t;
  sample_r_.assign(x.size(), r0);
  for (int i = 1; i < frames; ++i) sample_r_[i] = DoubleReflection(x[i - 1], t[i - 1], sample_r_[i - 1], x[i], t[i]);
  // A closed path: the frame comes back turned by the holonomy; turning it back uniformly along
  // the path closes the surface.
  path_closed_ = x.back().Distance(x.front()) <= 1e-9 * std::max(extent, 1e-300) && t.back() * t.front() > 1 - 1e-12;
  holonomy_ = 0;
  spread_rate_ = 0;
  if (path_closed_ && frame == ROTATION_MINIMIZING_FRAME) {
    const V3d& r_end = sample_r_.back();
    holonomy_ = std::atan2((t[0] ^ r0) * r_end, r0 * r_end);
    spread_rate_ = -holonomy_ / (b - a);
  }
}

void PathSurface::DefMotion(Kind kind, const Color& col, int n1, int n2, ParamCurve3d& profile, Real lo, Real hi) {
  ParamSurface::Def(col, n1, n2, lo, hi, profile.u1, profile.u2);
  owned_profile_.reset();
  kind_ = kind;
  path_ = nullptr;
  profile_ = &profile;
  twist_rate_ = spread_rate_ = scale_rate_ = twist_ = 0;
  end_scale_ = 1;
  holonomy_ = 0;
  path_closed_ = false;
  min_radius_ = std::numeric_limits<Real>::infinity();
  sample_x_.clear();
  sample_t_.clear();
  sample_r_.clear();
}

void PathSurface::DefExtrusion(const Color& col, int n1, int n2, ParamCurve3d& profile, const V3d& direction) {
  if (!(direction.Length() > 0) || !std::isfinite(direction.Length()))
    throw Error("PathSurface::DefExtrusion: the direction must be a finite non-zero vector");
  DefMotion(Kind::kExtrusion, col, n1, n2, profile, 0, 1);
  direction_ = direction;
}

void PathSurface::DefRevolution(const Color& col, int n1, int n2, ParamCurve3d& profile, const StrL3d& axis,
                                Real angle) {
  if (!(angle > 0 && angle <= 360))
    throw Error("PathSurface::DefRevolution: the angle must lie in (0°, 360°], got " + Num(angle));
  DefMotion(Kind::kRevolution, col, n1, n2, profile, 0, Arc(angle));
  axis_point_ = axis.GetPoint();
  axis_dir_ = axis.GetDir();
  pitch_ = 0;
  path_closed_ = angle == 360;
}

void PathSurface::DefHelical(const Color& col, int n1, int n2, ParamCurve3d& profile, const StrL3d& axis, Real pitch,
                             Real angle) {
  if (!std::isfinite(pitch)) throw Error("PathSurface::DefHelical: the pitch is not finite");
  if (!(angle != 0) || !std::isfinite(angle))
    throw Error("PathSurface::DefHelical: the angle must be finite and not zero, got " + Num(angle));
  const Real lo = std::min(0.0, Arc(angle)), hi = std::max(0.0, Arc(angle));
  DefMotion(Kind::kHelical, col, n1, n2, profile, lo, hi);
  axis_point_ = axis.GetPoint();
  axis_dir_ = axis.GetDir();
  pitch_ = pitch;
}

V3d PathSurface::RotationMinimizingNormal(Real u, const P3d& x, const V3d& t) const {
  const int frames = static_cast<int>(sample_r_.size());
  const Real f = (u - u1) / (u2 - u1) * (frames - 1);
  const int i = std::clamp(static_cast<int>(std::floor(f)), 0, frames - 2);
  return DoubleReflection(sample_x_[i], sample_t_[i], sample_r_[i], x, t);
}

PathSurface::Motion PathSurface::MotionAt(Real u, int order) {
  Motion m;
  MovingFrame& f = m.f;
  switch (kind_) {
    case Kind::kExtrusion:
      f = {Origin + u * direction_, Xdir, Ydir, Zdir, 1};
      m.d_origin = direction_;
      return m;
    case Kind::kRevolution:
    case Kind::kHelical: {
      // p ↦ a + R(u)(p − a) + pitch·u·t: the frame is R(u), its origin a − R(u) a + pitch·u·t.
      const V3d& t = axis_dir_;
      const V3d q = -Turn(axis_point_.ToVector(), t, u);
      f = {axis_point_ + q + (pitch_ * u) * t, Turn(Xdir, t, u), Turn(Ydir, t, u), Turn(Zdir, t, u), 1};
      m.omega = t;
      m.d_origin = (t ^ q) + pitch_ * t;
      m.dd_origin = t ^ (t ^ q);
      return m;
    }
    case Kind::kPath: break;
  }
  ParamCurve3d& c = *path_;
  const P3d x = c.CurvePoint(u);
  const V3d d1 = c.FirstDerivative(u);
  const Real speed = d1.Length();
  const V3d t = d1 / speed;
  const bool frenet = frame_ == FRENET_FRAME;
  V3d d2, d3;
  if (frenet || order >= 1) d2 = c.SecondDerivative(u);
  if ((frenet && order >= 1) || order >= 2) d3 = c.ThirdDerivative(u);
  V3d r;
  if (frenet) r = ((d1 ^ d2).Normalized() ^ t).Normalized();  // the principal normal
  else r = RotationMinimizingNormal(u, x, t);
  const Real phi = (twist_rate_ + spread_rate_) * (u - u1), phi_rate = twist_rate_ + spread_rate_;
  const V3d e1 = std::cos(phi) * r + std::sin(phi) * (t ^ r);
  f = {x, e1, t ^ e1, t, 1 + scale_rate_ * (u - u1)};
  if (order < 1) return m;
  // d/du of the tangent; the rotation-minimizing frame turns with ω = T × T′ (no component about
  // T), the Frenet frame adds the torsion's turn τ|C′| T.
  const V3d dt = (d2 - (d2 * t) * t) / speed;
  auto torsion_rate = [&](const V3d& a1, const V3d& a2, const V3d& a3) {
    const V3d b = a1 ^ a2;
    return (b * a3) / (b * b) * a1.Length();
  };
  const Real g = frenet ? torsion_rate(d1, d2, d3) : 0;
  m.omega = (t ^ dt) + (g + phi_rate) * t;
  m.d_origin = d1;
  m.d_scale = scale_rate_;
  if (order < 2) return m;
  const Real ds = d2 * t, dds = d3 * t + d2 * dt;
  const V3d ddt = (d3 - dds * t - 2 * ds * dt) / speed;
  m.d_omega = (t ^ ddt) + (g + phi_rate) * dt;
  if (frenet) {
    const Real dg = RiddersLimit<Real>(
        [&](Real h) {
          auto at = [&](Real w) { return torsion_rate(c.FirstDerivative(w), c.SecondDerivative(w), c.ThirdDerivative(w)); };
          return (at(u + h) - at(u - h)) / (2 * h);
        },
        1e-2 * (u2 - u1));
    m.d_omega += dg * t;
  }
  m.dd_origin = d2;
  return m;
}

MovingFrame PathSurface::FrameAt(Real u) {
  CheckDefined("FrameAt");
  return MotionAt(u, 0).f;
}

V3d PathSurface::AngularVelocity(Real u) {
  CheckDefined("AngularVelocity");
  return MotionAt(u, 1).omega;
}

P3d PathSurface::SurfacePoint(Real u, Real v) {
  CheckDefined("SurfacePoint");
  const MovingFrame f = MotionAt(u, 0).f;
  const P3d p = profile_->CurvePoint(v);
  return f.origin + f.scale * (p.x * f.e1 + p.y * f.e2 + p.z * f.e3);
}

// With L = x e1 + y e2 + z e3 and e_k′ = ω × e_k: S = o + s L, S_u = o′ + s′ L + s ω × L,
// S_v = s (x′ e1 + y′ e2 + z′ e3), and so on.
void PathSurface::FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) {
  CheckDefined("FirstDerivatives");
  const Motion m = MotionAt(u, 1);
  const MovingFrame& f = m.f;
  const P3d p = profile_->CurvePoint(v);
  const V3d dp = profile_->FirstDerivative(v);
  const V3d l = p.x * f.e1 + p.y * f.e2 + p.z * f.e3;
  su = m.d_origin + m.d_scale * l + f.scale * (m.omega ^ l);
  sv = f.scale * (dp.x * f.e1 + dp.y * f.e2 + dp.z * f.e3);
}

void PathSurface::SecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv) {
  CheckDefined("SecondDerivatives");
  const Motion m = MotionAt(u, 2);
  const MovingFrame& f = m.f;
  const P3d p = profile_->CurvePoint(v);
  const V3d dp = profile_->FirstDerivative(v), ddp = profile_->SecondDerivative(v);
  const V3d l = p.x * f.e1 + p.y * f.e2 + p.z * f.e3;
  const V3d lv = dp.x * f.e1 + dp.y * f.e2 + dp.z * f.e3;
  suu = m.dd_origin + 2 * m.d_scale * (m.omega ^ l) + f.scale * ((m.d_omega ^ l) + (m.omega ^ (m.omega ^ l)));
  suv = m.d_scale * lv + f.scale * (m.omega ^ lv);
  svv = f.scale * (ddp.x * f.e1 + ddp.y * f.e2 + ddp.z * f.e3);
}

bool PathSurface::ClosesInU() const {
  if (!profile_ || !path_closed_) return false;
  if (kind_ == Kind::kRevolution) return true;
  const Real turns = twist_ / 360;
  return kind_ == Kind::kPath && end_scale_ == 1 && std::fabs(turns - std::round(turns)) < 1e-12;
}

bool PathSurface::ClosesInV() const {
  if (!profile_) return false;
  const P3d a = profile_->CurvePoint(profile_->u1), b = profile_->CurvePoint(profile_->u2);
  const P3d m = profile_->CurvePoint(0.5 * (profile_->u1 + profile_->u2));
  return a.Distance(b) <= 1e-12 * std::max(a.Distance(m), 1e-300);
}

void PathSurface::GridPoints(std::span<const Real> us, std::span<const Real> vs, P3d* points, V3d* normals) {
  CheckDefined("GridPoints");
  const std::size_t nu = us.size(), nv = vs.size();
  if (nu == 0 || nv == 0) return;
  std::vector<P3d> p(nv);
  std::vector<V3d> dp(normals ? nv : 0);
  for (std::size_t j = 0; j < nv; ++j) {
    p[j] = profile_->CurvePoint(vs[j]);
    if (normals) dp[j] = profile_->FirstDerivative(vs[j]);
  }
  for (std::size_t i = 0; i < nu; ++i) {
    const Motion m = MotionAt(us[i], normals ? 1 : 0);
    const MovingFrame& f = m.f;
    for (std::size_t j = 0; j < nv; ++j) {
      const V3d l = p[j].x * f.e1 + p[j].y * f.e2 + p[j].z * f.e3;
      points[i * nv + j] = f.origin + f.scale * l;
      if (!normals) continue;
      const V3d su = m.d_origin + m.d_scale * l + f.scale * (m.omega ^ l);
      const V3d sv = f.scale * (dp[j].x * f.e1 + dp[j].y * f.e2 + dp[j].z * f.e3);
      V3d n;
      normals[i * nv + j] = RegularUnitNormal(su, sv, n) ? n : NormalVector(us[i], vs[j]);
    }
  }
  // A closed sweep's seam, bit for bit, when the grid spans the domain.
  auto at = [](Real x, Real end, Real lo, Real hi) { return std::fabs(x - end) <= 1e-12 * (hi - lo); };
  if (ClosesInU() && nu > 1 && at(us.front(), u1, u1, u2) && at(us.back(), u2, u1, u2))
    for (std::size_t j = 0; j < nv; ++j) {
      points[(nu - 1) * nv + j] = points[j];
      if (normals) normals[(nu - 1) * nv + j] = normals[j];
    }
  if (ClosesInV() && nv > 1 && at(vs.front(), v1, v1, v2) && at(vs.back(), v2, v1, v2))
    for (std::size_t i = 0; i < nu; ++i) {
      points[i * nv + nv - 1] = points[i * nv];
      if (normals) normals[i * nv + nv - 1] = normals[i * nv];
    }
}

}  // namespace og
