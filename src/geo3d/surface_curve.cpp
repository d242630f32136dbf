#include "og/geo3d/surface_curve.h"

#include <cmath>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/drawing3d.h"

namespace og {

void SurfaceCurve::Def(const Color& col, ParamSurface& surface, ParameterFunction uv, int n, Real t1, Real t2) {
  if (!uv) throw Error("SurfaceCurve::Def: the parameter function is empty");
  ParamCurve3d::Def(col, n, t1, t2);
  surface_ = &surface;
  uv_ = std::move(uv);
}

void SurfaceCurve::Def(const Color& col, ParamSurface& surface, int n, Real t1, Real t2) {
  ParamCurve3d::Def(col, n, t1, t2);
  surface_ = &surface;
  uv_ = nullptr;
}

P2d SurfaceCurve::ParameterPoint(Real t) {
  if (!uv_) throw Error("SurfaceCurve::ParameterPoint: no parameter function (Def it, or override ParameterPoint)");
  return uv_(t);
}

P3d SurfaceCurve::CurvePoint(Real t) {
  if (!surface_) throw Error("SurfaceCurve::CurvePoint: the curve has no surface (call Def first)");
  const P2d q = ParameterPoint(t);
  return surface_->Point(q.x, q.y);
}

Real SurfaceCurve::NormalCurvature(Real t) {
  const P2d q = ParameterPoint(t);
  const V3d n = surface_->Normal(q.x, q.y);
  const V3d d1 = FirstDerivative(t), d2 = SecondDerivative(t);
  const Real speed2 = d1 * d1;
  if (!(speed2 > 0)) throw Error("SurfaceCurve::NormalCurvature: the curve is singular at t = " + std::to_string(t));
  return (d2 * n) / speed2;
}

Real SurfaceCurve::GeodesicCurvature(Real t) {
  const P2d q = ParameterPoint(t);
  const V3d n = surface_->Normal(q.x, q.y);
  const V3d d1 = FirstDerivative(t), d2 = SecondDerivative(t);
  const Real speed = d1.Length();
  if (!(speed > 0)) throw Error("SurfaceCurve::GeodesicCurvature: the curve is singular at t = " + std::to_string(t));
  return (n * (d1 ^ d2)) / (speed * speed * speed);
}

void SurfaceCurve::DrawOnSurface(ThinOrThick weight, Real offset) const {
  if (color_.none) return;
  Style style{color_, static_cast<float>(weight)};
  style.offset = static_cast<float>(offset < 0 ? 10 * DefaultOffset() : offset);
  std::vector<P3d> piece;
  auto flush = [&] {
    if (piece.size() >= 2) CurrentFrame().AddPolyline(piece, false, style);
    piece.clear();
  };
  for (const P3d& p : Refined()) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) piece.push_back(p);
    else flush();
  }
  flush();
}

}  // namespace og
