/// SplineSurface: what the Bézier and B-spline surfaces share — a control net (with weights for
/// the rational kinds; 0 puts a control point at infinity in its direction, as the curves do) on a
/// TensorCore, exact partial derivatives and normals, batch grids for Shade, and the control net's
/// drawing. Control points are indexed from 0, (i, j) with i along u and j along v.
#pragma once
#include <array>
#include <span>
#include <string>
#include <vector>

#include "og/freeform/tensor_core.h"
#include "og/geo3d/param_surface.h"

namespace og::freeform {

// A net of control points: net[i][j], i along u (rows), j along v; weights of the same shape.
using Net = std::vector<std::vector<P3d>>;
using NetWeights = std::vector<std::vector<Real>>;

// The net, and the weights when given, of `rows` × `cols` points in a C array row by row (the
// array form of Def); negative sizes give an empty net.
void NetFromArray(int rows, int cols, const P3d points[], const Real weights[], Net& net, NetWeights& w);

/// The control net, its TensorCore and what every spline surface does with them.
template <bool Rational>
class SplineSurface : public ParamSurface {
 public:
  static constexpr int kH = Rational ? 4 : 3;  // tuple size (homogeneous when rational)
  using H = HPoint<kH>;

  P3d SurfacePoint(Real u, Real v) override;  // de Boor (the Bézier surfaces: de Casteljau)
  // Exact partial derivatives (The NURBS Book A3.6; A4.4 for the rational kinds).
  void FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) override;
  void SecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv) override;
  // The exact partial derivative ∂^(a+b) S / ∂u^a ∂v^b (a, b ≥ 0; a = b = 0 is the point).
  V3d Derivative(Real u, Real v, int a, int b);
  // Batch grid (TensorCore::Grid): points and unit normals for Shade and the renderers. A surface
  // closed in u (or v) gives bit-equal first and last rows (columns) when the grid spans its domain.
  void GridPoints(std::span<const Real> us, std::span<const Real> vs, P3d* points, V3d* normals) override;

  // The shaded range [u1, u2] × [v1, v2] as bicubic Bézier patches in the surface's own
  // coordinates, for POV-Ray's bicubic_patch: an integral surface of degrees ≤ 3 in both
  // directions split at its knots (TensorCore::BezierNets), lower degrees raised exactly to 3.
  // None for the rational kinds, higher degrees, a range beyond the domain (an enlarged Bézier
  // patch) or more than kMaxPatches patches: those stay triangles.
  std::optional<Shape> NativeShape() const override;
  static constexpr std::size_t kMaxPatches = 4096;

  // The control net (in the surface's own coordinates): rows along u, columns along v.
  int GetPointNumU() const { return core_.Rows(); }
  int GetPointNumV() const { return core_.Cols(); }
  P3d GetControlPoint(int i, int j) const;
  void SetControlPoint(int i, int j, const P3d& p);
  Real GetWeight(int i, int j) const;  // 1 for the integral kinds
  void SetWeight(int i, int j, Real w);
  Net GetControlNet() const;
  NetWeights GetWeights() const;

  // The placed net: its rows and columns as polylines, and its points marked.
  void DrawControlNet(const Color& col, ThinOrThick weight) const;
  void MarkControlPoints(const Color& col, Real r1, Real r2 = 0) const;

  const TensorCore<kH>& Core() const { return core_; }

 protected:
  // The homogeneous form of a net, checked: not ragged, finite, weights ≥ 0 (`name` in errors).
  static std::vector<H> Homogeneous(const std::string& name, const Net& net, const NetWeights& weights, int& rows,
                                    int& cols);
  static H ToH(const P3d& p, Real w);
  static P3d FromH(const H& h, bool control);
  void CheckDefined(const char* what) const;
  void CheckIndex(int i, int j, const char* what) const;
  // After a definition or a change of the net: the parameter domain and the closedness.
  void Changed();
  // Parameters of a closed direction taken modulo its period.
  Real WrapU(Real u) const;
  Real WrapV(Real v) const;
  // Sets every periodic copy of control point (i, j) (the closed definitions repeat points).
  virtual void SetNetPoint(int i, int j, const H& h);
  // The homogeneous derivatives up to order nd projected to the surface's (A4.4):
  // out[a · (nd + 1) + b] for a + b ≤ nd.
  void ProjectedDerivatives(Real u, Real v, int nd, V3d* out);
  // Which borders (u = u1, u = u2, v = v1, v = v2) are single points, found when first needed.
  const std::array<bool, 4>& CollapsedBorders();

  TensorCore<kH> core_;
  bool closed_u_ = false, closed_v_ = false;
  // A closed definition (periodic knots) keeps the surface closed through knot insertion; its rows
  // (columns) repeat with period_u_ (period_v_) until a knot is inserted, 0 otherwise.
  bool periodic_u_ = false, periodic_v_ = false;
  int period_u_ = 0, period_v_ = 0;
  std::array<bool, 4> collapsed_{};
  bool collapsed_known_ = false;
};

}  // namespace og::freeform
