// ParamSurface: a parametrised surface. Derive and write SurfacePoint( u, v ); it is then shaded
// (flat or smooth, optionally reflecting), drawn as a wire frame or with its parameter lines.
#pragma once
#include <optional>
#include <span>
#include <vector>

#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/core/p3d.h"
#include "og/draw/shape.h"
#include "og/draw/view.h"
#include "og/geo2d/fill.h"
#include "og/geo3d/rot_matrix.h"
#include "og/geo3d/str_l3d.h"

namespace og {

enum ShadeMode { FLAT, SMOOTH };
enum Reflection { NOT_REFLECTING = 0, REFLECTING = 1 };

class ParamSurface {
 public:
  Real u1 = 0, u2 = 1, v1 = 0, v2 = 1;
  virtual ~ParamSurface() = default;
  virtual P3d SurfacePoint(Real u, Real v) = 0;
  // Unit normal of SurfacePoint: the normalised cross product su × sv of FirstDerivatives.
  virtual V3d NormalVector(Real u, Real v);
  // Partial derivatives of SurfacePoint at (u, v), in the surface's own (unplaced) coordinates.
  // The defaults differentiate SurfacePoint numerically; a subclass that knows its derivatives
  // exactly overrides them.
  virtual void FirstDerivatives(Real u, Real v, V3d& su, V3d& sv);
  virtual void SecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv);
  // SurfacePoint (and, where `normals` is not null, NormalVector) at every (us[i], vs[j]), stored
  // at [i · vs.size() + j], in the surface's own coordinates. Shade evaluates its grid through
  // this one call, so a subclass with a batch evaluator (the spline surfaces) overrides it.
  virtual void GridPoints(std::span<const Real> us, std::span<const Real> vs, P3d* points, V3d* normals);
  // What the surface is over its parameter range, in its own coordinates, when it is one that
  // renderers know (Sphere, Torus, SurfOfRevol): Shade hands it on with a smooth mesh, so that
  // POV-Ray draws the exact object. None by default; a subclass that changes SurfacePoint of one
  // of these must return none as well.
  virtual std::optional<Shape> NativeShape() const { return std::nullopt; }

  // n1 × n2 grid over [u1, u2] × [v1, v2]; throws og::Error for n < 2 or empty intervals.
  void Def(const Color& col, int n1, int n2, Real u1, Real u2, Real v1, Real v2);

  // Placement: SurfacePoint stays the user's definition; what is drawn (and Point, Normal) is
  // moved by these, in the order called. MatrixMult throws og::Error for a singular matrix.
  ParamSurface& Translate(const V3d& v);
  ParamSurface& Translate(Real dx, Real dy, Real dz) { return Translate(V3d(dx, dy, dz)); }
  ParamSurface& Rotate(const StrL3d& axis, Real degrees);
  ParamSurface& MatrixMult(const RotMatrix& m);
  P3d Point(Real u, Real v);    // the placed surface point
  V3d Normal(Real u, Real v);   // the placed unit normal
  P3d Place(const P3d& p) const;        // a point of the surface's own coordinates, placed
  V3d PlaceNormal(const V3d& n) const;  // a unit normal of the surface's own coordinates, placed

  void Shade(ShadeMode mode = SMOOTH, Reflection reflection = NOT_REFLECTING);
  // The silhouette for the current camera: the curves where the normal is perpendicular to the
  // ray from the eye (parallel to the image plane in an orthographic view), found on the grid and
  // refined on the surface; `offset` < 0 means 10·DefaultOffset( ).
  void Contour(const Color& col, ThinOrThick weight, Real offset = -1);
  // The silhouette as chains of parameters (u, v), and of the placed points (what Contour draws),
  // for the given camera; og::Error when its eye equals its target.
  std::vector<std::vector<P2d>> ContourParameters(const Camera& camera);
  std::vector<std::vector<P3d>> ContourPoints(const Camera& camera);
  void ShadeWithContour(const Color& col, ThinOrThick weight, ShadeMode mode = SMOOTH, Reflection reflection = NOT_REFLECTING);
  // The parameter lines of the grid (every `every`-th one).
  void WireFrame(const Color& col, ThinOrThick weight, int every = 1);
  void ULine(const Color& col, Real u, ThinOrThick weight);  // v varies
  void VLine(const Color& col, Real v, ThinOrThick weight);  // u varies
  const Color& GetColor() const { return color_; }

 protected:
  Color color_ = Yellow;
  int n1_ = 20, n2_ = 20;

 private:
  P3d OutlinePoint(const Camera& camera, Real u, Real v, Real half_width_reference);
  Mat4 Placement() const;  // own coordinates → world, as Place does
  RotMatrix placement_;  // drawn point = placement_ · SurfacePoint + shift_
  V3d shift_;
  bool placed_ = false;
};

}  // namespace og
