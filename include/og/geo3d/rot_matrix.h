/// RotMatrix: a 3×3 rotation (or general linear) matrix acting on column vectors.
#pragma once
#include <array>

#include "og/core/p3d.h"

namespace og {

class RotMatrix {
 public:
  RotMatrix();  // the identity
  // Rotation through `radians` about the direction `axis` (right-hand rule) — note radians,
  // as in the handbook's RotMatrix::Def( Arc( 60 ), Zdir ). Throws og::Error for a zero axis.
  RotMatrix& Def(Real radians, const V3d& axis);
  // The rotation taking the z-direction to `dir` (the shortest one).
  RotMatrix& FromDirection(const V3d& dir);
  // The handbook's r.Def( TheCamera.GetPosition( ) ): the z-direction turned to the direction
  // from the origin toward the point (or along the vector).
  RotMatrix& Def(const V3d& dir) { return FromDirection(dir); }
  RotMatrix& Def(const P3d& toward) { return FromDirection(toward.ToVector()); }

  V3d operator*(const V3d& v) const;
  P3d operator*(const P3d& p) const;  // about the origin
  RotMatrix operator*(const RotMatrix& b) const;
  RotMatrix Transposed() const;
  Real operator()(int row, int column) const { return m_[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)]; }

 private:
  std::array<std::array<Real, 3>, 3> m_{};
};

}  // namespace og
