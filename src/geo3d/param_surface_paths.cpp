// ParamSurface: curves traced on the surface — geodesics, lines of curvature, asymptotic lines —
// by Boost.Odeint's Dormand–Prince 5(4) with dense output, in the parameter plane.
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include <boost/numeric/odeint.hpp>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/drawing3d.h"
#include "og/geo3d/param_surface.h"

namespace og {

namespace odeint = boost::numeric::odeint;

const char* ToString(PathEnd end) {
  switch (end) {
    case PathEnd::Length: return "length reached";
    case PathEnd::Border: return "border of the domain";
    case PathEnd::Umbilic: return "umbilic";
    case PathEnd::Elliptic: return "elliptic point";
    case PathEnd::Singular: return "singular point";
  }
  return "";
}

void SurfacePath::Draw(const Color& col, ThinOrThick weight, Real offset) const {
  if (col.none || points.size() < 2) return;
  Style style{col, static_cast<float>(weight)};
  style.offset = static_cast<float>(offset < 0 ? 10 * DefaultOffset() : offset);
  CurrentFrame().AddPolyline(points, false, style);
}

namespace {

// Thrown by a right-hand side to end the path (an umbilic, an elliptic point, a singularity).
struct Stop {
  PathEnd why;
};

// The domain with its seams: parameters across a closed seam are wrapped, across an open border
// they end the path.
struct Domain {
  Real u1, u2, v1, v2;
  bool closed_u, closed_v;
  static Real Wrap(Real x, Real a, Real b) {
    const Real period = b - a;
    Real y = std::fmod(x - a, period);
    if (y < 0) y += period;
    return a + y;
  }
  P2d Wrapped(Real u, Real v) const {
    return P2d(closed_u ? Wrap(u, u1, u2) : u, closed_v ? Wrap(v, v1, v2) : v);
  }
  bool Inside(Real u, Real v) const {
    const Real su = 1e-12 * (u2 - u1), sv = 1e-12 * (v2 - v1);
    return (closed_u || (u >= u1 - su && u <= u2 + su)) && (closed_v || (v >= v1 - sv && v <= v2 + sv));
  }
};

// Integrates y' = rhs( y ) in arc length from 0 to |length|; y[0], y[1] are (u, v). Every accepted
// step (and points between, so that no chord is longer than a 200th of the length) goes to the
// path; at the border the last step is cut back to the border by bisection on the dense output.
template <std::size_t N, class Rhs>
void Trace(ParamSurface& surface, const Domain& domain, Rhs rhs, std::array<Real, N> y, Real length, Real tolerance,
           SurfacePath& path) {
  using State = std::array<Real, N>;
  auto system = [&](const State& x, State& dxdt, Real /*t*/) { rhs(x, dxdt); };
  auto record = [&](Real t, const State& x) {
    const P2d q = domain.Wrapped(x[0], x[1]);
    path.parameters.push_back(q);
    path.points.push_back(surface.Point(q.x, q.y));
    path.arc.push_back(t);
    // The unit tangent: from the velocity in the state (geodesics) or the field (the others).
    V2d velocity;
    if constexpr (N == 4) {
      velocity = V2d(x[2], x[3]);
    } else {
      State dx{};
      try {
        rhs(x, dx);
      } catch (...) {
      }
      velocity = V2d(dx[0], dx[1]);
    }
    const SurfaceDerivatives d = surface.Derivatives(q.x, q.y, false);
    const V3d tangent = velocity.x * d.su + velocity.y * d.sv;
    const Real length = tangent.Length();
    path.tangents.push_back(length > 0 ? tangent / length : (path.tangents.empty() ? V3d() : path.tangents.back()));
  };
  record(0, y);
  const Real total = std::fabs(length);
  if (!(total > 0)) return;
  auto stepper = odeint::make_dense_output(tolerance, tolerance, odeint::runge_kutta_dopri5<State>());
  const Real chord = total / 200;
  stepper.initialize(y, 0.0, std::min(chord, 1e-3 * total));
  State x;
  int steps = 0;
  try {
    while (stepper.current_time() < total) {
      const auto [ta, tb] = stepper.do_step(system);
      // Steps that shrink to nothing: the field turns on the spot (an umbilic, a singularity).
      if (++steps > 200000 || tb - ta < 1e-10 * total) {
        path.end = PathEnd::Singular;
        return;
      }
      const Real end = std::min(tb, total);
      const int pieces = std::max(1, static_cast<int>(std::ceil((end - ta) / chord)));
      for (int k = 1; k <= pieces; ++k) {
        const Real t = ta + (end - ta) * k / pieces;
        stepper.calc_state(t, x);
        if (!domain.Inside(x[0], x[1])) {
          // Bisect for the crossing between the last inside point and t.
          Real lo = path.arc.back(), hi = t;
          for (int i = 0; i < 60; ++i) {
            const Real mid = 0.5 * (lo + hi);
            stepper.calc_state(mid, x);
            (domain.Inside(x[0], x[1]) ? lo : hi) = mid;
          }
          stepper.calc_state(lo, x);
          if (lo > path.arc.back()) record(lo, x);
          path.end = PathEnd::Border;
          return;
        }
        record(t, x);
      }
    }
  } catch (const Stop& stop) {
    path.end = stop.why;
    return;
  } catch (const Error&) {
    path.end = PathEnd::Singular;
    return;
  }
  path.end = PathEnd::Length;
}

// su, sv, the metric and the Christoffel symbols Γ^k_ij at a point: x_ij · x_l = Γ^k_ij g_kl.
struct Connection {
  V3d su, sv;
  Real E = 0, F = 0, G = 0;
  V2d uu, uv, vv;  // (Γ^u_ij, Γ^v_ij)
};

Connection ConnectionAt(ParamSurface& s, Real u, Real v) {
  const SurfaceDerivatives d = s.Derivatives(u, v);
  Connection c;
  c.su = d.su;
  c.sv = d.sv;
  c.E = d.su * d.su;
  c.F = d.su * d.sv;
  c.G = d.sv * d.sv;
  const Real det = c.E * c.G - c.F * c.F;
  if (!(det > 1e-28 * c.E * c.G) || !std::isfinite(det)) throw Stop{PathEnd::Singular};
  auto solve = [&](const V3d& x) {
    const Real a = x * d.su, b = x * d.sv;
    return V2d((c.G * a - c.F * b) / det, (c.E * b - c.F * a) / det);
  };
  c.uu = solve(d.suu);
  c.uv = solve(d.suv);
  c.vv = solve(d.svv);
  return c;
}

Domain DomainOf(ParamSurface& s) { return Domain{s.u1, s.u2, s.v1, s.v2, s.IsClosedInU(), s.IsClosedInV()}; }

void CheckStart(ParamSurface& s, const char* method, const P2d& start, Real length) {
  if (!std::isfinite(start.x) || !std::isfinite(start.y) || !std::isfinite(length))
    throw Error(s.Name() + "::" + method + ": the start point and the length must be finite");
  if (start.x < s.u1 || start.x > s.u2 || start.y < s.v1 || start.y > s.v2)
    throw Error(s.Name() + "::" + method + ": the start (" + std::to_string(start.x) + ", " + std::to_string(start.y) +
                ") lies outside the parameter domain");
}

}  // namespace

SurfacePath ParamSurface::Geodesic(const P2d& start, const V2d& direction, Real length, Real tolerance) {
  CheckStart(*this, "Geodesic", start, length);
  if (!(direction.Length() > 0) || !std::isfinite(direction.Length()))
    throw Error(Name() + "::Geodesic: the start direction (du, dv) must not be zero");
  Connection c0;
  try {
    c0 = ConnectionAt(*this, start.x, start.y);
  } catch (const Stop&) {
    throw Error(Name() + "::Geodesic: the surface is singular (su × sv = 0) or not finite at the start");
  }
  const Real speed = (direction.x * c0.su + direction.y * c0.sv).Length();
  if (!(speed > 0)) throw Error(Name() + "::Geodesic: the start direction is singular on the surface");
  const Real sign = length < 0 ? -1 : 1;
  const V2d w = (sign / speed) * direction;  // unit speed in space
  const Domain domain = DomainOf(*this);
  SurfacePath path;
  auto rhs = [&](const std::array<Real, 4>& y, std::array<Real, 4>& dy) {
    const P2d q = domain.Wrapped(y[0], y[1]);
    const Connection c = ConnectionAt(*this, q.x, q.y);
    const Real a = y[2], b = y[3];
    dy[0] = a;
    dy[1] = b;
    dy[2] = -(c.uu.x * a * a + 2 * c.uv.x * a * b + c.vv.x * b * b);
    dy[3] = -(c.uu.y * a * a + 2 * c.uv.y * a * b + c.vv.y * b * b);
  };
  Trace<4>(*this, domain, rhs, {start.x, start.y, w.x, w.y}, length, tolerance, path);
  return path;
}

namespace {

// A direction field of the surface (two opposite unit vectors at each point) made into a vector
// field by keeping the side of the heading, the direction of the last accepted step.
template <class Field>
SurfacePath FollowField(ParamSurface& s, const P2d& start, Real length, Real tolerance, Field field) {
  const Domain domain = DomainOf(s);
  SurfacePath path;
  V2d heading;
  try {
    heading = field(start.x, start.y);
  } catch (const Stop& stop) {  // no direction at the start itself
    path.parameters.push_back(start);
    path.points.push_back(s.Point(start.x, start.y));
    path.tangents.push_back(V3d(0, 0, 0));
    path.arc.push_back(0);
    path.end = stop.why;
    return path;
  }
  if (length < 0) heading = -1.0 * heading;
  auto rhs = [&](const std::array<Real, 2>& y, std::array<Real, 2>& dy) {
    const P2d q = domain.Wrapped(y[0], y[1]);
    V2d p = field(q.x, q.y);
    if (p * heading < 0) p = -1.0 * p;
    dy[0] = p.x;
    dy[1] = p.y;
  };
  // Trace in pieces of 1/200 of the length, so the heading follows the field.
  std::array<Real, 2> y{start.x, start.y};
  const Real total = std::fabs(length), piece = total / 200;
  SurfacePath part;
  Trace<2>(s, domain, rhs, y, 0, tolerance, path);  // the start point
  for (int k = 0; k < 200; ++k) {
    part = SurfacePath();
    Trace<2>(s, domain, rhs, {path.parameters.back().x, path.parameters.back().y}, piece, tolerance, part);
    const Real offset = path.arc.back();
    for (std::size_t i = 1; i < part.points.size(); ++i) {
      path.parameters.push_back(part.parameters[i]);
      path.points.push_back(part.points[i]);
      path.tangents.push_back(part.tangents[i]);
      path.arc.push_back(offset + part.arc[i]);
    }
    path.end = part.end;
    if (part.end != PathEnd::Length || part.parameters.size() < 2) break;
    const std::size_t n = part.parameters.size();
    const V2d step = part.parameters[n - 1] - part.parameters[n - 2];
    if (step.Length() > 0 && step.Length() < 0.5 * (domain.u2 - domain.u1)) heading = step;
  }
  return path;
}

// The principal curvatures where a path is; a point where they have no meaning ends the path.
PrincipalCurvature PrincipalOrStop(ParamSurface& s, Real u, Real v) {
  try {
    return s.Principal(u, v);
  } catch (const Error&) {
    throw Stop{PathEnd::Singular};
  }
}

}  // namespace

SurfacePath ParamSurface::CurvatureLine(const P2d& start, int family, Real length, Real tolerance) {
  CheckStart(*this, "CurvatureLine", start, length);
  if (family != 1 && family != 2) throw Error(Name() + "::CurvatureLine: the family is 1 or 2");
  return FollowField(*this, start, length, tolerance, [&](Real u, Real v) {
    const PrincipalCurvature k = PrincipalOrStop(*this, u, v);
    // Near an umbilic the directions turn ever faster: stop within 1e-4 (relative) of it.
    if (!(k.k1 - k.k2 > 1e-4 * (std::fabs(k.k1) + std::fabs(k.k2)) + 1e-12)) throw Stop{PathEnd::Umbilic};
    return family == 1 ? k.p1 : k.p2;
  });
}

SurfacePath ParamSurface::AsymptoticLine(const P2d& start, int family, Real length, Real tolerance) {
  CheckStart(*this, "AsymptoticLine", start, length);
  if (family != 1 && family != 2) throw Error(Name() + "::AsymptoticLine: the family is 1 or 2");
  return FollowField(*this, start, length, tolerance, [&](Real u, Real v) {
    const PrincipalCurvature k = PrincipalOrStop(*this, u, v);
    const Real scale = std::fabs(k.k1) + std::fabs(k.k2);
    if (!(scale > 1e-12)) throw Stop{PathEnd::Umbilic};  // a flat point: every direction is asymptotic
    if (k.k2 > 1e-12 * scale || k.k1 < -1e-12 * scale) throw Stop{PathEnd::Elliptic};  // K > 0
    // Euler: k1 cos²θ + k2 sin²θ = 0.
    const Real theta = std::atan2(std::sqrt(std::max(k.k1, Real(0))), std::sqrt(-std::min(k.k2, Real(0))));
    const Real c = std::cos(theta), s = std::sin(theta);
    return family == 1 ? c * k.p1 + s * k.p2 : c * k.p1 - s * k.p2;
  });
}

}  // namespace og
