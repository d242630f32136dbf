/// Shadow: the cast shadow on a plane (the receiver) under a parallel or central light — the
/// descriptive geometer's construction: the shadow of a point is where its light ray meets the
/// plane, so segments and polygons cast segments and polygons, a convex polyhedron the convex hull
/// of its vertices' shadows, and a sphere a conic (the section of its circumscribed light cylinder
/// or cone). SelfShadowBoundary: the curve on a surface where the light rays touch it
/// (n · l = 0), which parts the lit side from the side in its own shadow.
#pragma once
#include <array>
#include <vector>

#include "og/core/p2d.h"
#include "og/core/p3d.h"
#include "og/draw/shadow_light.h"
#include "og/draw/style.h"
#include "og/geo2d/fill.h"
#include "og/geo3d/conic3d.h"
#include "og/geo3d/o3d.h"
#include "og/geo3d/plane.h"

namespace og {

class ParamSurface;

class Shadow {
 public:
  // og::Error when a parallel light's rays are parallel to the plane, or a central light lies on it.
  Shadow(const ShadowLight& light, const Plane& receiver);

  const ShadowLight& Light() const { return light_; }
  const Plane& Receiver() const { return receiver_; }

  // og::Error when the point does not lie between the light and the plane (behind the light, or
  // under the plane), where it casts no shadow on the plane.
  P3d OfPoint(const P3d& p) const;
  std::array<P3d, 2> OfSegment(const P3d& a, const P3d& b) const;
  std::vector<P3d> OfPolygon(const std::vector<P3d>& polygon) const;
  // The outline of a convex polyhedron's shadow, counter-clockwise seen from the light's side of
  // the plane; og::Error when a central light lies inside the solid.
  std::vector<P3d> OfPolyhedron(const O3d& solid) const;
  // The shadow of the sphere: an ellipse under parallel light, a conic under central light (an
  // ellipse when the light is higher above the plane than the sphere reaches); og::Error when a
  // central light lies inside the sphere.
  Conic3d OfSphere(const P3d& center, Real radius, const Color& col = Black, int points = 120) const;

  // Records the shadow polygon as a filled area just above the receiver (toward the light).
  void Shade(const std::vector<P3d>& shadow, const Color& col) const;

 private:
  ShadowLight light_;
  Plane receiver_;
};

// Whether p lies inside the closed polyhedron (its faces' solid angles seen from p add up to 4π).
bool IsInside(const O3d& solid, const P3d& p);

// The self-shadow boundary of the placed surface as chains of parameters (u, v): the zero set of
// n · (toward the light) found on a grid twice the shading grid and every point refined by Newton
// steps onto the curve, to about 1e-12.
std::vector<std::vector<P2d>> SelfShadowBoundary(ParamSurface& surface, const ShadowLight& light);
// The same chains as points of the surface, and drawn (moved a little toward the eye).
std::vector<std::vector<P3d>> SelfShadowBoundaryPoints(ParamSurface& surface, const ShadowLight& light);
void DrawSelfShadowBoundary(ParamSurface& surface, const ShadowLight& light, const Color& col, ThinOrThick weight);

}  // namespace og
