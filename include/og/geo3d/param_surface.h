/// ParamSurface: a parametrised surface. Derive and write SurfacePoint( u, v ); it is then shaded
/// (flat or smooth, optionally reflecting, or coloured by its curvature or a picture), drawn as a
/// wire frame or with its parameter lines, and it has its differential geometry: tangent plane,
/// fundamental forms, Gaussian, mean and principal curvatures, area, volume, plane and line
/// sections, geodesics, curvature and asymptotic lines.
#pragma once
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/core/p3d.h"
#include "og/draw/shape.h"
#include "og/draw/view.h"
#include "og/geo2d/fill.h"
#include "og/geo3d/l3d.h"
#include "og/geo3d/plane.h"
#include "og/geo3d/rot_matrix.h"
#include "og/geo3d/str_l3d.h"
#include "og/geo3d/surface_path.h"

namespace og {

class TextureMap;

enum ShadeMode { FLAT, SMOOTH };
enum Reflection { NOT_REFLECTING = 0, REFLECTING = 1 };

/// The point and its partial derivatives up to the second order, of the placed surface.
struct SurfaceDerivatives {
  P3d point;
  V3d su, sv, suu, suv, svv;
};

/// The first fundamental form E du² + 2F du dv + G dv² and the second L du² + 2M du dv + N dv²
/// (with respect to the unit normal su × sv / |su × sv|).
struct FundamentalForms {
  Real E = 0, F = 0, G = 0;
  Real L = 0, M = 0, N = 0;
  Real AreaElement() const;  // sqrt( EG − F² )
};

/// Principal curvatures k1 ≥ k2 with their unit directions in space (d1, d2, with d1 × d2 the
/// normal) and in parameters (du, dv per unit of arc length: p1, p2). At an umbilic k1 = k2 and the
/// directions are those of su and its normal in the tangent plane.
struct PrincipalCurvature {
  Real k1 = 0, k2 = 0;
  V3d d1, d2;
  V2d p1, p2;
  Real Gaussian() const { return k1 * k2; }
  Real Mean() const { return 0.5 * (k1 + k2); }
};

/// A point where a straight line meets the surface: parameters, the line's parameter (signed
/// distance from its point along its direction) and the placed point.
struct LineHit {
  Real u = 0, v = 0, t = 0;
  P3d point;
};

// What ShadeByCurvature colours by.
enum class CurvatureKind { Gaussian, Mean };
// The colour maps: a diverging blue–white–red map (zero white) and a perceptually even
// "viridis"-like map.
enum class ColorMap { BlueWhiteRed, Viridis };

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
  // The derivatives of a surface that writes only SurfacePoint: central differences at steps h,
  // 2h and 3h combined by Richardson's extrapolation (errors of order h⁶, about 1e-13 of the
  // surface's size for first and 1e-11 for second derivatives), with Ridders' adaptive
  // extrapolation where the three disagree (a surface badly scaled to its parameter interval).
  // Subclasses that override the hooks may still call these, e.g. near singular points.
  void NumericFirstDerivatives(Real u, Real v, V3d& su, V3d& sv);
  void NumericSecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv);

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
  void SetColor(const Color& col) { color_ = col; }
  int GetN1() const { return n1_; }
  int GetN2() const { return n2_; }

  // ---- differential geometry, all of the placed surface (what is drawn) ----
  // Everything below throws og::Error naming the surface and the method where the surface is
  // singular (su × sv = 0) or the point is not finite.
  SurfaceDerivatives Derivatives(Real u, Real v, bool second_order = true);
  Plane TangentPlane(Real u, Real v);
  StrL3d NormalLine(Real u, Real v);  // through the point, along the unit normal
  FundamentalForms Forms(Real u, Real v);
  Real GaussianCurvature(Real u, Real v);
  Real MeanCurvature(Real u, Real v);  // with respect to the normal su × sv
  PrincipalCurvature Principal(Real u, Real v);
  void PrincipalCurvatures(Real u, Real v, Real& k1, Real& k2, V3d& d1, V3d& d2);
  // The area of the parameter domain's image: adaptive Gauss–Legendre cubature to the relative
  // tolerance (cells split where a 7 × 7 rule and its four children disagree).
  Real Area(Real tolerance = 1e-10);
  // ∫∫ f( u, v ) dA over the domain, the same way (Gauss–Bonnet: f = GaussianCurvature).
  Real IntegrateOverArea(const std::function<Real(Real, Real)>& f, Real tolerance = 1e-10, Real absolute = 1e-12);
  // Whether the border of the parameter domain cancels on the surface: each border edge is glued
  // to another one traversed the other way, or shrinks to a point (sphere poles, torus seams).
  bool IsClosed();
  // The enclosed volume by the divergence theorem, (1/3) ∫∫ x · (su × sv) du dv, positive
  // whatever the orientation; og::Error naming the surface when it is not closed.
  Real Volume(Real tolerance = 1e-10);
  // The curves where the surface meets the plane, as chains of points on the surface (each
  // point exact on the surface and on the plane to 1e-12; chains refined until their chords
  // stay within `tolerance` of the curve, by default 1e-4 of the surface's size), joined across
  // the parameter seams of closed surfaces.
  std::vector<L3d> SectionWithPlane(const Plane& plane, Real tolerance = -1);
  std::vector<std::vector<P2d>> SectionParameters(const Plane& plane, Real tolerance = -1);
  // The points where the line meets the surface (Newton's method from the hits of the shading
  // grid's triangles), ordered along the line.
  std::vector<P3d> SectionWithStraightLine(const StrL3d& line);
  std::vector<LineHit> LineHits(const StrL3d& line);

  // ---- curves on the surface (integrated in parameters by an adaptive Dormand–Prince method;
  // they stop at the border of the domain unless the surface is closed across it) ----
  // The geodesic from (u, v) in the parameter direction (du, dv), of the given arc length
  // (negative: backwards); og::Error for a zero direction.
  SurfacePath Geodesic(const P2d& start, const V2d& direction, Real length, Real tolerance = 1e-11);
  // The line of curvature of family 1 (direction of k1) or 2 through (u, v); it also stops at
  // umbilics.
  SurfacePath CurvatureLine(const P2d& start, int family, Real length, Real tolerance = 1e-10);
  // The asymptotic line of family 1 or 2 (where the normal curvature vanishes) through (u, v);
  // it stops where the surface is elliptic (K > 0).
  SurfacePath AsymptoticLine(const P2d& start, int family, Real length, Real tolerance = 1e-10);
  // Whether S( u1, v ) = S( u2, v ) for all v (and likewise in v): closed across the seam.
  bool IsClosedInU();
  bool IsClosedInV();

  // ---- colouring ----
  // Shades the surface coloured by its Gaussian or mean curvature (the colour map spans
  // [−limit, limit], or the range met on the grid when limit ≤ 0), and records a legend: a
  // colour bar with its numbers at the right border of the image.
  void ShadeByCurvature(CurvatureKind kind, ColorMap map = ColorMap::BlueWhiteRed, Real limit = 0,
                        ShadeMode mode = SMOOTH, bool legend = true);
  // The curvature values on the shading grid (n1 × n2, [i · n2 + j]). For a surface that writes
  // only SurfacePoint the rows are shared among Threads( ) threads when the grid has 1024 vertices
  // or more; the values do not depend on how many.
  std::vector<Real> CurvatureGrid(CurvatureKind kind);
  // The threads whole-grid evaluations (CurvatureGrid) may call SurfacePoint on at once: 0, the
  // default, one a core; 1 only the calling thread — for a SurfacePoint that is not safe to call
  // from several threads at a time (one that writes to members or globals). og::Error for < 0.
  ParamSurface& SetThreads(int threads);
  int Threads() const { return threads_; }
  // Shades the surface with a picture laid on it by its parameters: texture column 0 at u1,
  // row 0 (the top) at v2. The picture is sampled at the vertices of a grid as fine as the
  // picture (at most 512 × 512), so it shows in every renderer; vector files show it as one
  // colour a triangle.
  void ShadeWithTexture(const TextureMap& texture, ShadeMode mode = SMOOTH, Reflection reflection = NOT_REFLECTING,
                        Real repeat_u = 1, Real repeat_v = 1);

  // The name errors use: the class name (from RTTI), or what SetName gave.
  std::string Name() const;
  void SetName(std::string name) { name_ = std::move(name); }

 protected:
  Color color_ = Yellow;
  int n1_ = 20, n2_ = 20;

 private:
  P3d OutlinePoint(const Camera& camera, Real u, Real v, Real half_width_reference);
  // Shades the grid with one colour a vertex.
  void ShadeColored(const std::vector<Color>& colors, int m1, int m2, ShadeMode mode, Reflection reflection);
  // A size of the surface: the diagonal of its grid's bounding box.
  Real Size();
  std::string name_;
  Mat4 Placement() const;  // own coordinates → world, as Place does
  // FirstDerivatives of the placed surface (the tangent vectors turned with it).
  void PlacedFirstDerivatives(Real u, Real v, V3d& su, V3d& sv);
  RotMatrix placement_;  // drawn point = placement_ · SurfacePoint + shift_
  V3d shift_;
  bool placed_ = false;
  int threads_ = 0;
};

}  // namespace og
