// PolygonTessellator: splits even-odd filled loops (non-convex, with holes) into triangles with GLU.
#pragma once
#include <array>
#include <deque>
#include <vector>

#include "og/core/p3d.h"

struct GLUtesselator;  // GLU stays out of this header, so it never meets epoxy's GL headers

namespace og::frontend {

class PolygonTessellator {
 public:
  PolygonTessellator();
  ~PolygonTessellator();
  PolygonTessellator(const PolygonTessellator&) = delete;
  PolygonTessellator& operator=(const PolygonTessellator&) = delete;

  // Replaces `triangles` by three corners a triangle. Loops with non-finite points are ignored;
  // `normal` is the polygon's plane normal, or the zero vector to let GLU find it.
  void Triangulate(const std::vector<std::vector<P3d>>& loops, const V3d& normal, std::vector<P3d>& triangles);

  // Replaces `outline` by the boundary of the region whose winding number (about `normal`) is
  // positive (`at_least` = 1: the union of counter-clockwise loops) or at least two (the common
  // part of two such regions): loops that the even-odd rule fills as that region.
  void Outline(const std::vector<std::vector<P3d>>& loops, const V3d& normal, int at_least,
               std::vector<std::vector<P3d>>& outline);

  struct Callbacks;  // GLU's entry points, defined with the implementation

 private:
  friend struct Callbacks;
  void TessellateLoops(const std::vector<std::vector<P3d>>& loops, const V3d& normal);
  GLUtesselator* tess_;
  std::deque<std::array<double, 3>> vertices_;  // GLU keeps pointers into it until the polygon ends
  std::vector<P3d>* out_ = nullptr;
  std::vector<std::vector<P3d>>* outline_ = nullptr;  // set while Outline runs: loops, not triangles
  bool failed_ = false;
};

}  // namespace og::frontend
