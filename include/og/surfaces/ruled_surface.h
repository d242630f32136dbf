/// RuledSurface: a surface swept by a moving straight line — the user writes DirectrixPoint( u )
/// and DirectionVector( u ), and SurfacePoint( u, v ) is DirectrixPoint( u ) + v · DirectionVector( u ).
/// It knows its generators, the central (striction) points and curve, the distribution parameter,
/// its torsal generators and whether it is developable; NormalSurface is the ruled surface of the
/// surface normals along a curve on any surface.
#pragma once
#include <functional>
#include <vector>

#include "og/core/p2d.h"
#include "og/geo3d/param_curve3d.h"
#include "og/geo3d/param_surface.h"
#include "og/geo3d/str_l3d.h"

namespace og {

class RuledSurface : public ParamSurface {
 public:
  virtual P3d DirectrixPoint(Real u) = 0;
  virtual V3d DirectionVector(Real u) = 0;
  P3d SurfacePoint(Real u, Real v) override { return DirectrixPoint(u) + v * DirectionVector(u); }
  // su = d' + v e', sv = e, suu = d'' + v e'', suv = e', svv = 0, with d' … e'' extrapolated from
  // the directrix and the direction alone (exact for straight lines in v).
  void FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) override;
  void SecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv) override;

  // ParamSurface::Def, and og::Error naming the surface where the direction vector vanishes on the grid.
  void Def(const Color& col, int n1, int n2, Real u1, Real u2, Real v1, Real v2);

  // All of the placed surface; og::Error where the direction vector vanishes.
  StrL3d Generator(Real u);
  // The central point of a generator, where it comes closest to its neighbours, and its v; the
  // distribution parameter p = det( d', e, e' ) / |e'|² for a unit e (the twist of the generators
  // per unit of their distance). og::Error for a generator parallel to its neighbours (e' = 0).
  P3d CentralPoint(Real u);
  Real CentralParameter(Real u);
  Real DistributionParameter(Real u);
  // The u of the torsal generators (p = 0, where the tangent plane does not turn along the
  // generator), found on n intervals and refined (Brent).
  std::vector<Real> TorsalGenerators(int n = 200);
  // Whether every generator is torsal (cylinders, cones, tangent developables).
  bool IsDevelopable(Real tolerance = 1e-8);
  // Draws the striction curve (the curve of the central points), with gaps where it does not
  // exist, in front of the surface.
  void DrawStrictionCurve(const Color& col, ThinOrThick weight, Real offset = -1);
  void DrawGenerator(const Color& col, Real u, ThinOrThick weight, Real offset = -1);

  // The derivatives of the directrix and of the direction, in the surface's own coordinates.
  void DirectrixDerivatives(Real u, V3d& d1, V3d& d2);
  void DirectionDerivatives(Real u, V3d& e1, V3d& e2);

 private:
  struct Unit {  // the generator with a unit direction, of the placed surface
    P3d d;
    V3d d1, e, e1;  // d', ê, ê'
  };
  Unit UnitGenerator(Real u, const char* method);
};

/// The striction curve as a ParamCurve3d (the surface must outlive it).
class StrictionCurve : public ParamCurve3d {
 public:
  void Def(const Color& col, RuledSurface& surface, int n = 200);
  P3d CurvePoint(Real u) override;

 private:
  RuledSurface* surface_ = nullptr;
};

/// The normal surface along a curve ( u( t ), v( t ) ) on a surface: the ruled surface of the
/// surface's normals; DirectrixPoint( t ) is the curve point, DirectionVector( t ) the unit normal.
class NormalSurface : public RuledSurface {
 public:
  // n1 × n2 grid over [t1, t2] × [w1, w2] (w: distance along the normal). The surface must
  // outlive this one.
  void Def(const Color& col, ParamSurface& surface, std::function<P2d(Real)> uv, int n1, int n2, Real t1, Real t2,
           Real w1, Real w2);
  P3d DirectrixPoint(Real t) override;
  V3d DirectionVector(Real t) override;

 private:
  ParamSurface* base_ = nullptr;
  std::function<P2d(Real)> uv_;
};

}  // namespace og
