/// V2d: a vector in the plane (a displacement, not a position); dot product with *.
#pragma once
#include <cmath>

#include "og/core/real.h"

namespace og {

class P2d;

class V2d {
 public:
  Real x = 0, y = 0;

  constexpr V2d() = default;
  constexpr V2d(Real x_, Real y_) : x(x_), y(y_) {}
  V2d(const P2d& from, const P2d& to);  // the vector from `from` to `to`

  V2d& operator()(Real x_, Real y_) { return Def(x_, y_); }
  V2d& Def(Real x_, Real y_) { x = x_; y = y_; return *this; }
  V2d& Def(const P2d& from, const P2d& to);  // the vector from `from` to `to`

  Real Length() const { return std::hypot(x, y); }
  Real SquaredLength() const { return x * x + y * y; }
  // Makes the vector a unit vector; throws og::Error for the zero vector.
  V2d& Normalize();
  V2d Normalized() const { V2d v = *this; return v.Normalize(); }
  // The vector turned through +90° (counter-clockwise).
  constexpr V2d Normal() const { return {-y, x}; }
  // Turns the vector through `degrees` counter-clockwise.
  V2d& Rotate(Real degrees);
  // Angle to the x-axis in degrees, in (-180, 180].
  Real Angle() const { return Deg(std::atan2(y, x)); }
  Real PolarAngleInDeg() const { return Angle(); }

  V2d& operator+=(const V2d& v) { x += v.x; y += v.y; return *this; }
  V2d& operator-=(const V2d& v) { x -= v.x; y -= v.y; return *this; }
  V2d& operator*=(Real f) { x *= f; y *= f; return *this; }
  V2d& operator/=(Real f) { x /= f; y /= f; return *this; }
  constexpr bool operator==(const V2d&) const = default;

  void Print(const char* name = nullptr) const;
};

constexpr V2d operator+(V2d a, const V2d& b) { return {a.x + b.x, a.y + b.y}; }
constexpr V2d operator-(V2d a, const V2d& b) { return {a.x - b.x, a.y - b.y}; }
constexpr V2d operator-(const V2d& a) { return {-a.x, -a.y}; }
constexpr V2d operator*(Real f, const V2d& v) { return {f * v.x, f * v.y}; }
constexpr V2d operator*(const V2d& v, Real f) { return {f * v.x, f * v.y}; }
constexpr V2d operator/(const V2d& v, Real f) { return {v.x / f, v.y / f}; }
// Dot product, as in the handbook.
constexpr Real operator*(const V2d& a, const V2d& b) { return a.x * b.x + a.y * b.y; }
// The z-component of the cross product: positive when b is counter-clockwise from a.
constexpr Real Cross(const V2d& a, const V2d& b) { return a.x * b.y - a.y * b.x; }
// Oriented angle from a to b in degrees, in (-180, 180].
inline Real Angle(const V2d& a, const V2d& b) { return Deg(std::atan2(Cross(a, b), a * b)); }

// Euclidean norm, for generic numerics (Ridders' extrapolation).
inline Real Norm(const V2d& v) { return v.Length(); }

inline constexpr V2d Xdir2d{1, 0};
inline constexpr V2d Ydir2d{0, 1};

}  // namespace og
