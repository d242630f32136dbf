/// P3d: a point in space. Affine combinations are allowed; A - B is a V3d.
#pragma once
#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/core/v3d.h"

namespace og {

class StrL3d;
class Plane;

class P3d {
 public:
  Real x = 0, y = 0, z = 0;

  constexpr P3d() = default;
  constexpr P3d(Real x_, Real y_, Real z_) : x(x_), y(y_), z(z_) {}
  constexpr P3d(const P2d& p) : x(p.x), y(p.y), z(0) {}  // the plane z = 0
  constexpr explicit P3d(const V3d& v) : x(v.x), y(v.y), z(v.z) {}

  P3d& operator()(Real x_, Real y_, Real z_) { return Def(x_, y_, z_); }
  P3d& Def(Real x_, Real y_, Real z_) { x = x_; y = y_; z = z_; return *this; }

  Real Distance(const P3d& p) const { return std::sqrt((p.x - x) * (p.x - x) + (p.y - y) * (p.y - y) + (p.z - z) * (p.z - z)); }
  P3d& Translate(const V3d& v) { x += v.x; y += v.y; z += v.z; return *this; }
  P3d& Translate(Real dx, Real dy, Real dz) { x += dx; y += dy; z += dz; return *this; }
  V3d ToVector() const { return {x, y, z}; }
  P2d XY() const { return {x, y}; }

  P3d& operator+=(const V3d& v) { return Translate(v); }
  P3d& operator-=(const V3d& v) { x -= v.x; y -= v.y; z -= v.z; return *this; }
  P3d& operator*=(Real f) { x *= f; y *= f; z *= f; return *this; }
  constexpr bool operator==(const P3d&) const = default;

  // Rotates about the oriented axis through `degrees` (defined with the geometry layer).
  P3d& Rotate(const StrL3d& axis, Real degrees);
  P3d& Reflect(const Plane& plane);  // mirror image in the plane (geometry layer)
  // Marks the point with a small sphere-like disc facing the viewer (geometry layer).
  void Mark(const Color& col, Real r1, Real r2 = 0) const;
  void Print(const char* name = nullptr) const;
};

constexpr P3d operator+(const P3d& p, const V3d& v) { return {p.x + v.x, p.y + v.y, p.z + v.z}; }
constexpr P3d operator-(const P3d& p, const V3d& v) { return {p.x - v.x, p.y - v.y, p.z - v.z}; }
constexpr V3d operator-(const P3d& a, const P3d& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr P3d operator+(const P3d& a, const P3d& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr P3d operator*(Real f, const P3d& p) { return {f * p.x, f * p.y, f * p.z}; }
constexpr P3d operator*(const P3d& p, Real f) { return {f * p.x, f * p.y, f * p.z}; }

inline V3d::V3d(const P3d& from, const P3d& to) : x(to.x - from.x), y(to.y - from.y), z(to.z - from.z) {}

inline constexpr P3d Origin{0, 0, 0};

}  // namespace og
