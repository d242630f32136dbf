/// V3d: a vector in space; dot product with *, cross product with ^ (as in the handbook).
#pragma once
#include <cmath>

#include "og/core/real.h"

namespace og {

class P3d;

class V3d {
 public:
  Real x = 0, y = 0, z = 0;

  constexpr V3d() = default;
  constexpr V3d(Real x_, Real y_, Real z_) : x(x_), y(y_), z(z_) {}
  V3d(const P3d& from, const P3d& to);

  V3d& operator()(Real x_, Real y_, Real z_) { return Def(x_, y_, z_); }
  V3d& Def(Real x_, Real y_, Real z_) { x = x_; y = y_; z = z_; return *this; }

  Real Length() const { return std::sqrt(x * x + y * y + z * z); }
  Real SquaredLength() const { return x * x + y * y + z * z; }
  V3d& Normalize();  // throws og::Error for the zero vector
  V3d Normalized() const { V3d v = *this; return v.Normalize(); }

  V3d& operator+=(const V3d& v) { x += v.x; y += v.y; z += v.z; return *this; }
  V3d& operator-=(const V3d& v) { x -= v.x; y -= v.y; z -= v.z; return *this; }
  V3d& operator*=(Real f) { x *= f; y *= f; z *= f; return *this; }
  V3d& operator/=(Real f) { x /= f; y /= f; z /= f; return *this; }
  constexpr bool operator==(const V3d&) const = default;

  void Print(const char* name = nullptr) const;
};

constexpr V3d operator+(const V3d& a, const V3d& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr V3d operator-(const V3d& a, const V3d& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr V3d operator-(const V3d& a) { return {-a.x, -a.y, -a.z}; }
constexpr V3d operator*(Real f, const V3d& v) { return {f * v.x, f * v.y, f * v.z}; }
constexpr V3d operator*(const V3d& v, Real f) { return {f * v.x, f * v.y, f * v.z}; }
constexpr V3d operator/(const V3d& v, Real f) { return {v.x / f, v.y / f, v.z / f}; }
constexpr Real operator*(const V3d& a, const V3d& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr V3d operator^(const V3d& a, const V3d& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

inline constexpr V3d Xdir{1, 0, 0};
inline constexpr V3d Ydir{0, 1, 0};
inline constexpr V3d Zdir{0, 0, 1};

}  // namespace og
