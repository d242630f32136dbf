#include "og/geo3d/polar_developable.h"

#include <cmath>
#include <limits>
#include <string>

#include "og/core/error.h"

namespace og {

namespace {

const P3d kGap(std::numeric_limits<Real>::quiet_NaN(), std::numeric_limits<Real>::quiet_NaN(),
               std::numeric_limits<Real>::quiet_NaN());

// The generator of a frame developable at u: a point and a unit direction, and the surface normal.
struct Ruling {
  P3d base;
  V3d dir, normal;
  bool ok = false;
};

Ruling PolarRuling(ParamCurve3d& c, Real u) {
  Ruling r;
  try {
    V3d t, n, b;
    c.FrenetFrame(u, t, n, b);
    r.base = c.CurvePoint(u) + c.RadiusOfCurvature(u) * n;
    r.dir = b;
    r.normal = t;
    r.ok = true;
  } catch (const Error&) {
  }
  return r;
}

Ruling RectifyingRuling(ParamCurve3d& c, Real u) {
  Ruling r;
  try {
    V3d t, n, b;
    c.FrenetFrame(u, t, n, b);
    const V3d d = c.Torsion(u) * t + c.Curvature(u) * b;  // the Darboux vector
    r.base = c.CurvePoint(u);
    r.dir = d.Normalized();
    r.normal = n;
    r.ok = true;
  } catch (const Error&) {
  }
  return r;
}

template <class RulingOf>
void Grid(ParamCurve3d& c, RulingOf ruling, std::span<const Real> us, std::span<const Real> vs, P3d* points, V3d* normals) {
  std::size_t k = 0;
  for (const Real u : us) {
    const Ruling r = ruling(c, u);
    for (const Real v : vs) {
      points[k] = r.ok ? r.base + v * r.dir : kGap;
      if (normals) normals[k] = r.ok ? r.normal : V3d(0, 0, 0);
      ++k;
    }
  }
}

void Check(ParamCurve3d* curve, const char* who) {
  if (!curve) throw Error(std::string(who) + ": the surface is not defined (Def)");
}

}  // namespace

void PolarDevelopable::Def(const Color& col, ParamCurve3d& curve, int n1, int n2, Real a, Real b) {
  curve_ = &curve;
  ParamSurface::Def(col, n1, n2, curve.u1, curve.u2, a, b);
}

P3d PolarDevelopable::SurfacePoint(Real u, Real v) {
  Check(curve_, "PolarDevelopable");
  const Ruling r = PolarRuling(*curve_, u);
  return r.ok ? r.base + v * r.dir : kGap;
}

V3d PolarDevelopable::NormalVector(Real u, Real) {
  Check(curve_, "PolarDevelopable");
  const Ruling r = PolarRuling(*curve_, u);
  return r.ok ? r.normal : V3d(0, 0, 0);
}

void PolarDevelopable::GridPoints(std::span<const Real> us, std::span<const Real> vs, P3d* points, V3d* normals) {
  Check(curve_, "PolarDevelopable");
  Grid(*curve_, PolarRuling, us, vs, points, normals);
}

void RectifyingDevelopable::Def(const Color& col, ParamCurve3d& curve, int n1, int n2, Real a, Real b) {
  curve_ = &curve;
  ParamSurface::Def(col, n1, n2, curve.u1, curve.u2, a, b);
}

P3d RectifyingDevelopable::SurfacePoint(Real u, Real v) {
  Check(curve_, "RectifyingDevelopable");
  const Ruling r = RectifyingRuling(*curve_, u);
  return r.ok ? r.base + v * r.dir : kGap;
}

V3d RectifyingDevelopable::NormalVector(Real u, Real) {
  Check(curve_, "RectifyingDevelopable");
  const Ruling r = RectifyingRuling(*curve_, u);
  return r.ok ? r.normal : V3d(0, 0, 0);
}

void RectifyingDevelopable::GridPoints(std::span<const Real> us, std::span<const Real> vs, P3d* points, V3d* normals) {
  Check(curve_, "RectifyingDevelopable");
  Grid(*curve_, RectifyingRuling, us, vs, points, normals);
}

}  // namespace og
