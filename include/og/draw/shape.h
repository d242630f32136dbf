/// Shape: what a mesh of the frame approximates, where the object that recorded it knows — a
/// sphere, a cone or cylinder, a torus, a box, a surface of revolution, bicubic Bézier patches —
/// so that a backend with native objects (POV-Ray) can draw the object itself. The mesh stays what
/// every other backend draws. A shape is given in its own coordinates and placed in the world by an
/// affine map (which may stretch it: a sphere under a scaling matrix is an ellipsoid).
#pragma once
#include <array>
#include <variant>
#include <vector>

#include "og/core/mat4.h"
#include "og/core/p2d.h"
#include "og/core/p3d.h"

namespace og {
/// A sphere, for backends that draw it natively.
struct SphereShape {
  P3d center;
  Real radius = 1;
};

/// About the z-axis: the circle of radius `major` in z = 0 swept by a circle of radius `minor`.
struct TorusShape {
  Real major = 2, minor = 1;
};

/// A frustum of a cone of revolution about the z-axis, radius `base_radius` in z = 0 and
/// `top_radius` in z = height (one of them may be 0: a cone; equal: a cylinder); `capped` closes
/// the ends.
struct ConeShape {
  Real base_radius = 1, top_radius = 1, height = 1;
  bool capped = true;
};

/// The box [min, max], parallel to the axes of its own coordinates.
struct BoxShape {
  P3d min, max;
};

/// The surface swept about the z-axis by the meridian through the points (r, z), r ≥ 0 the
/// distance from the axis, as densely sampled as a smooth curve through them needs.
struct RevolutionShape {
  std::vector<P2d> meridian;
};

/// Bicubic Bézier patches, together one surface (a spline surface split at its knots):
/// patches[k][4 · i + j] is b_ij of patch k, i along u.
struct BezierPatchShape {
  using Patch = std::array<P3d, 16>;
  std::vector<Patch> patches;
};

struct Shape {
  std::variant<SphereShape, TorusShape, ConeShape, BoxShape, RevolutionShape, BezierPatchShape> form;
  Mat4 to_world = Mat4::Identity();  // affine (last row 0 0 0 1): own coordinates → world
};

}  // namespace og
