/// L2d: a chain of points in the plane (an open polyline), indexed from 1 as in the handbook.
#pragma once
#include <vector>

#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/geo2d/fill.h"

namespace og {

class StrL2d;

class L2d {
 public:
  L2d() = default;
  virtual ~L2d() = default;

  // n points, all at the origin until set with [ ].
  L2d& Def(const Color& col, int n);
  L2d& Def(const Color& col, int n, const P2d points[]);
  L2d& Def(const Color& col, std::vector<P2d> points);

  int Size() const { return static_cast<int>(points_.size()); }
  // 1-based access; throws og::Error naming the index when it is out of range.
  P2d& operator[](int i);
  const P2d& operator[](int i) const;
  const std::vector<P2d>& Points() const { return points_; }
  std::vector<P2d>& Points() { return points_; }
  void AddPoint(const P2d& p) { points_.push_back(p); }
  const Color& GetColor() const { return color_; }
  void SetColor(const Color& col) { color_ = col; }

  L2d& Translate(const V2d& v);
  L2d& Translate(Real dx, Real dy) { return Translate(V2d(dx, dy)); }
  L2d& Rotate(const P2d& center, Real degrees);
  L2d& Reflect(const StrL2d& line);
  Real Length() const;  // total length of the chain

  // Draws the chain; points that are not finite break it (a curve undefined there shows a gap).
  virtual void Draw(ThinOrThick weight = THIN) const;
  void Draw(const Color& col, ThinOrThick weight) const;

 protected:
  void Check(int i) const;
  Color color_ = Black;
  std::vector<P2d> points_;
};

}  // namespace og
