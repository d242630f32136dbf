/// SolidSection: where a plane cuts a solid — closed polygons in the plane, drawn as lines or filled
/// as the cut face. Outer boundaries run counter-clockwise about the plane's normal, holes clockwise.
#pragma once
#include <vector>

#include "og/core/color.h"
#include "og/core/p3d.h"
#include "og/geo2d/fill.h"
#include "og/geo3d/plane.h"

namespace og {

class SolidSection {
 public:
  SolidSection() = default;
  SolidSection(const Plane& plane, std::vector<std::vector<P3d>> loops) : plane_(plane), loops_(std::move(loops)) {}

  const Plane& GetPlane() const { return plane_; }
  const std::vector<std::vector<P3d>>& Loops() const { return loops_; }
  bool IsEmpty() const { return loops_.empty(); }
  int NumberOfLoops() const { return static_cast<int>(loops_.size()); }
  // The area of the cut face: outer boundaries count positive, holes negative.
  Real Area() const;

  // The loops as closed lines, moved toward the eye by `offset` (< 0: 10·DefaultOffset( )).
  void Draw(const Color& col, ThinOrThick weight, Real offset = -1) const;
  // The cut face, triangulated and lit with the plane's normal (both sides are lit alike).
  void Shade(const Color& col) const;
  void ShadeWithContour(const Color& fill, const Color& line, ThinOrThick weight) const;

 private:
  Plane plane_;
  std::vector<std::vector<P3d>> loops_;
};

}  // namespace og
