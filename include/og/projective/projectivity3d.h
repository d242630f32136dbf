/// Projectivity3d: a projective map between two scales in space (point rows, pencils of planes)
/// from three pairs. Two projective point rows on skew lines join corresponding points by the
/// lines of a regulus; two projective pencils of planes meet in them too.
#pragma once
#include <array>

#include "og/projective/proj_scale3d.h"

namespace og {

class Projectivity3d {
 public:
  // The projectivity taking the reference elements of s1 to those of s2 (in order).
  Projectivity3d& Def(const ProjScale3d& s1, const ProjScale3d& s2);

  const ProjScale3d& GetScale1() const { return s1_; }
  const ProjScale3d& GetScale2() const { return s2_; }
  // og::Error when the kinds do not fit or the image point is at infinity.
  P3d MapPoint(const P3d& X) const;
  Plane MapPlane(const Plane& p) const;
  std::array<Real, 2> Map(const std::array<Real, 2>& h) const;

  // The line of incidence: X MapPoint( X ) for point rows, p ∩ MapPlane( p ) for pencils;
  // og::Error when the point corresponds to itself or the planes are parallel.
  StrL3d JoiningLine(const P3d& X) const;
  StrL3d MeetLine(const Plane& p) const;

 private:
  void Check(bool rows, const char* who) const;
  ProjScale3d s1_, s2_;
  std::array<std::array<Real, 2>, 2> m_{{{1, 0}, {0, 1}}};
};

}  // namespace og
