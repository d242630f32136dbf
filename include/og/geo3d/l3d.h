/// L3d: a chain of space points (the handbook's "3D line"), the twin of L2d: points 1..n, moved by
/// Translate, Rotate about an axis and MatrixMult, drawn as one polyline a little in front of the
/// surfaces it lies on (the handbook's line offset toward the eye, STD_OFFSET by default).
#pragma once
#include <vector>

#include "og/core/color.h"
#include "og/core/p3d.h"
#include "og/geo2d/fill.h"

namespace og {

class RotMatrix;
class StrL3d;

class L3d {
 public:
  L3d() = default;
  virtual ~L3d() = default;

  // n points, all at the origin until set with [ ]; throws og::Error for n < 0.
  L3d& Def(const Color& col, int n);
  L3d& Def(const Color& col, int n, const P3d points[]);
  L3d& Def(const Color& col, std::vector<P3d> points);

  int Size() const { return static_cast<int>(points_.size()); }
  // 1-based access; throws og::Error naming the index when it is out of range.
  P3d& operator[](int i);
  const P3d& operator[](int i) const;
  const std::vector<P3d>& Points() const { return points_; }
  void AddPoint(const P3d& p) { points_.push_back(p); }
  const Color& GetColor() const { return color_; }
  void SetColor(const Color& col) { color_ = col; }

  L3d& Translate(const V3d& v);
  L3d& Translate(Real dx, Real dy, Real dz) { return Translate(V3d(dx, dy, dz)); }
  L3d& Rotate(const StrL3d& axis, Real degrees);
  L3d& MatrixMult(const RotMatrix& m);  // p → m·p about the origin
  Real Length() const;                  // total length of the chain

  // Draws the chain; points that are not finite break it. A negative offset means the default
  // (DefaultOffset( ), which ChangeDefaultOffset scales).
  virtual void Draw(ThinOrThick weight = THIN, Real offset = -1) const;
  void Draw(const Color& col, ThinOrThick weight, Real offset = -1) const;

 protected:
  void Check(int i) const;
  Color color_ = Black;
  std::vector<P3d> points_;
};

}  // namespace og
