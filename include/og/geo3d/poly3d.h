/// Poly3d: a planar polygon in space (vertices from 1), drawn as outline, shaded, or both.
#pragma once
#include <vector>

#include "og/core/color.h"
#include "og/core/p3d.h"
#include "og/geo2d/fill.h"
#include "og/geo3d/cubic_spline3d.h"
#include "og/geo3d/plane.h"

namespace og {

class Poly3d {
 public:
  Poly3d() = default;
  virtual ~Poly3d() = default;
  Poly3d& Def(const Color& col, int n, FilledOrNot filled = FILLED);
  Poly3d& Def(const Color& col, const std::vector<P3d>& points, FilledOrNot filled = FILLED);

  int Size() const { return static_cast<int>(points_.size()); }
  P3d& operator[](int i);  // 1-based; og::Error out of range
  const P3d& operator[](int i) const;
  const std::vector<P3d>& Points() const { return points_; }
  Plane GetPlane() const;  // through the first three vertices
  P3d Barycenter() const;

  virtual Poly3d& Translate(const V3d& v);
  Poly3d& Translate(Real dx, Real dy, Real dz) { return Translate(V3d(dx, dy, dz)); }
  virtual Poly3d& Rotate(const StrL3d& axis, Real degrees);

  void Draw(ThinOrThick weight = THIN) const;  // the closed outline in the polygon's colour
  void Shade() const;                          // filled, lit
  void ShadeWithContour(const Color& contour, ThinOrThick weight) const;
  // The segment in which two convex polygons meet (true), or false when they do not.
  bool SectionWithOtherPoly3d(const Poly3d& other, P3d& s1, P3d& s2) const;

 protected:
  void Check(int i) const;
  Color color_ = Black;
  bool filled_ = true;
  std::vector<P3d> points_;
};
/// A regular polygon in space.
class RegPoly3d : public Poly3d {
 public:
  // The regular n-gon through `vertex` about `axis` (vertex rotated through 360°/n steps).
  // Throws og::Error for n < 3 or a vertex on the axis.
  RegPoly3d& Def(const Color& col, const P3d& vertex, const StrL3d& axis, int n, FilledOrNot filled = FILLED);
  const P3d& GetCenter() const { return center_; }
  const StrL3d& GetAxis() const { return axis_; }
  Real GetRadius() const { return radius_; }
  RegPoly3d& Translate(const V3d& v) override;
  RegPoly3d& Translate(Real dx, Real dy, Real dz) { return Translate(V3d(dx, dy, dz)); }
  RegPoly3d& Rotate(const StrL3d& axis, Real degrees) override;

 protected:
  P3d center_;
  StrL3d axis_;
  Real radius_ = 1;
};
/// A circle in space, drawn as a regular polygon of many sides.
class Circ3d : public RegPoly3d {
 public:
  // Through three points, drawn with n points; throws og::Error when they are collinear.
  Circ3d& Def(const Color& col, const P3d& a, const P3d& b, const P3d& c, int n = 100, FilledOrNot filled = EMPTY);
  // The circle of P about the axis.
  Circ3d& Def(const Color& col, const P3d& p, const StrL3d& axis, int n = 100, FilledOrNot filled = EMPTY);
  P3d PointOnCircle(Real degrees) const;  // from the first point, about the axis
  // The points from..to (1-based, as the handbook's Copy) into a spline.
  void Copy(CubicSpline3d& spline, int from, int to) const;
};

}  // namespace og
