/// NUBS_Surf and NURBS_Surf: tensor-product B-spline surfaces of orders (k_u, k_v) with non-uniform
/// knots, integral or rational (weights ≥ 0). Defined as the curves NUBS3d / NURBS3d are — knots
/// and points, or points, continuity classes and closedness in u and v — or by global
/// interpolation through a grid of points, by lofting (skinning) through section curves, and,
/// exactly, as extrusions and surfaces of revolution of spline curves (a torus and a sphere among
/// them). de Boor evaluation, exact derivatives, Boehm's knot insertion in u or v, batch grids.
/// Knots and control points are indexed from 0, control point (i, j) with i along u.
#pragma once
#include <string>
#include <vector>

#include "og/curves/b_spline_curve.h"
#include "og/freeform/spline_surface.h"
#include "og/geo3d/str_l3d.h"

namespace og {

// How interpolation and lofting choose the parameters of the data: distances between
// neighbours (chord length), or their square roots (centripetal, Lee 1989: no loops at sharp turns).
enum ParameterChoice { CHORD_LENGTH, CENTRIPETAL };

namespace freeform {

/// The B-spline surface of NUBS_Surf (integral) and NURBS_Surf (rational).
template <bool Rational>
class BSplineSurf : public SplineSurface<Rational> {
 public:
  using H = typename SplineSurface<Rational>::H;

  // The handbook's class name starts every error (SetName changes it, as for any ParamSurface).
  BSplineSurf() { this->SetName(Rational ? "NURBS_Surf" : "NUBS_Surf"); }

  // The handbook's first method, knots and points: the orders are k_u = knots_u.size( ) − rows
  // and k_v = knots_v.size( ) − columns of the net (and weights for NURBS; empty = all 1).
  // og::Error for a ragged net, too few points for the order, decreasing knots, knots that do
  // not fit the net, negative weights.
  void Def(const Color& col, int n1, int n2, const std::vector<Real>& knots_u, const std::vector<Real>& knots_v,
           const Net& net, const NetWeights& weights = {});
  // The same from C arrays: pnum1 × pnum2 points in a row, points[i · pnum2 + j].
  void Def(const Color& col, int n1, int n2, int knum1, const Real knots_u[], int knum2, const Real knots_v[],
           int pnum1, int pnum2, const P3d points[], const Real weights[] = nullptr);
  // The second method: the knots chosen for class C^continuity in each direction (order
  // continuity + 2). Open directions get k-fold end knots, so the surface meets its corner
  // points and is tangent to the net's border there; closed ones repeat the net periodically
  // over uniform knots, as the curves' closed definition does.
  void Def(const Color& col, int n1, int n2, const Net& net, int continuity_u, int continuity_v, bool closed_u = false,
           bool closed_v = false);
  void Def(const Color& col, int n1, int n2, const Net& net, const NetWeights& weights, int continuity_u,
           int continuity_v, bool closed_u = false, bool closed_v = false);

  // Global interpolation (The NURBS Book 9.2.5): the surface of classes C^continuity_u ×
  // C^continuity_v through every data[i][j] at parameters (GetInterpolationParameterU( i ),
  // GetInterpolationParameterV( j )), averaged over the rows and columns, in [0, 1] each.
  void DefInterpolating(const Color& col, int n1, int n2, const Net& data, int continuity_u, int continuity_v,
                        ParameterChoice choice = CHORD_LENGTH);
  Real GetInterpolationParameterU(int i) const;
  Real GetInterpolationParameterV(int j) const;

  // Lofting (skinning, The NURBS Book 10.3) through section curves of one order: they are
  // reparametrised to [0, 1] and given one knot vector by knot insertion; across them (along u)
  // the surface interpolates their control points with class C^continuity. Section k is the
  // parameter line u = GetInterpolationParameterU( k ).
  void DefLoft(const Color& col, int n1, int n2, const std::vector<NUBS3d>& sections, int continuity,
               ParameterChoice choice = CHORD_LENGTH);
  void DefLoft(const Color& col, int n1, int n2, const std::vector<NURBS3d>& sections, int continuity,
               ParameterChoice choice = CHORD_LENGTH)
    requires Rational;

  // The profile swept along `direction`: S( u, v ) = profile( v ) + u · direction, u in [0, 1].
  void DefExtrusion(const Color& col, int n1, int n2, const NUBS3d& profile, const V3d& direction);
  void DefExtrusion(const Color& col, int n1, int n2, const NURBS3d& profile, const V3d& direction)
    requires Rational;
  // The meridian turned about the axis through `angle` degrees (0 < angle ≤ 360), exactly (The
  // NURBS Book A8.1): u in [0, 1] runs round the axis in quadratic rational arcs of at most 90°,
  // v along the meridian.
  void DefRevolution(const Color& col, int n1, int n2, const NUBS3d& meridian, const StrL3d& axis, Real angle = 360)
    requires Rational;
  void DefRevolution(const Color& col, int n1, int n2, const NURBS3d& meridian, const StrL3d& axis, Real angle = 360)
    requires Rational;
  // Exact tori and spheres: the axis through `center` parallel to z; the torus's midcircle has
  // radius R, its tube radius r (0 < r < R); u round the axis, v round the tube (from the outer
  // equator) or from the south pole to the north pole. Normals point outward.
  void DefTorus(const Color& col, int n1, int n2, const P3d& center, Real R, Real r)
    requires Rational;
  void DefSphere(const Color& col, int n1, int n2, const P3d& center, Real radius)
    requires Rational;

  // Inserts a knot (Boehm's algorithm applied to every column or row): the same surface.
  void InsertKnotU(Real u);
  void InsertKnotV(Real v);
  Real GetKnotU(int i) const;
  Real GetKnotV(int j) const;
  int GetKnotNumU() const { return static_cast<int>(this->core_.KnotsU().size()); }
  int GetKnotNumV() const { return static_cast<int>(this->core_.KnotsV().size()); }
  int GetOrderU() const { return this->core_.OrderU(); }
  int GetOrderV() const { return this->core_.OrderV(); }
  // The basis functions N_i^{k_u}( u ) and N_j^{k_v}( v ) of this surface (Cox–de Boor).
  Real BaseFunctionU(int i, Real u) const;
  Real BaseFunctionV(int j, Real v) const;

 private:
  struct Section {
    int order = 0;
    std::vector<Real> knots;
    std::vector<H> points;
    bool closed = false;
  };
  template <class Curve>
  static Section FromCurve(const Curve& curve);
  // Checks and stores the surface; `name` starts the errors of the checks.
  void Finish(const std::string& name, const Color& col, int n1, int n2, int order_u, int order_v, std::vector<Real> knots_u,
              std::vector<Real> knots_v, int rows, int cols, std::vector<H> net);
  void Loft(const Color& col, int n1, int n2, std::vector<Section> sections, int continuity, ParameterChoice choice);
  void Extrude(const Color& col, int n1, int n2, const Section& profile, const V3d& direction);
  void Revolve(const Color& col, int n1, int n2, const Section& meridian, const StrL3d& axis, Real angle)
    requires Rational;
  std::vector<Real> params_u_, params_v_;
};

}  // namespace freeform

using NUBS_Surf = freeform::BSplineSurf<false>;
using NURBS_Surf = freeform::BSplineSurf<true>;

}  // namespace og
