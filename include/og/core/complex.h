/// Complex: a complex number with the handbook's arithmetic (used by Newton and Mandelbrot fractals).
#pragma once
#include <cmath>

#include "og/core/real.h"

namespace og {

class Complex {
 public:
  Real re = 0, im = 0;

  constexpr Complex() = default;
  constexpr Complex(Real re_, Real im_ = 0) : re(re_), im(im_) {}

  Complex& operator()(Real re_, Real im_) { re = re_; im = im_; return *this; }
  Complex& Def(Real re_, Real im_) { re = re_; im = im_; return *this; }
  constexpr Real Re() const { return re; }
  constexpr Real Im() const { return im; }
  Real Abs() const { return std::hypot(re, im); }
  constexpr Real AbsSquared() const { return re * re + im * im; }
  Real Arg() const { return std::atan2(im, re); }
  constexpr Complex Conjugate() const { return {re, -im}; }

  Complex& operator+=(const Complex& c) { re += c.re; im += c.im; return *this; }
  Complex& operator-=(const Complex& c) { re -= c.re; im -= c.im; return *this; }
  Complex& operator*=(const Complex& c) { *this = {re * c.re - im * c.im, re * c.im + im * c.re}; return *this; }
  constexpr bool operator==(const Complex&) const = default;
};

constexpr Complex operator+(const Complex& a, const Complex& b) { return {a.re + b.re, a.im + b.im}; }
constexpr Complex operator-(const Complex& a, const Complex& b) { return {a.re - b.re, a.im - b.im}; }
constexpr Complex operator-(const Complex& a) { return {-a.re, -a.im}; }
constexpr Complex operator*(const Complex& a, const Complex& b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
// Division; dividing by zero gives an infinite result, as with Real.
constexpr Complex operator/(const Complex& a, const Complex& b) {
  const Real d = b.re * b.re + b.im * b.im;
  return {(a.re * b.re + a.im * b.im) / d, (a.im * b.re - a.re * b.im) / d};
}

}  // namespace og
