/// O2d: the handbook's plain array of plane points (pPoints, indexed from 0), base of KochFractal.
#pragma once
#include <vector>

#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/geo2d/fill.h"

namespace og {

class O2d {
 public:
  O2d() = default;
  O2d(const O2d& other);
  O2d& operator=(const O2d& other);
  virtual ~O2d() = default;

  // n points at the origin; pPoints then points at them (valid until the next Def).
  O2d& Def(const Color& col, int n);
  int Size() const { return static_cast<int>(points_.size()); }
  // 0-based; throws og::Error naming the index when it is out of range.
  const P2d& GetPoint(int i) const;
  const std::vector<P2d>& Points() const { return points_; }
  const Color& GetColor() const { return color_; }

  void Translate(const V2d& v);
  void Rotate(const P2d& center, Real degrees);

  // The points as one chain; non-finite points break it.
  void Draw(const Color& col, ThinOrThick weight) const;

  P2d* pPoints = nullptr;  // the handbook's direct access to the points

 protected:
  Color color_ = Black;
  std::vector<P2d> points_;
};

}  // namespace og
