/// PathCurve2d: the path of a moving point — points added one by one (AddPoint), at most n kept.
#pragma once
#include "og/geo2d/l2d.h"

namespace og {

class PathCurve2d : public L2d {
 public:
  // Up to `capacity` points; when full, AddPoint drops the oldest (a trace of fixed length).
  // Throws og::Error for a capacity below 2.
  PathCurve2d& Def(const Color& col, int capacity);
  // Appends p; a point closer than `min_dist` to the last one is not added.
  void AddPoint(const P2d& p, Real min_dist = 0);
  int Capacity() const { return capacity_; }

 private:
  int capacity_ = 1000;
};

}  // namespace og
