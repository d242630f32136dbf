/// PathSurface: sweeps — a profile curve carried by a moving frame. Along a path curve with the
/// Frenet frame or the rotation-minimizing frame (double reflection, Wang, Jüttler, Zheng, Liu
/// 2008), with optional twist and scale; closed paths get the rotation-minimizing frame's
/// holonomy spread out so that the surface closes. Also the plane motions of a profile:
/// extrusion, revolution and helical sweeps. Exact first derivatives (from the curves'
/// derivatives and the frame's angular velocity) and a batch grid for Shade.
#pragma once
#include <memory>
#include <span>
#include <vector>

#include "og/geo3d/l3d.h"
#include "og/geo3d/param_curve3d.h"
#include "og/geo3d/param_surface.h"
#include "og/geo3d/str_l3d.h"

namespace og {

enum SweepFrame { FRENET_FRAME, ROTATION_MINIMIZING_FRAME };

/// Where the profile is at one parameter u: S = origin + scale · (x e1 + y e2 + z e3) for the
/// profile point (x, y, z); e1, e2, e3 orthonormal and right-handed. For path sweeps e3 is the
/// path's unit tangent and e1 the principal normal (Frenet) or the rotation-minimizing normal,
/// both turned by the twist.
struct MovingFrame {
  P3d origin;
  V3d e1, e2, e3;
  Real scale = 1;
};

class PathSurface : public ParamSurface {
 public:
  // The profile's points (x, y, z) in the frame: x along e1, y along e2, z along the tangent, so
  // a profile in the plane z = 0 lies in the normal planes of the path. The normals S_u × S_v of
  // a closed profile point outward when it turns clockwise in the (x, y)-plane (as TubeSurface's
  // circle does), inward when it turns counter-clockwise. u runs over the path's
  // interval, v over the profile's. `twist` (degrees) turns the profile about the tangent
  // uniformly along the path, `end_scale` scales it uniformly from 1 to end_scale; `frames` is
  // the number of rotation-minimizing frames computed along the path (at least 2; the frame
  // between them is one more double reflection step). The curves must outlive the surface.
  // og::Error for a path whose tangent vanishes, a Frenet frame where the path is straight,
  // end_scale ≤ 0, frames < 2.
  void Def(const Color& col, int n1, int n2, ParamCurve3d& path, ParamCurve3d& profile,
           SweepFrame frame = ROTATION_MINIMIZING_FRAME, Real twist = 0, Real end_scale = 1, int frames = 256);
  // A polyline profile: points 1 … n of the L3d (copied) at v = 1 … n, joined by straight
  // segments; choose n2 = k (n − 1) + 1 so that the grid meets the corners.
  void Def(const Color& col, int n1, int n2, ParamCurve3d& path, const L3d& profile,
           SweepFrame frame = ROTATION_MINIMIZING_FRAME, Real twist = 0, Real end_scale = 1, int frames = 256);
  // The profile in world coordinates moved along `direction`: S( u, v ) = profile( v ) + u · direction, u in [0, 1].
  void DefExtrusion(const Color& col, int n1, int n2, ParamCurve3d& profile, const V3d& direction);
  // The profile turned about the axis: u in [0, Arc( angle )] (radians; angle in degrees, ≤ 360).
  void DefRevolution(const Color& col, int n1, int n2, ParamCurve3d& profile, const StrL3d& axis, Real angle = 360);
  // A helical sweep: the profile turned about the axis by u and moved pitch · u along it (pitch
  // per radian, the helical motion's parameter), u in [0, Arc( angle )].
  void DefHelical(const Color& col, int n1, int n2, ParamCurve3d& profile, const StrL3d& axis, Real pitch,
                  Real angle);

  P3d SurfacePoint(Real u, Real v) override;
  void FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) override;
  // Exact but for the Frenet frame's rate of torsion, which is extrapolated.
  void SecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv) override;
  // One frame per row of the grid, the profile's points once per column; no allocation per point.
  void GridPoints(std::span<const Real> us, std::span<const Real> vs, P3d* points, V3d* normals) override;

  MovingFrame FrameAt(Real u);
  // The frame's angular velocity ω( u ) (e_k' = ω × e_k, per unit of u).
  V3d AngularVelocity(Real u);
  // The angle (radians) by which the rotation-minimizing frame comes back turned about the
  // tangent after one round of a closed path, before it is spread over the path; 0 otherwise.
  Real Holonomy() const { return holonomy_; }
  bool IsPathClosed() const { return path_closed_; }
  // The smallest radius of curvature of the path at the frames (infinite when it is straight).
  Real MinimalRadiusOfCurvature() const { return min_radius_; }

 protected:
  enum class Kind { kPath, kExtrusion, kRevolution, kHelical };
  void DefPath(const char* name, const Color& col, int n1, int n2, ParamCurve3d& path, ParamCurve3d& profile,
               SweepFrame frame, Real twist, Real end_scale, int frames);
  Real min_radius_u_ = 0;  // where the radius of curvature is smallest
  std::shared_ptr<ParamCurve3d> owned_profile_;  // profiles the surface makes itself (polylines, circles)

 private:
  // Whether the sweep closes by its definition (what IsClosedInU and IsClosedInV find on the
  // surface): a closed path with no twist but whole turns and no scale; a closed profile. A grid
  // over the whole domain then gets bit-equal first and last rows (columns).
  bool ClosesInU() const;
  bool ClosesInV() const;
  struct Motion {
    MovingFrame f;
    V3d d_origin, omega, dd_origin, d_omega;
    Real d_scale = 0;
  };
  Motion MotionAt(Real u, int order);
  V3d RotationMinimizingNormal(Real u, const P3d& x, const V3d& t) const;
  void CheckDefined(const char* what) const;
  void DefMotion(Kind kind, const Color& col, int n1, int n2, ParamCurve3d& profile, Real lo, Real hi);

  Kind kind_ = Kind::kPath;
  SweepFrame frame_ = ROTATION_MINIMIZING_FRAME;
  ParamCurve3d* path_ = nullptr;
  ParamCurve3d* profile_ = nullptr;
  Real twist_rate_ = 0, spread_rate_ = 0, scale_rate_ = 0, twist_ = 0, end_scale_ = 1;
  V3d direction_;        // extrusion
  P3d axis_point_;       // revolution, helical
  V3d axis_dir_;
  Real pitch_ = 0;
  // The rotation-minimizing frames at evenly spaced parameters.
  std::vector<P3d> sample_x_;
  std::vector<V3d> sample_t_, sample_r_;
  Real holonomy_ = 0, min_radius_ = 0;
  bool path_closed_ = false;
};

}  // namespace og
