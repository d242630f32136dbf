/// P2d: a point in the plane. Affine combinations (0.5 * (A + B)) are allowed; A - B is a V2d.
#pragma once
#include "og/core/color.h"
#include "og/core/v2d.h"

namespace og {

class StrL2d;

class P2d {
 public:
  Real x = 0, y = 0;

  constexpr P2d() = default;
  constexpr P2d(Real x_, Real y_) : x(x_), y(y_) {}
  constexpr explicit P2d(const V2d& v) : x(v.x), y(v.y) {}

  P2d& operator()(Real x_, Real y_) { return Def(x_, y_); }
  P2d& Def(Real x_, Real y_) { x = x_; y = y_; return *this; }

  Real Distance(const P2d& p) const { return std::hypot(p.x - x, p.y - y); }
  // Rotates about `center` through `degrees` (counter-clockwise positive).
  P2d& Rotate(const P2d& center, Real degrees);
  P2d& Rotate(Real degrees);  // about the origin
  P2d& Translate(const V2d& v) { x += v.x; y += v.y; return *this; }
  P2d& Translate(Real dx, Real dy) { x += dx; y += dy; return *this; }
  // Reflects in the straight line (defined with the geometry layer).
  P2d& Reflect(const StrL2d& line);
  // Reflects in the point c.
  P2d& Reflect(const P2d& c) { x = 2 * c.x - x; y = 2 * c.y - y; return *this; }
  V2d ToVector() const { return {x, y}; }
  bool IsNear(const P2d& p, Real tolerance = 1e-9) const { return Distance(p) <= tolerance; }

  P2d& operator+=(const V2d& v) { return Translate(v); }
  P2d& operator-=(const V2d& v) { x -= v.x; y -= v.y; return *this; }
  P2d& operator+=(const P2d& p) { x += p.x; y += p.y; return *this; }
  P2d& operator*=(Real f) { x *= f; y *= f; return *this; }
  P2d& operator/=(Real f) { x /= f; y /= f; return *this; }
  constexpr bool operator==(const P2d&) const = default;

  // Marks the point with a disc of radius r1 in `col`; a white inner disc of radius r2 makes a ring.
  // Radii are in world units. Defined with the geometry layer.
  void Mark(const Color& col, Real r1, Real r2 = 0) const;
  // Writes `text` at the point moved by (dx, dy) (defined with the geometry layer).
  void AttachString(const Color& col, Real dx, Real dy, const char* text) const;
  void Print(const char* name = nullptr) const;
};

constexpr P2d operator+(const P2d& p, const V2d& v) { return {p.x + v.x, p.y + v.y}; }
constexpr P2d operator-(const P2d& p, const V2d& v) { return {p.x - v.x, p.y - v.y}; }
constexpr V2d operator-(const P2d& a, const P2d& b) { return {a.x - b.x, a.y - b.y}; }
// Sums and multiples of points, for affine combinations such as 0.5 * (A + B).
constexpr P2d operator+(const P2d& a, const P2d& b) { return {a.x + b.x, a.y + b.y}; }
constexpr P2d operator*(Real f, const P2d& p) { return {f * p.x, f * p.y}; }
constexpr P2d operator*(const P2d& p, Real f) { return {f * p.x, f * p.y}; }
constexpr P2d operator/(const P2d& p, Real f) { return {p.x / f, p.y / f}; }

inline V2d::V2d(const P2d& from, const P2d& to) : x(to.x - from.x), y(to.y - from.y) {}
inline V2d& V2d::Def(const P2d& from, const P2d& to) { return Def(to.x - from.x, to.y - from.y); }

inline constexpr P2d Origin2d{0, 0};

}  // namespace og
