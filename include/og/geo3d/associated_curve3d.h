/// AssociatedCurve3d: curves derived from a space curve by its moving frame (handbook 5.3) — the
/// spherical indicatrices of tangent, principal normal and binormal, the locus of the centres of
/// curvature, the locus of the centres of the osculating spheres (the edge of regression of the
/// polar developable), the evolutes (the curves whose tangents meet the curve at right angles;
/// geodesics of the polar developable) and Bertrand mates. Each is a ParamCurve3d over the same
/// parameter interval as the curve, which must outlive it.
#pragma once
#include <vector>

#include "og/geo3d/param_curve3d.h"

namespace og {

enum FrenetVector { TANGENT_VECTOR, PRINCIPAL_NORMAL, BINORMAL_VECTOR };

class AssociatedCurve3d : public ParamCurve3d {
 public:
  // center + radius · (T, N or B)( u ): the indicatrix on the sphere about `center`.
  AssociatedCurve3d& DefSphericalIndicatrix(const Color& col, ParamCurve3d& curve, FrenetVector which,
                                            const P3d& center = Origin, Real radius = 1, int n = 200);
  // The centres of curvature P + ρ N.
  AssociatedCurve3d& DefCurvatureCenters(const Color& col, ParamCurve3d& curve, int n = 200);
  // The centres of the osculating spheres P + ρ N + (ρ' / τ) B.
  AssociatedCurve3d& DefOsculatingSphereCenters(const Color& col, ParamCurve3d& curve, int n = 200);
  // The evolute P + ρ N − ρ tan( θ − c ) B with θ( u ) = ∫ τ ds from u1: one for each constant
  // c (degrees); its points at infinity (θ − c = ±90°) leave gaps.
  AssociatedCurve3d& DefEvolute(const Color& col, ParamCurve3d& curve, Real c_degrees, int n = 200);
  // P + a N: a Bertrand mate when a κ + b τ = 1 for some constant b (helices: for every a); then
  // both curves have the same principal normals.
  AssociatedCurve3d& DefBertrandMate(const Color& col, ParamCurve3d& curve, Real a, int n = 200);

  P3d CurvePoint(Real u) override;
  // The angle θ( u ) = ∫ τ ds of DefEvolute, in radians (tabulated when the evolute is defined).
  Real TorsionAngle(Real u) const;

 private:
  enum Kind { NONE, INDICATRIX, CURVATURE_CENTERS, SPHERE_CENTERS, EVOLUTE, BERTRAND_MATE };
  void Start(const Color& col, ParamCurve3d& curve, Kind kind, int n, const char* who);
  Kind kind_ = NONE;
  ParamCurve3d* curve_ = nullptr;
  FrenetVector which_ = TANGENT_VECTOR;
  P3d center_;
  Real radius_ = 1, a_ = 0, c_ = 0;
  std::vector<Real> theta_, dtheta_;  // θ and dθ/du at the table's nodes
};

}  // namespace og
