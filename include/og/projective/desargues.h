// Desargues' theorem: two triangles in perspective from a centre Z (the lines AA1, BB1, CC1 meet
// in Z) are in perspective from an axis — the three points AB ∩ A1B1, BC ∩ B1C1, CA ∩ C1A1 lie on
// one line — in the plane and in space (there the axis is the meet of the two triangles' planes).
#pragma once
#include <array>
#include <optional>

#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/core/p3d.h"
#include "og/geo2d/fill.h"
#include "og/geo2d/str_l2d.h"
#include "og/geo3d/str_l3d.h"

namespace og {
/// Two triangles and Desargues' theorem: their centre and axis of perspective.
class DesarguesConfiguration {
 public:
  // Triangles ABC and A1B1C1; og::Error when a triangle is degenerate or corresponding vertices
  // coincide. Whether they are in perspective is for IsPerspective to say.
  DesarguesConfiguration& Def(const P2d T[3], const P2d T1[3]);
  // The triangle A1B1C1 on the lines ZA, ZB, ZC at the ratios t (A1 = Z + t (A − Z)).
  DesarguesConfiguration& Def(const P2d& Z, const P2d T[3], Real ta, Real tb, Real tc);

  // The centre: the common point of AA1, BB1, CC1 (nothing when they are not concurrent, or parallel).
  std::optional<P2d> Center() const;
  // The three points of corresponding sides, AB ∩ A1B1, BC ∩ B1C1, CA ∩ C1A1 (nothing for parallel sides).
  std::array<std::optional<P2d>, 3> AxisPoints() const;
  // The axis through them; og::Error when the triangles are not in perspective.
  StrL2d Axis() const;
  bool IsPerspective(Real tolerance = 1e-9) const;

  // Both triangles, the rays from the centre and the sides prolonged to the axis.
  void Draw(const Color& triangle1, const Color& triangle2, const Color& axis, ThinOrThick weight) const;

  const std::array<P2d, 3>& Triangle1() const { return a_; }
  const std::array<P2d, 3>& Triangle2() const { return b_; }

 private:
  std::array<P2d, 3> a_{}, b_{};
};

// The spatial Desargues: the points of the corresponding sides of two triangles in perspective
// from a point, in two different planes, lie on the meet of the planes. Returns that line through
// the three points; og::Error when the triangles are not in perspective or their planes coincide.
StrL3d DesarguesAxis(const P3d T[3], const P3d T1[3], std::array<P3d, 3>* points = nullptr);

}  // namespace og
