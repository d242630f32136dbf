/// ShadowLight: the light that casts shadows — parallel (from a direction, the sun) or central
/// (from a point, a lamp) — and the shadow of a point on a plane, which is where the light ray
/// through the point meets the plane (a parallel or a central projection onto the receiver).
#pragma once
#include <optional>
#include <span>
#include <string>

#include "og/core/p3d.h"
#include "og/core/v3d.h"

namespace og {

struct ShadowLight {
  bool central = false;
  V3d direction{1, 1, 1};  // toward the light, when parallel
  P3d position;            // the light point, when central

  // Throws og::Error for a zero or non-finite direction or point.
  static ShadowLight Parallel(const V3d& toward_light);
  static ShadowLight Central(const P3d& light_point);

  // The unit direction from p toward the light.
  V3d TowardLight(const P3d& p) const;

  // The shadow of p on the plane n · x = d: the common point of the light ray through p and the
  // plane. Nothing when the ray is parallel to the plane, or when p does not lie between the
  // light and the plane (its shadow falls elsewhere: behind the light, or p is under the plane).
  std::optional<P3d> OnPlane(const P3d& p, const V3d& n, Real d) const;
};

class Frame;
struct Mesh;

// The signed solid angle of the triangle a b c seen from the origin (Van Oosterom–Strackee).
Real SolidAngle(const V3d& a, const V3d& b, const V3d& c);

// A lamp inside a closed surface that casts shadows lights only its inside: everything else
// would lie in that surface's shadow. og::Error "<who>: the lamp … lies inside …" when the frame
// casts shadows from a central light that the triangles of `closed` wind around (the meshes
// together one closed surface, as their recorder knows: a solid's parts of different colours).
// The callers pass opaque surfaces only (translucent ones cast no shadows).
void CheckLampOutside(const Frame& frame, std::span<const Mesh> closed, const std::string& who);

}  // namespace og
