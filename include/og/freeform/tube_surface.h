/// TubeSurface: the pipe of radius r about a space curve — a PathSurface whose profile is the
/// circle of radius r in the normal planes, carried by the rotation-minimizing frame (or the
/// Frenet frame), so that it closes round a closed path.
#pragma once
#include "og/freeform/path_surface.h"

namespace og {

class TubeSurface : public PathSurface {
 public:
  // u runs over the path's interval, v round the tube from 0 to 2π (from the frame's e1, turning
  // toward −e2, so that the normals S_u × S_v point outward). og::Error for r ≤ 0 and what PathSurface::Def refuses. A radius larger than the
  // path's smallest radius of curvature makes the pipe fold: it is drawn, with a one-line warning
  // on stderr, and Folds( ) says so.
  void Def(const Color& col, int n1, int n2, ParamCurve3d& path, Real radius,
           SweepFrame frame = ROTATION_MINIMIZING_FRAME, int frames = 256);
  Real GetRadius() const { return radius_; }
  bool Folds() const { return folds_; }

 private:
  Real radius_ = 1;
  bool folds_ = false;
};

}  // namespace og
