/// Mat4: a 4×4 matrix acting on column vectors (homogeneous coordinates), row-major storage.
#pragma once
#include <array>

#include "og/core/p3d.h"

namespace og {
/// A homogeneous 4-vector.
struct Vec4 {
  Real x = 0, y = 0, z = 0, w = 1;
};

class Mat4 {
 public:
  std::array<std::array<Real, 4>, 4> m{};  // m[row][column]

  static Mat4 Identity();
  static Mat4 Translation(const V3d& t);
  static Mat4 Scale(Real sx, Real sy, Real sz);

  Vec4 operator*(const Vec4& v) const;
  Mat4 operator*(const Mat4& b) const;
  // Applies the matrix to a point (w = 1) and returns the homogeneous result.
  Vec4 Apply(const P3d& p) const { return *this * Vec4{p.x, p.y, p.z, 1}; }
};

}  // namespace og
