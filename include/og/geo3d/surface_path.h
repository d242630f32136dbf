/// SurfacePath: a curve traced on a surface by integration (a geodesic, a line of curvature, an
/// asymptotic line): its parameters, its placed points, and why it ended.
#pragma once
#include <vector>

#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/core/p3d.h"
#include "og/geo2d/fill.h"

namespace og {

enum class PathEnd {
  Length,    // the asked length was reached
  Border,    // the border of the parameter domain
  Umbilic,   // a line of curvature met a point where both curvatures agree
  Elliptic,  // an asymptotic line met a point with positive Gaussian curvature
  Singular,  // su × sv vanished, or the surface was not finite
};

const char* ToString(PathEnd end);

struct SurfacePath {
  std::vector<P2d> parameters;  // (u, v), wrapped into the domain across the seams of closed surfaces
  std::vector<P3d> points;      // the placed surface points
  std::vector<V3d> tangents;    // unit tangents in space, in the sense of travel
  std::vector<Real> arc;        // arc length from the start at each point
  PathEnd end = PathEnd::Length;

  Real Length() const { return arc.empty() ? 0 : arc.back(); }
  int Size() const { return static_cast<int>(points.size()); }
  // A polyline on the surface, moved toward the eye by `offset` (negative: 10·DefaultOffset( )).
  void Draw(const Color& col, ThinOrThick weight, Real offset = -1) const;
};

}  // namespace og
